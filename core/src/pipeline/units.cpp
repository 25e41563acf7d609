// Conversions between the problem's units (angle_unit) and the internal ones (radians, metres).
#include <cmath>

#include "pipeline_internal.h"
#include "varplan/plugin/errors.h"

namespace varplan {
using detail::angleScale;
using detail::locate;

Configuration toInternal(const Problem& problem, const RobotModel& robot, const std::vector<double>& values,
                         const std::string& key) {
  if (static_cast<int>(values.size()) != robot.dof()) {
    throw InputError(locate(problem, key), key + " has " + std::to_string(values.size()) +
                                               " values but the robot has " + std::to_string(robot.dof()) +
                                               " joints");
  }
  Configuration q(robot.dof());
  for (int j = 0; j < robot.dof(); ++j) {
    if (!std::isfinite(values[j])) throw InputError(locate(problem, key), key + " has a non-finite value");
    q[j] = robot.jointKind(j) == JointKind::Revolute ? values[j] / angleScale(problem) : values[j];
  }
  return q;
}

Path toInternalPath(const Problem& problem, const RobotModel& robot, const Path& path) {
  Path out;
  out.reserve(path.size());
  for (const Configuration& q : path) {
    out.push_back(toInternal(problem, robot, std::vector<double>(q.data(), q.data() + q.size()), "path"));
  }
  return out;
}

std::vector<double> toProblemUnits(const Problem& problem, const RobotModel& robot, const Configuration& q) {
  std::vector<double> out(static_cast<std::size_t>(q.size()));
  for (int j = 0; j < robot.dof(); ++j) {
    out[j] = robot.jointKind(j) == JointKind::Revolute ? q[j] * angleScale(problem) : q[j];
  }
  return out;
}

Path toProblemPath(const Problem& problem, const RobotModel& robot, const Path& path) {
  Path out;
  out.reserve(path.size());
  for (const Configuration& q : path) {
    const std::vector<double> values = toProblemUnits(problem, robot, q);
    out.push_back(Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size())));
  }
  // The contract: the path begins and ends exactly at the values of the problem file.
  if (!out.empty()) {
    out.front() = Eigen::Map<const Eigen::VectorXd>(problem.start.data(),
                                                    static_cast<Eigen::Index>(problem.start.size()));
    out.back() = Eigen::Map<const Eigen::VectorXd>(problem.goal.data(),
                                                   static_cast<Eigen::Index>(problem.goal.size()));
  }
  return out;
}

}  // namespace varplan
