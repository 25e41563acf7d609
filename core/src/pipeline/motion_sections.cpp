// The goal_pose and trajectory sections of a problem file, read strictly.
#include "motion_sections.h"

#include <cmath>

#include "pipeline_internal.h"
#include "varplan/pipeline/inverse_kinematics.h"
#include "varplan/plugin/errors.h"

namespace varplan::detail {
namespace {

constexpr double kUnitQuaternionSlack = 1e-3;  // a quaternion further from norm 1 is refused

std::vector<double> finiteNumbers(const Fields& fields, const char* key, std::size_t count) {
  const std::vector<double> values = fields.numbers(key);
  if (values.size() != count)
    fields.fail(key, "expected " + std::to_string(count) + " numbers, got " + std::to_string(values.size()));
  for (double v : values) {
    if (!std::isfinite(v)) fields.fail(key, "every value must be a finite number");
  }
  return values;
}

double positive(const Fields& fields, const char* key, double fallback) {
  const double value = fields.number(key, fallback);
  if (!(value > 0.0) || !std::isfinite(value)) fields.fail(key, "must be a positive finite number");
  return value;
}

Eigen::Quaterniond readOrientation(const Fields& pose) {
  if (pose.has("orientation") == pose.has("rpy"))
    pose.fail(pose.has("rpy") ? "rpy" : "link", "give the orientation as either `orientation` or `rpy`");
  if (pose.has("rpy")) {  // URDF's convention: roll about x, then pitch about y, then yaw about z
    const std::vector<double> rpy = finiteNumbers(pose, "rpy", 3);
    return Eigen::Quaterniond(Eigen::AngleAxisd(rpy[2], Eigen::Vector3d::UnitZ()) *
                              Eigen::AngleAxisd(rpy[1], Eigen::Vector3d::UnitY()) *
                              Eigen::AngleAxisd(rpy[0], Eigen::Vector3d::UnitX()));
  }
  const std::vector<double> xyzw = finiteNumbers(pose, "orientation", 4);
  Eigen::Quaterniond q(xyzw[3], xyzw[0], xyzw[1], xyzw[2]);
  if (std::abs(q.norm() - 1.0) > kUnitQuaternionSlack) {
    pose.fail("orientation",
              "must be a unit quaternion [x, y, z, w]; its norm is " + std::to_string(q.norm()));
  }
  return q.normalized();
}

constexpr double kLeastLimit = 1e-6, kGreatestLimit = 1e6;  // angle_unit/s (or /s^2)
constexpr double kLongestSearch = 1e6;                      // s: goal_pose.time_limit

/** One value for every joint or one per joint, each within [kLeastLimit, kGreatestLimit]
 *  (beyond them the profile's squared speeds underflow or overflow). */
std::vector<double> limitValues(const Fields& fields, const char* key) {
  const YAML::Node node = fields.node(key);
  const std::vector<double> values =
      node.IsScalar() ? std::vector<double>{fields.number(key)} : fields.numbers(key);
  if (values.empty()) fields.fail(key, "expected one number or one per joint");
  for (double v : values) {
    if (!(v > 0.0) || !std::isfinite(v)) fields.fail(key, "every value must be a positive finite number");
    if (v < kLeastLimit || v > kGreatestLimit) fields.fail(key, "every value must be from 1e-06 to 1e+06");
  }
  return values;
}

}  // namespace

PoseGoal readGoalPose(const Fields& doc) {
  const Fields pose = doc.map("goal_pose");
  pose.allowOnly({"link", "position", "orientation", "rpy", "position_tolerance", "orientation_tolerance",
                  "solutions", "attempts", "time_limit", "slide"});
  PoseGoal goal;
  goal.link = pose.string("link");
  const std::vector<double> position = finiteNumbers(pose, "position", 3);
  goal.position = Eigen::Vector3d(position[0], position[1], position[2]);
  goal.orientation = readOrientation(pose);
  goal.position_tolerance = positive(pose, "position_tolerance", goal.position_tolerance);
  goal.orientation_tolerance = positive(pose, "orientation_tolerance", goal.orientation_tolerance);
  goal.solutions = pose.integerIn("solutions", goal.solutions, 1, kMaxGoalPoseSolutions);
  goal.attempts = pose.integerIn("attempts", goal.attempts, 1, kMaxGoalPoseAttempts);
  goal.time_limit = positive(pose, "time_limit", goal.time_limit);
  if (goal.time_limit > kLongestSearch) pose.fail("time_limit", "must be at most 1e+06 s");
  goal.slide = pose.boolean("slide", goal.slide);
  return goal;
}

void readTrajectory(const Fields& doc, TrajectoryOptions& options) {
  const Fields t = doc.map("trajectory");
  t.allowOnly({"max_velocity", "max_acceleration", "sample_period", "max_deviation"});
  if (t.has("max_velocity")) options.max_velocity = limitValues(t, "max_velocity");
  if (t.has("max_acceleration")) options.max_acceleration = limitValues(t, "max_acceleration");
  options.sample_period = positive(t, "sample_period", options.sample_period);
  if (t.has("max_deviation")) {
    options.max_deviation = t.number("max_deviation");
    if (!(*options.max_deviation >= 0.0) || !std::isfinite(*options.max_deviation))
      t.fail("max_deviation", "must be a finite number >= 0 (angle_unit)");
  }
}

void validateMotionOptions(const Problem& problem, const RobotModel& robot) {
  if (problem.goal_pose && findLink(robot, problem.goal_pose->link) < 0) {
    throw InputError(locate(problem, "goal_pose.link"),
                     "goal_pose.link: the robot has no link named '" + problem.goal_pose->link + "'");
  }
  const std::pair<const char*, const std::vector<double>*> limits[] = {
      {"max_velocity", &problem.trajectory.max_velocity},
      {"max_acceleration", &problem.trajectory.max_acceleration}};
  for (const auto& [key, values] : limits) {
    if (values->empty() || values->size() == 1 || static_cast<int>(values->size()) == robot.dof()) continue;
    throw InputError(locate(problem, std::string("trajectory.") + key),
                     std::string("trajectory.") + key + " has " + std::to_string(values->size()) +
                         " values but the robot has " + std::to_string(robot.dof()) +
                         " joints (give one value for all, or one per joint)");
  }
}

}  // namespace varplan::detail
