#pragma once
// Readers of the problem file's goal_pose and trajectory sections; not installed.
#include "varplan/kit/loading/yaml_fields.h"
#include "varplan/pipeline/problem.h"

namespace varplan::detail {

/** goal_pose: link, position, orientation (quaternion) or rpy, tolerances, search limits. */
PoseGoal readGoalPose(const Fields& doc);
/** trajectory: max_velocity, max_acceleration (one value or one per joint), sample_period,
 *  max_deviation. */
void readTrajectory(const Fields& doc, TrajectoryOptions& options);

/** Against the robot: the goal_pose link exists, the trajectory limits have one value or one
 *  per joint. InputError naming the key otherwise. */
void validateMotionOptions(const Problem& problem, const RobotModel& robot);

}  // namespace varplan::detail
