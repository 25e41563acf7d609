#pragma once
/** \file
 * \brief Collision backend on Bullet 3.24 (double precision): GJK-EPA pair queries.
 */
#include <map>
#include <memory>
#include <tuple>
#include <vector>

#include "varplan/kit/spatial/part_backend.h"

class btConvexShape;
class btTransform;

namespace varplan::bullet_backend {

/** \brief Distances by btGjkPairDetector (GJK when separated, EPA depth when overlapping).
 *
 * Separated pairs: btGjkEpaSolver2::Distance between the margin-free cores, less what
 * the true solid adds to its core. Overlapping pairs: btGjkPairDetector with EPA.
 * Boxes, convex prisms and meshes are btConvexHullShapes with a small margin outside
 * the hull (added back in EPA depths), so a hull's distance is exact. A mesh is
 * replaced by its convex hull: an approximation never farther than the mesh (so never
 * unsafe), reported by approximationOf(). A mesh's hull also has a coarse hull, of the
 * fewer vertices a hull within coarse_tolerance of it needs (reduceHull): its distance less
 * that bound is a lower bound that is cheaper to compute, and settles the pairs that cannot
 * be the closest, so the closest pair is still measured on the whole hull. Spheres and capsules are exact
 * (their radius is Bullet's margin). Cylinders have Bullet's edges rounded by their margin, which can
 * overstate a depth by at most 0.42 margin; separated distances subtract sqrt(2) margins
 * from the core's, so they understate by at most that (1e-6 of the cylinder's size). */
class BulletBackend final : public PartBackend {
 public:
  /** collision_backend.bullet.coarse_tolerance's default: none. Since the pair search bounds
   *  pairs by the parts' oriented boxes first, a coarse hull's GJK costs more than it saves
   *  (docs/spatial.md, "Oriented boxes before the coarse hulls"). */
  static constexpr double kDefaultCoarseTolerance = 0.0;

  BulletBackend(const RobotModel& robot, const World& world, const CollisionOptions& options);
  ~BulletBackend() override;
  std::string name() const override { return "bullet"; }
  std::string approximationOf(const BodyRef& body, const Shape& shape) const override;

 protected:
  /** A mesh whose hull is much larger than it: the hulls of its slabs (mesh_slabs.h). */
  std::vector<SolidPart> modelledParts(const SolidPart& part, const BodyRef& owner) override;
  Aabb addGeometry(const SolidShape& shape) override;
  PairDistance pairDistance(int geometry_a, const Eigen::Isometry3d& pose_a, int geometry_b,
                            const Eigen::Isometry3d& pose_b) const override;
  bool hasPairLowerBounds() const override { return has_coarse_; }
  double pairLowerBound(int geometry_a, const Eigen::Isometry3d& pose_a, int geometry_b,
                        const Eigen::Isometry3d& pose_b) const override;

 private:
  struct Solid {
    std::unique_ptr<btConvexShape> shape;
    double outset = 0.0;     ///< how far Bullet's solid extends beyond the true one
    double overstate = 0.0;  ///< largest amount by which Bullet's distance can exceed the true one
    /** How far the true solid reaches beyond Bullet's margin-free core (no more than this):
     *  a sphere's radius, a capsule's, sqrt(2) margins for a cylinder, 0 for a hull. */
    double core_offset = 0.0;
    /** Fewer of a mesh hull's vertices, its core_offset how far the whole reaches beyond
     *  them; null where that would not save much. */
    std::unique_ptr<Solid> coarse;
  };
  std::unique_ptr<Solid> coarseHull(const std::vector<Eigen::Vector3d>& vertices) const;
  static PairDistance solidDistance(const Solid& a, const btTransform& ta, const Solid& b,
                                    const btTransform& tb);

  std::vector<Solid> solids_;
  std::map<std::tuple<int, int, int>, int> slabs_;  ///< (kind, index, body) -> its mesh's slabs, if cut
  double coarse_tolerance_ = kDefaultCoarseTolerance;
  bool has_coarse_ = false;
};

}  // namespace varplan::bullet_backend
