#pragma once
/** \file
 * \brief Inverse kinematics for a link pose: damped least squares on the model's Jacobians,
 *  restarted from the start configuration and from random configurations inside the joint
 *  limits, keeping the collision-free solutions.
 */
#include <chrono>
#include <cstdint>
#include <string>

#include "varplan/pipeline/problem.h"
#include "varplan/plugin/collision_backend.h"

namespace varplan {

/** \brief How far a link's pose is from a target: metres and radians. */
struct PoseError {
  double position = 0.0;
  double orientation = 0.0;
};

/** \brief The index of the link named `name`, or -1. */
int findLink(const RobotModel& robot, const std::string& name);

/** \brief The 6 x dof Jacobian of a link frame: rows 0-2 its origin's velocity, rows 3-5 its
 *  angular velocity (world frame), from RobotModel::pointJacobian at three points. */
Eigen::MatrixXd linkJacobian(const RobotModel& robot, const Configuration& q, int link);

PoseError poseError(const RobotModel& robot, const Configuration& q, int link, const PoseGoal& goal);
/** \brief Whether an error is within both of the goal's tolerances. */
bool withinTolerance(const PoseError& error, const PoseGoal& goal);

/** \brief Damped least squares from `q`, clamped to the joint limits, until the pose is within
 *  a tenth of the goal's tolerances or the steps stop helping. The result is within the limits
 *  whether or not it reaches the pose. */
Configuration solveInverseKinematics(const RobotModel& robot, int link, const PoseGoal& goal,
                                     Configuration q);

/** \brief What findGoalConfigurations() found. */
struct GoalSearch {
  std::vector<Configuration> solutions;  ///< distinct, within limits, free; nearest the start first
  std::vector<PoseError> errors;         ///< of each solution
  int attempts = 0;
  int reached = 0;        ///< attempts that ended within tolerance
  int colliding = 0;      ///< of those, in collision
  PoseError closest;      ///< the best error of any attempt (for the no_goal message)
  std::string collision;  ///< the bodies of the first colliding solution
};

/** \brief Starts from `start`, then from configurations drawn (rng_seed) uniformly within the
 *  limits, until goal.solutions distinct free solutions, goal.attempts starts, or `deadline`. */
GoalSearch findGoalConfigurations(const RobotModel& robot, const CollisionBackend& backend, int link,
                                  const PoseGoal& goal, const Configuration& start, std::uint64_t rng_seed,
                                  std::chrono::steady_clock::time_point deadline);

}  // namespace varplan
