#pragma once
/** \file
 * \brief Collision backend on FCL 0.7: primitives as FCL shapes, meshes as convex hulls
 *  (by default) or as OBBRSS BVHs of their triangles.
 */
#include <map>
#include <memory>
#include <set>
#include <string>
#include <tuple>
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
 * degenerate face, the pair reports 0 with depth_known false). A mesh is modelled by its
 * convex hull (`mesh_model: convex_hull`, the default: it contains the mesh, so distances
 * are conservative, and one query costs microseconds where a heavy mesh's BVH costs
 * milliseconds) or by its triangles (`mesh_model: triangles`: exact for separation; pairs
 * with a triangle mesh have no depth in FCL 0.7 and report 0, depth_known false, with a
 * contact point). A flat mesh, which has no solid hull, keeps its triangles. Either way a
 * mesh's hull also has a coarse hull, as bullet's: the fewer vertices a hull within
 * `coarse_tolerance` of the whole needs (hull::reduceHull), whose distance less that reach is
 * a lower bound of the mesh's, so the pair search queries the model only where a pair can
 * still be the closest and the collision check only where the bound is not positive. */
class FclBackend final : public PartBackend {
 public:
  FclBackend(const RobotModel& robot, const World& world, const CollisionOptions& options);
  ~FclBackend() override;
  std::string name() const override { return "fcl"; }
  std::string approximationOf(const BodyRef& body, const Shape& shape) const override;

  /** \brief The `mesh_model` words: a mesh as its hull (the default) or its triangles. */
  static constexpr const char* kConvexHull = "convex_hull";
  static constexpr const char* kTriangles = "triangles";
  static constexpr double kDefaultCoarseTolerance = 0.01;

 protected:
  /** With hulls, a mesh whose hull is much larger than it: the hulls of its slabs (mesh_slabs.h). */
  std::vector<SolidPart> modelledParts(const SolidPart& part, const BodyRef& owner) override;
  Aabb addGeometry(const SolidShape& shape) override;
  PairDistance pairDistance(int geometry_a, const Eigen::Isometry3d& pose_a, int geometry_b,
                            const Eigen::Isometry3d& pose_b) const override;
  bool pairCollides(int geometry_a, const Eigen::Isometry3d& pose_a, int geometry_b,
                    const Eigen::Isometry3d& pose_b) const override;
  bool hasPairLowerBounds() const override { return has_coarse_; }
  double pairLowerBound(int geometry_a, const Eigen::Isometry3d& pose_a, int geometry_b,
                        const Eigen::Isometry3d& pose_b) const override;

 private:
  /** A mesh hull's fewer vertices, and how far the whole hull reaches beyond them. */
  struct Coarse {
    std::shared_ptr<fcl::CollisionGeometry<double>> shape;
    double reach = 0.0;
  };
  std::shared_ptr<fcl::CollisionGeometry<double>> meshGeometry(const Mesh& mesh, Aabb& box, Coarse& coarse);
  Coarse coarseHull(const std::vector<Eigen::Vector3d>& hull) const;

  bool hull_meshes_ = true;
  double coarse_tolerance_ = kDefaultCoarseTolerance;
  bool has_coarse_ = false;
  std::vector<Coarse> coarse_;  ///< per geometry; no shape where it has none
  std::vector<std::shared_ptr<fcl::CollisionGeometry<double>>> geometries_;
  std::vector<bool> is_mesh_;                       ///< a triangle BVH (no depth in FCL 0.7)
  std::set<std::string> hulled_files_;              ///< mesh files modelled by their hulls
  std::map<std::tuple<int, int, int>, int> slabs_;  ///< (kind, index, body) -> its mesh's slabs, if cut
};

}  // namespace varplan::fcl_backend
