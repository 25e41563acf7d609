#pragma once
// An independent check of planar paths for tests: its own forward kinematics and
// its own overlap test (edge crossings and containment), sampled densely. It shares
// no code with the planar_polygon backend or the certified PathChecker.
#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Core>

#include "planar_chain_model.h"
#include "varplan/plugin/geometry.h"

namespace varplan::test {

using Pt = Eigen::Vector2d;

inline double crossZ(const Pt& o, const Pt& a, const Pt& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

inline bool properOrTouchingCross(const Pt& a, const Pt& b, const Pt& c, const Pt& d) {
  const double d1 = crossZ(c, d, a), d2 = crossZ(c, d, b), d3 = crossZ(a, b, c), d4 = crossZ(a, b, d);
  return ((d1 > 0) != (d2 > 0) || d1 == 0 || d2 == 0) && ((d3 > 0) != (d4 > 0) || d3 == 0 || d4 == 0) &&
         std::min(a.x(), b.x()) <= std::max(c.x(), d.x()) &&
         std::min(c.x(), d.x()) <= std::max(a.x(), b.x()) &&
         std::min(a.y(), b.y()) <= std::max(c.y(), d.y()) && std::min(c.y(), d.y()) <= std::max(a.y(), b.y());
}

inline bool insidePolygon(const Pt& p, const std::vector<Pt>& poly) {
  bool inside = false;  // even-odd ray casting
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    if ((poly[i].y() > p.y()) != (poly[j].y() > p.y()) &&
        p.x() <
            (poly[j].x() - poly[i].x()) * (p.y() - poly[i].y()) / (poly[j].y() - poly[i].y()) + poly[i].x()) {
      inside = !inside;
    }
  }
  return inside;
}

inline bool polygonsOverlap(const std::vector<Pt>& a, const std::vector<Pt>& b) {
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (std::size_t j = 0; j < b.size(); ++j) {
      if (properOrTouchingCross(a[i], a[(i + 1) % a.size()], b[j], b[(j + 1) % b.size()])) return true;
    }
  }
  return insidePolygon(a[0], b) || insidePolygon(b[0], a);
}

/** Link rectangles of a planar chain, by its own forward kinematics. */
inline std::vector<std::vector<Pt>> linkRectangles(const planar_chain::ChainSpec& spec,
                                                   const Eigen::VectorXd& q) {
  std::vector<std::vector<Pt>> out;
  Pt origin = spec.base;
  double angle = 0.0;
  const double h = 0.5 * spec.link_width;
  for (std::size_t i = 0; i < spec.link_lengths.size(); ++i) {
    angle += q[static_cast<Eigen::Index>(i)];
    const Pt along(std::cos(angle), std::sin(angle)), across(-std::sin(angle), std::cos(angle));
    const Pt tip = origin + spec.link_lengths[i] * along;
    out.push_back({origin - h * across, tip - h * across, tip + h * across, origin + h * across});
    origin = tip;
  }
  return out;
}

/** The chain behind a planar robot file, as the independent check takes it. */
inline planar_chain::ChainSpec chainSpecOf(const RobotSource& source) {
  const auto chain = planar_chain::loadPlanarChain(source);
  return dynamic_cast<const planar_chain::PlanarChainModel&>(*chain).spec();
}

/** Whether configuration q collides with a polygon, the bounds, or itself (non-adjacent links). */
inline bool collidesIndependently(const planar_chain::ChainSpec& spec, const World& world,
                                  const Eigen::VectorXd& q) {
  const auto links = linkRectangles(spec, q);
  for (std::size_t i = 0; i < links.size(); ++i) {
    for (const Body& body : world.obstacles) {
      if (polygonsOverlap(links[i], std::get<Polygon>(body.shape).vertices)) return true;
    }
    if (world.bounds) {
      for (const Pt& p : links[i]) {
        if ((p.array() <= world.bounds->min.array()).any() ||
            (p.array() >= world.bounds->max.array()).any()) {
          return true;
        }
      }
    }
    for (std::size_t j = i + 2; j < links.size(); ++j) {
      if (polygonsOverlap(links[i], links[j])) return true;
    }
  }
  return false;
}

inline double pointSegmentDistance(const Pt& p, const Pt& a, const Pt& b) {
  const Pt ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (p - (a + t * ab)).norm();
}

/** Distance between two polygons' boundaries: the least over edge pairs (0 if any cross). */
inline double boundaryDistance(const std::vector<Pt>& a, const std::vector<Pt>& b) {
  double least = INFINITY;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const Pt &a0 = a[i], &a1 = a[(i + 1) % a.size()];
    for (std::size_t j = 0; j < b.size(); ++j) {
      const Pt &b0 = b[j], &b1 = b[(j + 1) % b.size()];
      if (properOrTouchingCross(a0, a1, b0, b1)) return 0.0;
      least = std::min({least, pointSegmentDistance(a0, b0, b1), pointSegmentDistance(a1, b0, b1),
                        pointSegmentDistance(b0, a0, a1), pointSegmentDistance(b1, a0, a1)});
    }
  }
  return least;
}

/** The least distances over the pairs collidesIndependently() tests, by brute force over
 *  polygon edges: to obstacles and bounds, and between the robot's own links (padding, which
 *  inflates every robot body, counts once in the first and twice in the second). */
struct IndependentDistance {
  double environment = INFINITY;
  double self = INFINITY;
  bool overlapping = false;  ///< some pair overlaps: the distances are then meaningless

  /** The least distance with every robot body grown by padding. */
  double padded(double padding) const { return std::min(environment - padding, self - 2 * padding); }
  bool collides(double padding) const { return overlapping || padded(padding) <= 0.0; }
};

inline IndependentDistance distanceIndependently(const planar_chain::ChainSpec& spec, const World& world,
                                                 const Eigen::VectorXd& q) {
  IndependentDistance out;
  const auto links = linkRectangles(spec, q);
  auto pair = [&out](const std::vector<Pt>& a, const std::vector<Pt>& b, double& least) {
    if (polygonsOverlap(a, b)) out.overlapping = true;
    least = std::min(least, boundaryDistance(a, b));
  };
  for (std::size_t i = 0; i < links.size(); ++i) {
    for (const Body& body : world.obstacles)
      pair(links[i], std::get<Polygon>(body.shape).vertices, out.environment);
    for (std::size_t j = i + 2; j < links.size(); ++j) pair(links[i], links[j], out.self);
    if (!world.bounds) continue;
    for (const Pt& p : links[i]) {  // a convex body's nearest point to a box's walls is a vertex
      const double gap = std::min((p - world.bounds->min).minCoeff(), (world.bounds->max - p).minCoeff());
      if (gap <= 0.0) out.overlapping = true;
      out.environment = std::min(out.environment, gap);
    }
  }
  return out;
}

/** Dense sampling of a path: no joint moves more than max_step (radians) between samples. */
inline bool pathCollidesIndependently(const planar_chain::ChainSpec& spec, const World& world,
                                      const std::vector<Eigen::VectorXd>& path, double max_step) {
  for (std::size_t k = 0; k + 1 < path.size(); ++k) {
    const double largest = (path[k + 1] - path[k]).cwiseAbs().maxCoeff();
    const int steps = std::max(1, static_cast<int>(std::ceil(largest / max_step)));
    for (int s = 0; s <= steps; ++s) {
      const Eigen::VectorXd q = path[k] + (static_cast<double>(s) / steps) * (path[k + 1] - path[k]);
      if (collidesIndependently(spec, world, q)) return true;
    }
  }
  return false;
}

}  // namespace varplan::test
