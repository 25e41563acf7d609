#include "varplan/plugin/robot_model.h"

namespace varplan {

RobotModel::~RobotModel() = default;

Eigen::VectorXd RobotModel::sweepBoundsAt(const std::vector<Eigen::Isometry3d>&) const {
  return sweepBounds();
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
