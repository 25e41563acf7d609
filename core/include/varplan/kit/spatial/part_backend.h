#pragma once
/** \file
 * \brief The shared frame of the 3D backends: bodies as solid parts, a box broad phase,
 *  and one exact query per pair that each backend supplies.
 */
#include <limits>
#include <variant>
#include <vector>

#include "varplan/kit/spatial/bounding_box.h"
#include "varplan/kit/spatial/closest_pair_search.h"
#include "varplan/kit/spatial/planar_extrusion.h"
#include "varplan/plugin/collision_backend.h"

namespace varplan {

/** \brief The solids a 3D backend models; planar shapes arrive extruded. */
using SolidShape = std::variant<Box, Sphere, Cylinder, Capsule, Mesh, ConvexPrism>;

/** \brief One convex-or-mesh piece of a body, posed in its owner's frame. */
struct SolidPart {
  SolidShape shape;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
};

/** \brief A body as solids: a rectangle becomes a box, a polygon its convex prisms
 *  (both `thickness` thick), other shapes stay as they are. */
std::vector<SolidPart> solidParts(const Body& body, double thickness);

/** \brief What one exact pair query returns (distance before padding). */
struct PairDistance {
  double distance = 0.0;    ///< signed; < 0 is a penetration depth when depth_known
  bool depth_known = true;  ///< false: an overlap is reported as 0
  Eigen::Vector3d point_a = Eigen::Vector3d::Zero();
  Eigen::Vector3d point_b = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  ///< moving a along it increases the distance
};

/** \brief A backend that answers distance queries pair by pair.
 *
 * The derived constructor calls buildParts(), which hands every solid to
 * addGeometry() in turn (geometry ids count up from 0). Queries pose the parts,
 * order candidate pairs by their box gaps (closestPair) and call pairDistance()
 * only where a pair can still be the closest. Planar bounds become four walls. */
class PartBackend : public CollisionBackend {
 public:
  /** \brief Number of parts of the robot and of the world, for reports and tests. */
  std::size_t robotPartCount() const { return robot_parts_.size(); }
  std::size_t obstaclePartCount() const { return obstacle_parts_.size(); }

 protected:
  PartBackend(const RobotModel& robot, const World& world, const CollisionOptions& options);
  void buildParts();

  /** \brief The parts a backend models one solid part by (of a robot body or an obstacle):
   *  the part itself by default; a backend may cut a concave mesh into convex pieces whose
   *  union contains it (bullet: the hulls of its slabs). Called before addGeometry(). */
  virtual std::vector<SolidPart> modelledParts(const SolidPart& part, const BodyRef& owner) {
    (void)owner;
    return {part};
  }
  /** \brief Stores the backend's geometry for a solid and returns its bounds in its frame. */
  virtual Aabb addGeometry(const SolidShape& shape) = 0;
  /** \brief The same for a solid of a robot link (owner: its body), for backends that model
   *  links otherwise than obstacles; by default addGeometry(). */
  virtual Aabb addRobotGeometry(const SolidShape& shape, const BodyRef& owner) {
    (void)owner;
    return addGeometry(shape);
  }
  /** \brief Exact distance of two stored geometries at their world poses. */
  virtual PairDistance pairDistance(int geometry_a, const Eigen::Isometry3d& pose_a, int geometry_b,
                                    const Eigen::Isometry3d& pose_b) const = 0;

  /** \brief pairDistance(), or any distance >= bound when the pair is no closer than bound:
   *  lets a backend stop early; by default pairDistance(). */
  virtual PairDistance pairDistanceBelow(int geometry_a, const Eigen::Isometry3d& pose_a, int geometry_b,
                                         const Eigen::Isometry3d& pose_b, double bound) const {
    (void)bound;
    return pairDistance(geometry_a, pose_a, geometry_b, pose_b);
  }
  /** \brief Whether pairLowerBound() is worth calling (a backend with coarse geometry). */
  virtual bool hasPairLowerBounds() const { return false; }
  /** \brief A lower bound of pairDistance() cheaper than it, or -inf: the pair search
   *  queries a pair exactly only when this bound leaves it a candidate for the closest, and
   *  the collision check calls pairCollides() only when this bound is not positive. */
  virtual double pairLowerBound(int geometry_a, const Eigen::Isometry3d& pose_a, int geometry_b,
                                const Eigen::Isometry3d& pose_b) const {
    (void)geometry_a, (void)pose_a, (void)geometry_b, (void)pose_b;
    return -std::numeric_limits<double>::infinity();
  }
  /** \brief Whether two stored geometries touch or overlap (unpadded); by default from
   *  pairDistance(), which backends with a cheaper boolean test override. */
  virtual bool pairCollides(int geometry_a, const Eigen::Isometry3d& pose_a, int geometry_b,
                            const Eigen::Isometry3d& pose_b) const;

  DistanceResult doDistance(const std::vector<Eigen::Isometry3d>& link_poses,
                            QueryContext& context) const override;
  DistanceResult doDistanceBelow(const std::vector<Eigen::Isometry3d>& link_poses, QueryContext& context,
                                 double enough) const override;
  bool doInCollision(const std::vector<Eigen::Isometry3d>& link_poses, QueryContext& context) const override;

 private:
  struct Placed {
    BodyRef owner;
    int geometry;
    Eigen::Isometry3d pose;  ///< link frame (robot parts) or world frame (obstacle parts)
    Aabb box;                ///< in the geometry's frame
  };
  /** The robot parts posed at one configuration, and the pair queue: a query's working memory. */
  struct Scratch {
    std::vector<Eigen::Isometry3d> poses;
    std::vector<Aabb> boxes;  ///< world frame
    PairQueue queue;
  };
  /** The body's solid parts (solidParts()), each as modelledParts() models it. */
  std::vector<SolidPart> modelledPartsOf(const Body& body, double thickness, const BodyRef& owner);
  Scratch& poseRobotParts(const std::vector<Eigen::Isometry3d>& link_poses, QueryContext& context) const;
  DistanceResult query(const std::vector<Eigen::Isometry3d>& link_poses, QueryContext& context,
                       double stop_at, double ignore_above) const;

  std::vector<Placed> robot_parts_;
  std::vector<Placed> obstacle_parts_;
  std::vector<Aabb> obstacle_boxes_;  ///< world frame
  std::vector<std::pair<int, int>> self_pairs_;
};

}  // namespace varplan
