#include "hull_reduction.h"

#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkEpa2.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <utility>

namespace varplan::bullet_backend {
namespace {

btVector3 toBullet(const Eigen::Vector3d& v) {
  return {v.x(), v.y(), v.z()};
}

/** The kept vertices as a Bullet hull, and which of the input they are. */
class KeptHull {
 public:
  explicit KeptHull(const std::vector<Eigen::Vector3d>& all) : all_(all), kept_(all.size(), false) {}

  void keep(std::size_t i) {
    if (kept_[i]) return;
    kept_[i] = true;
    shape_.addPoint(toBullet(all_[i]), true);
    vertices_.push_back(all_[i]);
  }
  bool kept(std::size_t i) const { return kept_[i]; }
  const std::vector<Eigen::Vector3d>& vertices() const { return vertices_; }

  /** An upper bound of the distance from p to the kept hull: GJK's witnesses lie in the two
   *  sets, so their distance is never below the true one (0 when GJK finds p inside). */
  double distanceFrom(const Eigen::Vector3d& p) const {
    btTransform at_p = btTransform::getIdentity();
    at_p.setOrigin(toBullet(p));
    btGjkEpaSolver2::sResults result;
    if (btGjkEpaSolver2::Distance(&point_, at_p, &shape_, btTransform::getIdentity(), btVector3(1, 0, 0),
                                  result)) {
      return (Eigen::Vector3d(result.witnesses[0].x(), result.witnesses[0].y(), result.witnesses[0].z()) -
              Eigen::Vector3d(result.witnesses[1].x(), result.witnesses[1].y(), result.witnesses[1].z()))
          .norm();
    }
    if (result.status == btGjkEpaSolver2::sResults::Penetrating) return 0.0;
    return nearestVertexDistance(p);  // GJK failed: a kept vertex still bounds it
  }

 private:
  double nearestVertexDistance(const Eigen::Vector3d& p) const {
    double best = std::numeric_limits<double>::infinity();
    for (const Eigen::Vector3d& v : vertices_) best = std::min(best, (v - p).norm());
    return best;
  }

  const std::vector<Eigen::Vector3d>& all_;
  std::vector<bool> kept_;
  std::vector<Eigen::Vector3d> vertices_;
  btConvexHullShape shape_;
  btSphereShape point_{0.0};
};

void keepAxisExtremes(const std::vector<Eigen::Vector3d>& hull, KeptHull& kept) {
  for (int axis = 0; axis < 3; ++axis) {
    const auto [lo, hi] = std::minmax_element(
        hull.begin(), hull.end(), [axis](const auto& a, const auto& b) { return a[axis] < b[axis]; });
    kept.keep(std::size_t(lo - hull.begin()));
    kept.keep(std::size_t(hi - hull.begin()));
  }
}

}  // namespace

ReducedHull reduceHull(const std::vector<Eigen::Vector3d>& hull, double tolerance) {
  if (hull.size() <= 4 || !(tolerance > 0.0)) return {hull, 0.0};
  KeptHull kept(hull);
  keepAxisExtremes(hull, kept);
  // Lazy greedy: a vertex's distance to the kept hull only falls as vertices are kept, so
  // a stale bound at the top of the queue is recomputed, and one still at the top after
  // that is the farthest of all.
  std::priority_queue<std::pair<double, std::size_t>> bounds;
  for (std::size_t i = 0; i < hull.size(); ++i) {
    if (!kept.kept(i)) bounds.emplace(std::numeric_limits<double>::infinity(), i);
  }
  while (!bounds.empty()) {
    const std::size_t i = bounds.top().second;
    bounds.pop();
    const double distance = kept.distanceFrom(hull[i]);
    if (!bounds.empty() && distance < bounds.top().first) {
      bounds.emplace(distance, i);
      continue;
    }
    if (distance <= tolerance && kept.vertices().size() >= 4) return {kept.vertices(), distance};
    kept.keep(i);
  }
  return {kept.vertices(), 0.0};
}

}  // namespace varplan::bullet_backend
