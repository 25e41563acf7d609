// `--trajectory`: the returned path blended at its corners and timed under the joints' velocity
// and acceleration limits; the samples, taken as a path, are certified like any path, and the
// blends are tightened (at last to none: rest at every corner) until they are.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "pipeline_internal.h"
#include "varplan/kit/trajectory/time_parametrization.h"
#include "varplan/plugin/errors.h"

namespace varplan::detail {
namespace {

constexpr double kDefaultDeviation = 0.05;  // rad of joint space a blend may cut a corner by
constexpr double kDefaultVelocity = 1.0;    // rad/s (m/s) for joints whose robot file gives none
constexpr double kAccelerationTime = 0.5;   // s: the default acceleration reaches full speed in it
constexpr double kMaxSamples = 1.0e6;
constexpr int kBlendTries = 4;  // deviations tried (each a quarter of the last) before none

/** Problem units per internal unit of joint j (angle_unit per radian, 1 for prismatic). */
double unitScale(const Problem& problem, const RobotModel& robot, int j) {
  return robot.jointKind(j) == JointKind::Revolute ? angleScale(problem) : 1.0;
}

/** The problem's values (one for all or one per joint: buildScene checked) in internal units. */
Eigen::VectorXd limitVector(const Problem& problem, const RobotModel& robot,
                            const std::vector<double>& values, const Eigen::VectorXd& fallback) {
  if (values.empty()) return fallback;
  Eigen::VectorXd out(robot.dof());
  for (int j = 0; j < robot.dof(); ++j)
    out[j] = (values.size() == 1 ? values[0] : values[std::size_t(j)]) / unitScale(problem, robot, j);
  return out;
}

JointMotionLimits motionLimits(const Problem& problem, const RobotModel& robot) {
  Eigen::VectorXd velocity(robot.dof());
  for (int j = 0; j < robot.dof(); ++j) {
    const double limit = robot.jointLimit(j).velocity;
    // A robot file's absurd limit is held to the range the section accepts (docs/motion.md).
    velocity[j] = std::isfinite(limit) && limit > 0.0 ? std::clamp(limit, 1e-6, 1e6) : kDefaultVelocity;
  }
  JointMotionLimits limits;
  limits.max_velocity = limitVector(problem, robot, problem.trajectory.max_velocity, velocity);
  limits.max_acceleration = limitVector(problem, robot, problem.trajectory.max_acceleration,
                                        limits.max_velocity / kAccelerationTime);
  return limits;
}

Path toProblemRates(const Problem& problem, const RobotModel& robot, const Path& rates) {
  Path out = rates;
  for (Configuration& r : out) {
    for (int j = 0; j < robot.dof(); ++j) r[j] *= unitScale(problem, robot, j);
  }
  return out;
}

void recordTrajectoryParameters(const Problem& problem, const RobotModel& robot,
                                const JointMotionLimits& limits, double deviation, PlanResult& result) {
  std::vector<double> velocity, acceleration;
  for (int j = 0; j < robot.dof(); ++j) {
    velocity.push_back(limits.max_velocity[j] * unitScale(problem, robot, j));
    acceleration.push_back(limits.max_acceleration[j] * unitScale(problem, robot, j));
  }
  result.parameters["trajectory.max_velocity"] = velocity;
  result.parameters["trajectory.max_acceleration"] = acceleration;
  result.parameters["trajectory.sample_period"] = problem.trajectory.sample_period;
  result.parameters["trajectory.max_deviation"] = deviation * angleScale(problem);
}

}  // namespace

void trajectoryStage(const Problem& problem, const Scene& scene, const PlanOptions& options,
                     PlanResult& result) {
  if (!options.trajectory || result.status != PlanStatus::Success || result.path.empty()) return;
  const auto started = std::chrono::steady_clock::now();
  const RobotModel& robot = *scene.robot;
  const JointMotionLimits limits = motionLimits(problem, robot);
  const Path path = toInternalPath(problem, robot, result.path);
  double deviation = problem.trajectory.max_deviation
                         ? *problem.trajectory.max_deviation / angleScale(problem)
                         : kDefaultDeviation;
  recordTrajectoryParameters(problem, robot, limits, deviation, result);
  for (int attempt = 0;; ++attempt) {
    if (attempt == kBlendTries) deviation = 0.0;
    const BlendedPath blended(path, deviation);
    const TimeProfile profile = timeOptimalProfile(blended, limits);
    if (!std::isfinite(profile.duration()))  // a stall inside the path: a defect, not the input's
      throw std::runtime_error("trajectory: the time profile stalls (infinite duration)");
    if (profile.duration() / problem.trajectory.sample_period > kMaxSamples) {
      throw InputError(locate(problem, "trajectory.sample_period"),
                       "trajectory.sample_period: the motion lasts " + formatDouble(profile.duration()) +
                           " s, more than " + formatDouble(kMaxSamples) + " samples at this period");
    }
    Trajectory timed = sampleTrajectory(blended, profile, problem.trajectory.sample_period);
    if (timed.times.empty()) {  // start and goal are one configuration: one sample, at rest
      timed.times = {0.0};
      timed.positions = {path.front()};
      timed.velocities = timed.accelerations = {Configuration::Zero(robot.dof())};
    }
    timed.positions.front() = path.front();
    timed.positions.back() = path.back();
    const double clearance = scene.checker->pathDistance(timed.positions).lower_bound;
    if (!(clearance > 0.0) && deviation > 0.0) {
      deviation /= 4.0;
      continue;
    }
    if (!(clearance > 0.0)) {  // resting at every corner follows the certified path itself
      result.message += (result.message.empty() ? "" : "; ") +
                        std::string("trajectory: the samples could not be certified");
      return;
    }
    TrajectoryReport report;
    report.times = timed.times;
    report.positions = toProblemPath(problem, robot, timed.positions);
    report.positions.front() = result.path.front();
    report.positions.back() = result.path.back();
    report.velocities = toProblemRates(problem, robot, timed.velocities);
    report.accelerations = toProblemRates(problem, robot, timed.accelerations);
    report.duration = timed.duration();
    report.per_segment_duration = restToRestDuration(path, limits);
    report.max_deviation = deviation * angleScale(problem);
    report.min_distance = clearance;
    report.time_s = secondsSince(started);
    result.trajectory = std::move(report);
    return;
  }
}

}  // namespace varplan::detail
