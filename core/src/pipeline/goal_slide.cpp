// The free end of a pose goal: the goal may move along the goal set (the configurations at
// which the link has the pose) wherever that shortens the path. At a shortest path's free end
// the path arrives orthogonally to the goal set (the transversality condition, W q'(1) in the
// range of the task Jacobian's transpose); here, from each path point, the goal-set point
// nearest it is found by null-space steps re-projected by inverse kinematics, and the path is
// ended there by one straight segment when that segment is certified and shortens the tail.
#include <algorithm>

#include "pipeline_internal.h"
#include "varplan/pipeline/inverse_kinematics.h"

namespace varplan::detail {
namespace {

constexpr int kSlideSteps = 20;
constexpr double kMaxSlideStep = 0.2;  // rad (or m) per null-space step
constexpr double kLeastGain = 1e-6;    // internal units: a shorter tail gains at least this

bool reaches(const RobotModel& robot, int link, const PoseGoal& pose, const Configuration& q) {
  return robot.withinLimits(q) && withinTolerance(poseError(robot, q, link, pose), pose);
}

/** From goal-set point g towards `toward` within the goal set: the step projected onto the
 *  Jacobian's null space, re-projected onto the pose, while it brings g closer. */
Configuration slideToward(const RobotModel& robot, int link, const PoseGoal& pose, Configuration g,
                          const Configuration& toward) {
  for (int k = 0; k < kSlideSteps; ++k) {
    const Eigen::MatrixXd jacobian = linkJacobian(robot, g, link);
    const Eigen::MatrixXd projector = Eigen::MatrixXd::Identity(robot.dof(), robot.dof()) -
                                      jacobian.completeOrthogonalDecomposition().pseudoInverse() * jacobian;
    Eigen::VectorXd step = projector * (toward - g);
    if (step.norm() < kLeastGain) break;
    if (step.norm() > kMaxSlideStep) step *= kMaxSlideStep / step.norm();
    const Configuration trial = solveInverseKinematics(robot, link, pose, g + step);
    if (!reaches(robot, link, pose, trial) || (trial - toward).norm() >= (g - toward).norm()) break;
    g = trial;
  }
  return g;
}

}  // namespace

GoalSlide slideGoal(const Scene& scene, int link, const PoseGoal& pose, const Path& path, double keep) {
  GoalSlide best;
  if (path.size() < 2) return best;
  std::vector<double> tail(path.size(), 0.0);  // the path's length from point k to its end
  for (std::size_t k = path.size() - 1; k-- > 0;) tail[k] = tail[k + 1] + (path[k + 1] - path[k]).norm();
  Configuration goal = path.back();
  for (std::size_t k = path.size() - 1; k-- > 0;) {
    goal = slideToward(*scene.robot, link, pose, goal, path[k]);
    const double gain = tail[k] - (goal - path[k]).norm();
    if (gain <= best.gain + kLeastGain || !reaches(*scene.robot, link, pose, goal)) continue;
    const double clearance = scene.checker->pathDistance({path[k], goal}).lower_bound;
    if (!(clearance > 0.0 && clearance >= keep)) continue;
    best.from_point = static_cast<int>(k);
    best.gain = gain;
    best.goal = goal;
  }
  return best;
}

}  // namespace varplan::detail
