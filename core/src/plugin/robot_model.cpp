#include "varplan/plugin/robot_model.h"

#include <atomic>

namespace varplan {

RobotModel::~RobotModel() = default;

std::uint64_t RobotModel::nextInstanceId() {
  static std::atomic<std::uint64_t> next{1};
  return next.fetch_add(1, std::memory_order_relaxed);
}

Eigen::VectorXd RobotModel::sweepBoundsAt(const std::vector<Eigen::Isometry3d>&) const {
  return sweepBounds();
}

Eigen::Matrix3Xd RobotModel::pointJacobianAt(const Configuration& q, const std::vector<Eigen::Isometry3d>&,
                                             int link, const Eigen::Vector3d& point) const {
  return pointJacobian(q, link, point);
}

bool RobotModel::withinLimits(const Configuration& q) const {
  if (q.size() != dof()) return false;
  for (int j = 0; j < dof(); ++j) {
    const JointLimit limit = jointLimit(j);
    if (!(q[j] >= limit.lower && q[j] <= limit.upper)) return false;
  }
  return true;
}

std::vector<std::string> RobotModel::jointNames() const {
  std::vector<std::string> names;
  for (int j = 0; j < dof(); ++j) names.push_back(jointName(j));
  return names;
}

}  // namespace varplan
