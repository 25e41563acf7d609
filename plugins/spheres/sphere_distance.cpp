// The spheres backend's pair queries: a link's spheres against an exact obstacle or against
// another link's spheres, the least over the spheres, visiting only the tree nodes whose
// bounding sphere can still beat the best distance found.
#include <cmath>
#include <limits>
#include <utility>

#include "spheres_backend.h"

namespace varplan::spheres {
namespace {

/** The best pair found so far, witnesses and normal in the frame of the pair's second solid. */
struct Nearest {
  double distance = std::numeric_limits<double>::infinity();
  Eigen::Vector3d on_a = Eigen::Vector3d::Zero(), on_b = Eigen::Vector3d::Zero(),
                  normal = Eigen::Vector3d::UnitX();
  bool depth_known = true;
};

Eigen::Vector3d unitOr(const Eigen::Vector3d& v) {
  const double norm = v.norm();
  return norm > 0.0 ? Eigen::Vector3d(v / norm) : Eigen::Vector3d::UnitX();
}

/** A sphere tree (posed into the obstacle's frame by to_b) against one obstacle. */
struct TreeToObstacle {
  const SphereTree& tree;
  const Eigen::Isometry3d& to_b;
  const ObstacleSolid& solid;
  double stop_at;
  Nearest best;

  double lowerBound(int index) const {
    const SphereTree::Node& node = tree.nodes()[std::size_t(index)];
    return pointDistance(solid, to_b * node.centre).distance - node.radius;
  }

  void visit(int index, double lower) {
    const SphereTree::Node& node = tree.nodes()[std::size_t(index)];
    if (lower >= best.distance) return;
    if (node.left < 0) {
      for (int i = node.first; i < node.first + node.count && best.distance > stop_at; ++i) {
        const Eigen::Vector3d c =
            to_b * Eigen::Vector3d(tree.x[std::size_t(i)], tree.y[std::size_t(i)], tree.z[std::size_t(i)]);
        const PointDistance d = pointDistance(solid, c);
        const double distance = d.distance - tree.r[std::size_t(i)];
        if (distance < best.distance)
          best = {distance, c - tree.r[std::size_t(i)] * d.normal, d.point, d.normal, d.depth_known};
      }
      return;
    }
    const double lower_left = lowerBound(node.left), lower_right = lowerBound(node.right);
    const bool left_first = lower_left <= lower_right;  // nearer child first: the best falls sooner
    visit(left_first ? node.left : node.right, std::min(lower_left, lower_right));
    if (best.distance > stop_at)
      visit(left_first ? node.right : node.left, std::max(lower_left, lower_right));
  }
};

/** Two sphere trees, the first posed into the second's frame by to_b. */
struct TreeToTree {
  const SphereTree& a;
  const Eigen::Isometry3d& to_b;
  const SphereTree& b;
  double stop_at;
  Nearest best;

  void leaves(const SphereTree::Node& na, const SphereTree::Node& nb) {
    for (int i = na.first; i < na.first + na.count; ++i) {
      const Eigen::Vector3d c =
          to_b * Eigen::Vector3d(a.x[std::size_t(i)], a.y[std::size_t(i)], a.z[std::size_t(i)]);
      if ((c - nb.centre).norm() - a.r[std::size_t(i)] - nb.radius >= best.distance)
        continue;  // none of b's can win
      for (int j = nb.first; j < nb.first + nb.count; ++j) {
        const Eigen::Vector3d cb(b.x[std::size_t(j)], b.y[std::size_t(j)], b.z[std::size_t(j)]);
        const double distance = (c - cb).norm() - a.r[std::size_t(i)] - b.r[std::size_t(j)];
        if (distance < best.distance) {
          const Eigen::Vector3d n = unitOr(c - cb);
          best = {distance, c - a.r[std::size_t(i)] * n, cb + b.r[std::size_t(j)] * n, n, true};
        }
      }
    }
  }

  double lowerBound(int ia, int ib) const {
    const SphereTree::Node& na = a.nodes()[std::size_t(ia)];
    const SphereTree::Node& nb = b.nodes()[std::size_t(ib)];
    return (to_b * na.centre - nb.centre).norm() - na.radius - nb.radius;
  }

  void visit(int ia, int ib, double lower) {
    if (lower >= best.distance || best.distance <= stop_at) return;
    const SphereTree::Node& na = a.nodes()[std::size_t(ia)];
    const SphereTree::Node& nb = b.nodes()[std::size_t(ib)];
    if (na.left < 0 && nb.left < 0) return leaves(na, nb);
    const bool split_a = nb.left < 0 || (na.left >= 0 && na.radius >= nb.radius);
    const std::pair<int, int> first = split_a ? std::pair(na.left, ib) : std::pair(ia, nb.left);
    const std::pair<int, int> second = split_a ? std::pair(na.right, ib) : std::pair(ia, nb.right);
    const double lower_first = lowerBound(first.first, first.second);
    const double lower_second = lowerBound(second.first, second.second);
    if (lower_first <= lower_second) {
      visit(first.first, first.second, lower_first);
      visit(second.first, second.second, lower_second);
    } else {
      visit(second.first, second.second, lower_second);
      visit(first.first, first.second, lower_first);
    }
  }
};

/** The nearest pair of spheres of a and b closer than `bound` (else distance +inf), stopping at
 *  the first at or below stop_at. */
Nearest nearestPair(const std::variant<SphereTree, ObstacleSolid>& a, const Eigen::Isometry3d& pose_a,
                    const std::variant<SphereTree, ObstacleSolid>& b, const Eigen::Isometry3d& pose_b,
                    double bound, double stop_at) {
  const SphereTree& tree = std::get<SphereTree>(a);
  const Eigen::Isometry3d to_b = pose_b.inverse() * pose_a;
  Nearest unbeaten;
  unbeaten.distance = bound;
  if (tree.nodes().empty()) return {};
  if (const auto* other = std::get_if<SphereTree>(&b)) {
    TreeToTree query{tree, to_b, *other, stop_at, unbeaten};
    if (!other->nodes().empty()) query.visit(0, 0, query.lowerBound(0, 0));
    if (query.best.distance >= bound) return {};
    return query.best;
  }
  TreeToObstacle query{tree, to_b, std::get<ObstacleSolid>(b), stop_at, unbeaten};
  query.visit(0, query.lowerBound(0));
  if (query.best.distance >= bound) return {};
  if (!query.best.depth_known && query.best.distance < 0.0) query.best.distance = 0.0;  // a surface: no depth
  return query.best;
}

}  // namespace

PairDistance SpheresBackend::pairDistance(int geometry_a, const Eigen::Isometry3d& pose_a, int geometry_b,
                                          const Eigen::Isometry3d& pose_b) const {
  return pairDistanceBelow(geometry_a, pose_a, geometry_b, pose_b, std::numeric_limits<double>::infinity());
}

PairDistance SpheresBackend::pairDistanceBelow(int geometry_a, const Eigen::Isometry3d& pose_a,
                                               int geometry_b, const Eigen::Isometry3d& pose_b,
                                               double bound) const {
  const Nearest n =
      nearestPair(geometries_[std::size_t(geometry_a)], pose_a, geometries_[std::size_t(geometry_b)], pose_b,
                  bound, -std::numeric_limits<double>::infinity());
  PairDistance out;
  out.distance = n.distance;
  out.depth_known = n.depth_known;
  out.point_a = pose_b * n.on_a;
  out.point_b = pose_b * n.on_b;
  out.normal = pose_b.linear() * n.normal;
  return out;
}

bool SpheresBackend::pairCollides(int geometry_a, const Eigen::Isometry3d& pose_a, int geometry_b,
                                  const Eigen::Isometry3d& pose_b) const {
  // Only spheres that touch matter: nodes whose bound is above 0 are skipped.
  const double touching = std::nextafter(0.0, 1.0);
  return nearestPair(geometries_[std::size_t(geometry_a)], pose_a, geometries_[std::size_t(geometry_b)],
                     pose_b, touching, 0.0)
             .distance <= 0.0;
}

}  // namespace varplan::spheres
