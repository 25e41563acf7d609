#include "bullet_kept_hull.h"

#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkEpa2.h>

#include <algorithm>
#include <limits>

namespace varplan::bullet_backend {
namespace {

btVector3 toBullet(const Eigen::Vector3d& v) {
  return {v.x(), v.y(), v.z()};
}

/** The kept vertices as a Bullet hull. */
class BulletKeptHull final : public hull::KeptHull {
 public:
  void add(const Eigen::Vector3d& vertex) override {
    shape_.addPoint(toBullet(vertex), true);
    vertices_.push_back(vertex);
  }

  double distanceFrom(const Eigen::Vector3d& p) const override {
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

  std::vector<Eigen::Vector3d> vertices_;
  btConvexHullShape shape_;
  btSphereShape point_{0.0};
};

}  // namespace

ReducedHull reduceHull(const std::vector<Eigen::Vector3d>& hull, double tolerance) {
  BulletKeptHull kept;
  return hull::reduceHull(hull, tolerance, kept);
}

}  // namespace varplan::bullet_backend
