#pragma once
/** \file
 * \brief The robot-model interface: joints, kinematics and collision bodies.
 */
#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "varplan/plugin/geometry.h"
#include "varplan/plugin/types.h"

namespace varplan {

/** \brief The most joints and links a robot may have (a robot file beyond them is invalid
 *  input): well above any hyper-redundant chain of the literature, and small enough that
 *  the per-link work (self-collision pairs, mesh x joints unknowns) stays bounded. */
inline constexpr int kMaxRobotJoints = 256;
inline constexpr int kMaxRobotLinks = 1024;

/** \brief Where a robot model is read from, with the problem's robot options. */
struct RobotSource {
  std::filesystem::path file;  ///< the robot file (also names errors and anchors relative paths)
  std::string text;            ///< if not empty, parsed instead of reading `file`
  std::filesystem::path srdf;  ///< URDF robots: SRDF whose disable_collisions pairs are allowed
  std::vector<std::string> tip_links;
  std::vector<std::pair<std::string, std::string>> allowed_collisions;
};

/** \brief A serial (or tree) kinematic chain with rigid collision bodies on its links.
 *
 * Immutable after construction: every query is const and thread-safe.
 * Link poses are world frames; each link's collision bodies have poses in its
 * link frame. Joint values are in internal units (radians, metres).
 */
class RobotModel {
 public:
  virtual ~RobotModel();

  /** \brief A number no other model built in this process has (a copy shares it): what a
   *  QueryContext keys its link poses by, since an address may be reused by a later model. */
  std::uint64_t instanceId() const { return instance_id_; }

  /** \brief Number of joints (degrees of freedom). */
  virtual int dof() const = 0;
  virtual JointKind jointKind(int joint) const = 0;
  virtual std::string jointName(int joint) const = 0;
  /** \brief Limits of a joint; an unbounded joint returns [-inf, inf]. */
  virtual JointLimit jointLimit(int joint) const = 0;

  virtual int linkCount() const = 0;
  virtual std::string linkName(int link) const = 0;
  /** \brief Collision bodies of a link, posed in the link frame. */
  virtual const std::vector<Body>& linkBodies(int link) const = 0;

  /** \brief World pose of every link frame at configuration q (forward kinematics). */
  virtual std::vector<Eigen::Isometry3d> linkPoses(const Configuration& q) const = 0;

  /** \brief Geometric Jacobian (3 x dof) of the velocity of a point fixed to a link.
   *  \param point world coordinates of the point at configuration q. */
  virtual Eigen::Matrix3Xd pointJacobian(const Configuration& q, int link,
                                         const Eigen::Vector3d& point) const = 0;
  /** \brief pointJacobian() given the link poses of q (linkPoses(q)), for callers that hold
   *  them: a model that builds its Jacobians from link poses overrides this and spares the
   *  forward kinematics. Default: pointJacobian(q, link, point). */
  virtual Eigen::Matrix3Xd pointJacobianAt(const Configuration& q,
                                           const std::vector<Eigen::Isometry3d>& link_poses, int link,
                                           const Eigen::Vector3d& point) const;

  /** \brief Pairs of links (a < b) checked against each other for self-collision. */
  virtual const std::vector<std::pair<int, int>>& selfCollisionPairs() const = 0;

  /** \brief For each joint j, a bound r_j on the speed of any point of any collision
   *  body per unit speed of joint j, relative to the world and to any link not moved
   *  by j. Along a straight joint-space segment no point then travels further than
   *  sum_j r_j |dq_j|: the basis of the certified continuous check. */
  virtual Eigen::VectorXd sweepBounds() const = 0;
  /** \brief The same bound at one configuration, given its link poses: rho_j(q) bounds the
   *  speed per unit speed of joint j of every collision body point at q (its distance from
   *  joint j's axis; 1 for a prismatic joint), no more than sweepBounds(). It may change along
   *  a segment no faster than sum_k sweepBounds()_k |dq_k|, which PathChecker relies on to
   *  bound how fast a piece of a segment sweeps (a bent arm sweeps less than a stretched one).
   *  Default: sweepBounds(), whatever the configuration. */
  virtual Eigen::VectorXd sweepBoundsAt(const std::vector<Eigen::Isometry3d>& link_poses) const;

  /** \brief True when every body is planar and every joint moves in the xy-plane. */
  virtual bool isPlanar() const = 0;

  /** \brief Whether q lies within the joint limits (inclusive). */
  bool withinLimits(const Configuration& q) const;
  /** \brief jointName() of every joint, in configuration order. */
  std::vector<std::string> jointNames() const;

 private:
  static std::uint64_t nextInstanceId();
  std::uint64_t instance_id_ = nextInstanceId();
};

}  // namespace varplan
