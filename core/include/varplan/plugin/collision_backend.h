#pragma once
/** \file
 * \brief The collision-backend interface: collision, signed distance, witnesses, gradient.
 */
#include <string>
#include <vector>

#include "varplan/plugin/geometry.h"
#include "varplan/plugin/parameters.h"
#include "varplan/plugin/query_context.h"
#include "varplan/plugin/robot_model.h"

namespace varplan {

/** \brief Names one body: a robot link's body, an obstacle, or the workspace bounds. */
struct BodyRef {
  enum class Kind { None, RobotLink, Obstacle, Bounds };
  Kind kind = Kind::None;
  int index = -1;  ///< link index (RobotLink) or obstacle index (Obstacle)
  int body = 0;    ///< body index within the link
};

/** \brief The least distance at one configuration and what realises it.
 *
 * body_a is always a robot body. normal is the unit direction in which moving
 * point_a (with body_b held) increases the distance; for separated bodies it is
 * (point_a - point_b) / |point_a - point_b|.
 */
struct DistanceResult {
  double distance = 0.0;    ///< signed: < 0 is penetration depth (where depth_known)
  bool depth_known = true;  ///< false: the backend reports 0 for any overlap
  BodyRef body_a;
  BodyRef body_b;
  Eigen::Vector3d point_a = Eigen::Vector3d::Zero();  ///< world frame
  Eigen::Vector3d point_b = Eigen::Vector3d::Zero();  ///< world frame
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  Eigen::VectorXd gradient;  ///< dd/dq, filled when requested
};

/** \brief Options common to every collision backend. */
struct CollisionOptions {
  double padding = 0.0;       ///< added around every robot body (the paper's tolerance width)
  ParameterSet parameters{};  ///< the backend's collision_backend.<name> section, validated
};

/** \brief Distance queries between a robot model and a world.
 *
 * Immutable after construction; queries are const and thread-safe. The robot
 * model must outlive the backend. Public methods validate the configuration and
 * then call the protected hooks that each backend implements. What a query computes
 * and keeps (link poses, scratch) lives in a QueryContext the caller passes, one per
 * thread; the calls without one use a context of the calling thread.
 */
class CollisionBackend {
 public:
  virtual ~CollisionBackend();
  CollisionBackend(const CollisionBackend&) = delete;
  CollisionBackend& operator=(const CollisionBackend&) = delete;

  /** \brief Least signed distance over robot-obstacle, robot-bounds and checked self pairs;
   *  the gradient from the same link poses. */
  DistanceResult distance(const Configuration& q, QueryContext& context, bool with_gradient = false) const;
  DistanceResult distance(const Configuration& q, bool with_gradient = false) const;
  /** \brief Whether any checked pair touches or overlaps (distance <= 0). */
  bool inCollision(const Configuration& q, QueryContext& context) const;
  bool inCollision(const Configuration& q) const;
  /** \brief distance() given link poses already computed (robot().linkPoses(q)), without the
   *  gradient: lets one backend wrap another, and callers that hold the poses reuse them. */
  DistanceResult distanceAt(const std::vector<Eigen::Isometry3d>& link_poses, QueryContext& context) const;
  DistanceResult distanceAt(const std::vector<Eigen::Isometry3d>& link_poses) const;
  /** \brief distanceAt() where only a distance below `enough` matters: exact when the least
   *  distance is below `enough`, otherwise some value >= enough (not a bound of the true
   *  least distance, which is >= enough too). Backends with a pair search skip the pairs that
   *  cannot come below it; PathChecker asks for what would certify a piece of a segment. */
  DistanceResult distanceBelowAt(const std::vector<Eigen::Isometry3d>& link_poses, double enough) const;

  const RobotModel& robot() const { return robot_; }
  const World& world() const { return world_; }
  const CollisionOptions& options() const { return options_; }
  /** \brief Short name of the backend ("planar_polygon", ...). */
  virtual std::string name() const = 0;
  /** \brief How this backend models a body's shape when not exactly ("convex hull of the
   *  mesh"); empty when exact. The body says whether the shape is a link's or an obstacle's. */
  virtual std::string approximationOf(const BodyRef& body, const Shape& shape) const;
  /** \brief How far this backend's model of a robot body may reach beyond the body (a sphere
   *  cover's stated overestimate); 0, the default, for models within the bodies (exact shapes,
   *  hulls). PathChecker widens the robot's sweep bounds of revolute joints by it: the
   *  model's points lie up to that much farther from the joint axes than the bodies'. */
  virtual double robotModelReach() const { return 0.0; }
  /** \brief What realises a result, in words: "forearm_link to obstacle 3 (table)", then
   *  how this backend approximates those bodies ("; bullet models forearm_link by the
   *  convex hull of the mesh"), so that a collision one backend reports and another does
   *  not explains itself. */
  std::string describe(const DistanceResult& result) const;
  /** \brief The shape of a robot body or obstacle; nullptr for the bounds or nothing. */
  const Shape* shapeOf(const BodyRef& ref) const;

 protected:
  CollisionBackend(const RobotModel& robot, World world, CollisionOptions options);

  /** \brief Least distance, given the link poses of q; gradient is left to the caller. Scratch
   *  buffers come from the context (context.scratch<T>(this)). */
  virtual DistanceResult doDistance(const std::vector<Eigen::Isometry3d>& link_poses,
                                    QueryContext& context) const = 0;
  /** \brief distanceBelowAt()'s hook; the default answers doDistance(). */
  virtual DistanceResult doDistanceBelow(const std::vector<Eigen::Isometry3d>& link_poses,
                                         QueryContext& context, double enough) const;
  /** \brief Boolean check; backends may override with an early-exit test. */
  virtual bool doInCollision(const std::vector<Eigen::Isometry3d>& link_poses, QueryContext& context) const;

 private:
  void validate(const Configuration& q) const;

  const RobotModel& robot_;
  World world_;
  CollisionOptions options_;
};

/** \brief dd/dq from the witness points, the normal and the links' point Jacobians:
 *  n^T (J_a(p_a) - J_b(p_b)), with J_b = 0 for obstacles and bounds; the Jacobians from the
 *  link poses of q given (RobotModel::pointJacobianAt). */
Eigen::VectorXd distanceGradient(const RobotModel& robot, const Configuration& q,
                                 const std::vector<Eigen::Isometry3d>& link_poses,
                                 const DistanceResult& result);
Eigen::VectorXd distanceGradient(const RobotModel& robot, const Configuration& q,
                                 const DistanceResult& result);

}  // namespace varplan
