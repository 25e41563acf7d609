// Damped least squares (Levenberg-Marquardt) on a link's pose error, in units of the goal's
// tolerances so that metres and radians weigh alike.
#include "varplan/pipeline/inverse_kinematics.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace varplan {
namespace {

constexpr int kMaxIterations = 200;
constexpr double kMaxDamping = 1e6;  // larger: no step helps any more
constexpr double kDistinct = 0.1;    // solutions closer than this in every joint are one

/** [position error / tolerance; rotation vector / tolerance] of a link at q. */
Eigen::Matrix<double, 6, 1> scaledError(const RobotModel& robot, const Configuration& q, int link,
                                        const PoseGoal& goal) {
  const Eigen::Isometry3d pose = robot.linkPoses(q).at(std::size_t(link));
  const Eigen::AngleAxisd rotation(goal.orientation.toRotationMatrix() * pose.linear().transpose());
  Eigen::Matrix<double, 6, 1> e;
  e.head<3>() = (goal.position - pose.translation()) / goal.position_tolerance;
  e.tail<3>() = rotation.angle() * rotation.axis() / goal.orientation_tolerance;
  return e;
}

double drawWithin(const JointLimit& limit, JointKind kind, std::mt19937_64& rng) {
  const double span = kind == JointKind::Revolute ? M_PI : 1.0;  // for unbounded joints
  const double lower = std::isfinite(limit.lower) ? limit.lower : -span;
  const double upper = std::isfinite(limit.upper) ? limit.upper : span;
  return std::uniform_real_distribution<double>(lower, upper)(rng);
}

Configuration clamped(const RobotModel& robot, Configuration q) {
  for (int j = 0; j < robot.dof(); ++j)
    q[j] = std::clamp(q[j], robot.jointLimit(j).lower, robot.jointLimit(j).upper);
  return q;
}

double badness(const PoseError& e, const PoseGoal& goal) {
  return e.position / goal.position_tolerance + e.orientation / goal.orientation_tolerance;
}

void sortByDistanceFrom(const Configuration& start, GoalSearch& search) {
  std::vector<std::size_t> order(search.solutions.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return (search.solutions[a] - start).norm() < (search.solutions[b] - start).norm();
  });
  std::vector<Configuration> solutions;
  std::vector<PoseError> errors;
  for (std::size_t k : order) {
    solutions.push_back(search.solutions[k]);
    errors.push_back(search.errors[k]);
  }
  search.solutions = std::move(solutions);
  search.errors = std::move(errors);
}

}  // namespace

int findLink(const RobotModel& robot, const std::string& name) {
  for (int link = 0; link < robot.linkCount(); ++link) {
    if (robot.linkName(link) == name) return link;
  }
  return -1;
}

Eigen::MatrixXd linkJacobian(const RobotModel& robot, const Configuration& q, int link) {
  const Eigen::Vector3d origin = robot.linkPoses(q).at(std::size_t(link)).translation();
  const Eigen::Matrix3Xd at_origin = robot.pointJacobian(q, link, origin);
  // A point offset by e moves at v + w x e: w x e_x = (0, wz, -wy), w x e_y = (-wz, 0, wx).
  const Eigen::Matrix3Xd along_x =
      robot.pointJacobian(q, link, origin + Eigen::Vector3d::UnitX()) - at_origin;
  const Eigen::Matrix3Xd along_y =
      robot.pointJacobian(q, link, origin + Eigen::Vector3d::UnitY()) - at_origin;
  Eigen::MatrixXd jacobian(6, robot.dof());
  jacobian.topRows<3>() = at_origin;
  jacobian.row(3) = along_y.row(2);
  jacobian.row(4) = -along_x.row(2);
  jacobian.row(5) = along_x.row(1);
  return jacobian;
}

PoseError poseError(const RobotModel& robot, const Configuration& q, int link, const PoseGoal& goal) {
  const Eigen::Matrix<double, 6, 1> e = scaledError(robot, q, link, goal);
  return {e.head<3>().norm() * goal.position_tolerance, e.tail<3>().norm() * goal.orientation_tolerance};
}

bool withinTolerance(const PoseError& error, const PoseGoal& goal) {
  return error.position <= goal.position_tolerance && error.orientation <= goal.orientation_tolerance;
}

Configuration solveInverseKinematics(const RobotModel& robot, int link, const PoseGoal& goal,
                                     Configuration q) {
  q = clamped(robot, std::move(q));
  Eigen::Matrix<double, 6, 1> error = scaledError(robot, q, link, goal);
  Eigen::DiagonalMatrix<double, 6> scale;
  scale.diagonal() << Eigen::Vector3d::Constant(1.0 / goal.position_tolerance),
      Eigen::Vector3d::Constant(1.0 / goal.orientation_tolerance);
  double damping = 1.0;
  for (int iteration = 0; iteration < kMaxIterations && damping < kMaxDamping; ++iteration) {
    if (error.head<3>().norm() <= 0.1 && error.tail<3>().norm() <= 0.1) break;  // a tenth of each tolerance
    const Eigen::MatrixXd jacobian = scale * linkJacobian(robot, q, link);
    const Eigen::Matrix<double, 6, 6> normal =
        jacobian * jacobian.transpose() + damping * Eigen::Matrix<double, 6, 6>::Identity();
    const Eigen::VectorXd step = jacobian.transpose() * normal.ldlt().solve(error);
    const Configuration trial = clamped(robot, q + step);
    const Eigen::Matrix<double, 6, 1> trial_error = scaledError(robot, trial, link, goal);
    if (trial_error.squaredNorm() < error.squaredNorm()) {
      q = trial;
      error = trial_error;
      damping = std::max(damping / 3.0, 1e-9);
    } else {
      damping *= 4.0;
    }
  }
  return q;
}

GoalSearch findGoalConfigurations(const RobotModel& robot, const CollisionBackend& backend, int link,
                                  const PoseGoal& goal, const Configuration& start, std::uint64_t rng_seed,
                                  std::chrono::steady_clock::time_point deadline) {
  GoalSearch search;
  search.closest = {INFINITY, INFINITY};
  std::mt19937_64 rng(rng_seed);
  while (search.attempts < goal.attempts && static_cast<int>(search.solutions.size()) < goal.solutions &&
         std::chrono::steady_clock::now() < deadline) {
    Configuration q0 = start;
    if (search.attempts > 0) {
      for (int j = 0; j < robot.dof(); ++j) q0[j] = drawWithin(robot.jointLimit(j), robot.jointKind(j), rng);
    }
    ++search.attempts;
    const Configuration q = solveInverseKinematics(robot, link, goal, q0);
    const PoseError error = poseError(robot, q, link, goal);
    if (badness(error, goal) < badness(search.closest, goal)) search.closest = error;
    if (!withinTolerance(error, goal)) continue;
    ++search.reached;
    const DistanceResult distance = backend.distance(q);
    if (!(distance.distance > 0.0)) {
      if (search.colliding++ == 0) search.collision = backend.describe(distance);
      continue;
    }
    const bool repeated =
        std::any_of(search.solutions.begin(), search.solutions.end(),
                    [&](const Configuration& s) { return (s - q).cwiseAbs().maxCoeff() < kDistinct; });
    if (repeated) continue;
    search.solutions.push_back(q);
    search.errors.push_back(error);
  }
  sortByDistanceFrom(start, search);
  return search;
}

}  // namespace varplan
