#pragma once
/** \file
 * \brief Collision backend that models robot links by spheres containing them and keeps
 *  obstacles exact.
 */
#include <filesystem>
#include <map>
#include <utility>
#include <variant>
#include <vector>

#include "obstacle_shape.h"
#include "sphere_file.h"
#include "sphere_tree.h"
#include "varplan/kit/spatial/part_backend.h"

namespace varplan::spheres {

/** \brief Every link solid as a set of spheres whose union contains it (sphere_cover.h), every
 *  obstacle exact: a distance is never larger than the true one, and never smaller by more than
 *  the stated overestimate, so a path certified here is certified for the true geometry.
 *
 * Parameters (collision_backend.spheres): max_overestimate (world units; 0 derives 1 % of the
 * robot's reach, at most 10 % of each solid's size), cache (covers kept under cacheDirectory())
 * and sphere_file (a spherized URDF: its links' spheres replace the generated covers, checked
 * against each link's solid, spheres added where they leave it uncovered: coverSurface()). Mesh obstacles are
 * surfaces, as in fcl: a sphere touching one reports 0 with the depth unknown. */
class SpheresBackend final : public PartBackend {
 public:
  SpheresBackend(const RobotModel& robot, const World& world, const CollisionOptions& options);
  std::string name() const override { return "spheres"; }
  std::string approximationOf(const BodyRef& body, const Shape& shape) const override;

  /** \brief The largest overestimate any link's cover has. */
  double largestOverestimate() const;
  double robotModelReach() const override { return largestOverestimate(); }

 protected:
  Aabb addGeometry(const SolidShape& shape) override;
  Aabb addRobotGeometry(const SolidShape& shape, const BodyRef& owner) override;
  PairDistance pairDistance(int geometry_a, const Eigen::Isometry3d& pose_a, int geometry_b,
                            const Eigen::Isometry3d& pose_b) const override;
  PairDistance pairDistanceBelow(int geometry_a, const Eigen::Isometry3d& pose_a, int geometry_b,
                                 const Eigen::Isometry3d& pose_b, double bound) const override;
  bool pairCollides(int geometry_a, const Eigen::Isometry3d& pose_a, int geometry_b,
                    const Eigen::Isometry3d& pose_b) const override;

 private:
  /** The cover of a link solid; `given` spheres (a sphere file's, never for a sphere or a
   *  capsule) are kept and completed (coverSurface()). */
  SphereTree coverOf(const SolidShape& shape, const std::vector<Eigen::Vector4d>& given = {}) const;
  /** The sphere file's spheres of the owner's link, checked against its one solid. */
  SphereTree fileCoverOf(const SolidShape& shape, const BodyRef& owner);
  void readSphereFileParameter(const ParameterSet& parameters);
  /** The overestimate allowed for a solid of this size (bounding-box diagonal). */
  double budgetFor(double size) const;

  double max_overestimate_ = 0.0;
  bool derived_ = false;  ///< max_overestimate was 0: derived from the robot, and per solid from its size
  std::filesystem::path cache_;
  std::string where_;  ///< where max_overestimate came from, for errors
  std::vector<std::variant<SphereTree, ObstacleSolid>> geometries_;
  std::map<std::pair<int, int>, std::vector<int>> link_parts_;  ///< (link, body) -> its geometries
  std::string sphere_file_;                                     ///< empty: every cover generated
  std::map<int, FileSpheres> file_spheres_;  ///< link -> its spheres in the sphere file (link frame)
  std::map<int, std::size_t> file_added_;    ///< link -> spheres added where its file's left it uncovered
};

}  // namespace varplan::spheres
