#pragma once
/** \file
 * \brief Collision backend on FCL 0.7: primitives as FCL shapes, meshes as OBBRSS BVHs.
 */
#include <memory>
#include <vector>

#include "varplan/kit/spatial/part_backend.h"

namespace fcl {
template <typename S>
class CollisionGeometry;
}

namespace varplan::fcl_backend {

/** \brief Distances by FCL.
 *
 * Separated pairs: fcl::distance with the GST_INDEP GJK solver (libccd's overestimates
 * box-box distances, ../shared/notes/dependencies.md). Overlapping pairs of primitives
 * and convex prisms: libccd's signed distance gives the depth (where its EPA fails on a
 * degenerate face, the pair reports 0 with depth_known false); pairs with a mesh have no
 * depth in FCL 0.7 and report 0 (depth_known false) with a contact point. Meshes are
 * triangle surfaces, exact for separation. */
class FclBackend final : public PartBackend {
 public:
  FclBackend(const RobotModel& robot, const World& world, const CollisionOptions& options);
  ~FclBackend() override;
  std::string name() const override { return "fcl"; }

 protected:
  Aabb addGeometry(const SolidShape& shape) override;
  PairDistance pairDistance(int geometry_a, const Eigen::Isometry3d& pose_a, int geometry_b,
                            const Eigen::Isometry3d& pose_b) const override;
  bool pairCollides(int geometry_a, const Eigen::Isometry3d& pose_a, int geometry_b,
                    const Eigen::Isometry3d& pose_b) const override;

 private:
  std::vector<std::shared_ptr<fcl::CollisionGeometry<double>>> geometries_;
  std::vector<bool> is_mesh_;
};

}  // namespace varplan::fcl_backend
