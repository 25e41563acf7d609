#include "varplan/core/collision_backend.h"

#include <sstream>
#include <stdexcept>

namespace varplan {

CollisionBackend::CollisionBackend(const RobotModel& robot, World world, CollisionOptions options)
    : robot_(robot), world_(std::move(world)), options_(options) {}

CollisionBackend::~CollisionBackend() = default;

void CollisionBackend::validate(const Configuration& q) const {
  if (q.size() != robot_.dof()) {
    std::ostringstream message;
    message << name() << ": configuration has " << q.size() << " values, the robot has " << robot_.dof()
            << " joints";
    throw std::invalid_argument(message.str());
  }
  if (!q.allFinite()) throw std::invalid_argument(name() + ": configuration is not finite");
}

DistanceResult CollisionBackend::distance(const Configuration& q, bool with_gradient) const {
  validate(q);
  DistanceResult result = doDistance(robot_.linkPoses(q));
  if (with_gradient) result.gradient = distanceGradient(robot_, q, result);
  return result;
}

bool CollisionBackend::inCollision(const Configuration& q) const {
  validate(q);
  return doInCollision(robot_.linkPoses(q));
}

std::string CollisionBackend::approximationOf(const Shape&) const {
  return "";
}

bool CollisionBackend::doInCollision(const std::vector<Eigen::Isometry3d>& link_poses) const {
  return doDistance(link_poses).distance <= 0.0;
}

Eigen::VectorXd distanceGradient(const RobotModel& robot, const Configuration& q,
                                 const DistanceResult& result) {
  Eigen::VectorXd gradient = Eigen::VectorXd::Zero(robot.dof());
  if (result.body_a.kind != BodyRef::Kind::RobotLink) return gradient;
  gradient =
      (result.normal.transpose() * robot.pointJacobian(q, result.body_a.index, result.point_a)).transpose();
  if (result.body_b.kind == BodyRef::Kind::RobotLink) {
    gradient -=
        (result.normal.transpose() * robot.pointJacobian(q, result.body_b.index, result.point_b)).transpose();
  }
  return gradient;
}

}  // namespace varplan
