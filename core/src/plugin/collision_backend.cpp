#include "varplan/plugin/collision_backend.h"

#include "varplan/plugin/errors.h"

#include <algorithm>
#include <cmath>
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

/** Runs a plugin's query; a fault it throws comes out naming the backend (exit 3 says whose). */
template <typename Query>
auto namingFaults(const CollisionBackend& backend, Query&& query) {
  try {
    return query();
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& fault) {
    throw std::runtime_error("collision backend '" + backend.name() + "' failed: " + fault.what());
  }
}

namespace {

/** The context of the calls that pass none: one per thread, as the calls may come from any. */
QueryContext& threadContext() {
  thread_local QueryContext context;
  return context;
}

}  // namespace

DistanceResult CollisionBackend::distanceAt(const std::vector<Eigen::Isometry3d>& link_poses) const {
  return distanceAt(link_poses, threadContext());
}

DistanceResult CollisionBackend::distanceAt(const std::vector<Eigen::Isometry3d>& link_poses,
                                            QueryContext& context) const {
  DistanceResult result = namingFaults(*this, [&] { return doDistance(link_poses, context); });
  // A plugin's fault, never to be read as "far away": NaN compares false with every floor.
  if (std::isnan(result.distance)) {
    throw std::runtime_error("collision backend '" + name() + "' returned a distance that is not a number");
  }
  return result;
}

DistanceResult CollisionBackend::distanceBelowAt(const std::vector<Eigen::Isometry3d>& link_poses,
                                                 double enough) const {
  QueryContext& context = threadContext();
  DistanceResult result = namingFaults(*this, [&] { return doDistanceBelow(link_poses, context, enough); });
  if (std::isnan(result.distance)) {
    throw std::runtime_error("collision backend '" + name() + "' returned a distance that is not a number");
  }
  return result;
}

DistanceResult CollisionBackend::doDistanceBelow(const std::vector<Eigen::Isometry3d>& link_poses,
                                                 QueryContext& context, double) const {
  return doDistance(link_poses, context);
}

DistanceResult CollisionBackend::distance(const Configuration& q, bool with_gradient) const {
  return distance(q, threadContext(), with_gradient);
}

DistanceResult CollisionBackend::distance(const Configuration& q, QueryContext& context,
                                          bool with_gradient) const {
  validate(q);
  const std::vector<Eigen::Isometry3d>& poses = context.linkPoses(robot_, q);
  DistanceResult result = distanceAt(poses, context);
  if (with_gradient) result.gradient = distanceGradient(robot_, q, context.linkPoses(robot_, q), result);
  if (with_gradient && !result.gradient.allFinite()) {
    throw std::runtime_error("collision backend '" + name() + "' returned a gradient that is not a number");
  }
  return result;
}

bool CollisionBackend::inCollision(const Configuration& q) const {
  return inCollision(q, threadContext());
}

bool CollisionBackend::inCollision(const Configuration& q, QueryContext& context) const {
  validate(q);
  return namingFaults(*this, [&] { return doInCollision(context.linkPoses(robot_, q), context); });
}

std::string CollisionBackend::approximationOf(const BodyRef&, const Shape&) const {
  return "";
}

const Shape* CollisionBackend::shapeOf(const BodyRef& ref) const {
  if (ref.kind == BodyRef::Kind::RobotLink) {
    return &robot_.linkBodies(ref.index).at(static_cast<std::size_t>(ref.body)).shape;
  }
  if (ref.kind == BodyRef::Kind::Obstacle)
    return &world_.obstacles.at(static_cast<std::size_t>(ref.index)).shape;
  return nullptr;
}

std::string CollisionBackend::describe(const DistanceResult& result) const {
  auto nameOf = [this](const BodyRef& ref) -> std::string {
    switch (ref.kind) {
      case BodyRef::Kind::RobotLink: return robot_.linkName(ref.index);
      case BodyRef::Kind::Obstacle: {
        const std::string& name = world_.obstacles.at(static_cast<std::size_t>(ref.index)).name;
        return "obstacle " + std::to_string(ref.index + 1) + (name.empty() ? "" : " (" + name + ")");
      }
      case BodyRef::Kind::Bounds: return "workspace bounds";
      case BodyRef::Kind::None: break;
    }
    return "nothing";
  };
  std::string text = nameOf(result.body_a) + " to " + nameOf(result.body_b);
  std::vector<std::pair<std::string, std::string>> approximated;  // (how, bodies), in order met
  for (const BodyRef* ref : {&result.body_a, &result.body_b}) {
    const Shape* shape = shapeOf(*ref);
    const std::string how = shape != nullptr ? approximationOf(*ref, *shape) : "";
    if (how.empty()) continue;
    auto same =
        std::find_if(approximated.begin(), approximated.end(), [&](const auto& a) { return a.first == how; });
    if (same == approximated.end()) {
      approximated.emplace_back(how, nameOf(*ref));
    } else {
      same->second += " and " + nameOf(*ref);
    }
  }
  for (const auto& [how, bodies] : approximated)
    text += "; " + name() + " models " + bodies + " by the " + how;
  return text;
}

bool CollisionBackend::doInCollision(const std::vector<Eigen::Isometry3d>& link_poses,
                                     QueryContext& context) const {
  return doDistance(link_poses, context).distance <= 0.0;
}

Eigen::VectorXd distanceGradient(const RobotModel& robot, const Configuration& q,
                                 const std::vector<Eigen::Isometry3d>& link_poses,
                                 const DistanceResult& result) {
  Eigen::VectorXd gradient = Eigen::VectorXd::Zero(robot.dof());
  if (result.body_a.kind != BodyRef::Kind::RobotLink) return gradient;
  auto jacobian = [&](const BodyRef& body, const Eigen::Vector3d& point) {
    return robot.pointJacobianAt(q, link_poses, body.index, point);
  };
  gradient = (result.normal.transpose() * jacobian(result.body_a, result.point_a)).transpose();
  if (result.body_b.kind == BodyRef::Kind::RobotLink)
    gradient -= (result.normal.transpose() * jacobian(result.body_b, result.point_b)).transpose();
  return gradient;
}

Eigen::VectorXd distanceGradient(const RobotModel& robot, const Configuration& q,
                                 const DistanceResult& result) {
  return distanceGradient(robot, q, robot.linkPoses(q), result);
}

}  // namespace varplan
