#include "planar_chain_model.h"

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "varplan/kit/loading/yaml_fields.h"
#include "varplan/plugin/errors.h"

namespace varplan::planar_chain {

PlanarChainModel::PlanarChainModel(ChainSpec spec) : spec_(std::move(spec)) {
  const int n = dof();
  if (n < 1) throw std::invalid_argument("PlanarChainModel: at least one link is needed");
  if (!spec_.joint_limits.empty() && static_cast<int>(spec_.joint_limits.size()) != n) {
    throw std::invalid_argument("PlanarChainModel: one joint limit per link is needed");
  }
  for (int i = 0; i < n; ++i) {
    const double length = spec_.link_lengths[i];
    Body body{linkName(i), Rectangle{{length, spec_.link_width}}, Eigen::Isometry3d::Identity()};
    body.pose.translation() = Eigen::Vector3d(0.5 * length, 0.0, 0.0);
    bodies_.push_back({body});
    for (int j = i + 2; j < n; ++j) self_pairs_.emplace_back(i, j);
  }
}

std::string PlanarChainModel::jointName(int joint) const {
  return "joint" + std::to_string(joint + 1);
}
std::string PlanarChainModel::linkName(int link) const {
  return "link" + std::to_string(link + 1);
}

JointLimit PlanarChainModel::jointLimit(int joint) const {
  if (spec_.joint_limits.empty()) {
    const double inf = std::numeric_limits<double>::infinity();
    return {-inf, inf};
  }
  return spec_.joint_limits.at(static_cast<std::size_t>(joint));
}

const std::vector<Body>& PlanarChainModel::linkBodies(int link) const {
  return bodies_.at(static_cast<std::size_t>(link));
}

std::vector<Eigen::Vector2d> PlanarChainModel::jointPositions(const Configuration& q) const {
  std::vector<Eigen::Vector2d> points{spec_.base};
  double angle = 0.0;
  for (int i = 0; i < dof(); ++i) {
    angle += q[i];
    points.push_back(points.back() +
                     spec_.link_lengths[i] * Eigen::Vector2d(std::cos(angle), std::sin(angle)));
  }
  return points;
}

std::vector<Eigen::Isometry3d> PlanarChainModel::linkPoses(const Configuration& q) const {
  std::vector<Eigen::Isometry3d> poses;
  poses.reserve(static_cast<std::size_t>(dof()));
  Eigen::Vector2d origin = spec_.base;
  double angle = 0.0;
  for (int i = 0; i < dof(); ++i) {
    angle += q[i];
    const double c = std::cos(angle), s = std::sin(angle);
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() << c, -s, 0, s, c, 0, 0, 0, 1;
    pose.translation() = Eigen::Vector3d(origin.x(), origin.y(), 0.0);
    poses.push_back(pose);
    origin += spec_.link_lengths[i] * Eigen::Vector2d(c, s);
  }
  return poses;
}

Eigen::Matrix3Xd PlanarChainModel::pointJacobian(const Configuration& q, int link,
                                                 const Eigen::Vector3d& point) const {
  return pointJacobianAt(q, linkPoses(q), link, point);
}

Eigen::Matrix3Xd PlanarChainModel::pointJacobianAt(const Configuration&,
                                                   const std::vector<Eigen::Isometry3d>& link_poses, int link,
                                                   const Eigen::Vector3d& point) const {
  Eigen::Matrix3Xd jacobian = Eigen::Matrix3Xd::Zero(3, dof());
  for (int j = 0; j <= link; ++j) {
    // Revolute about +z through joint j, the origin of link j's frame: v = z x (p - o_j).
    const Eigen::Vector3d& joint = link_poses[std::size_t(j)].translation();
    jacobian(0, j) = -(point.y() - joint.y());
    jacobian(1, j) = point.x() - joint.x();
  }
  return jacobian;
}

Eigen::VectorXd PlanarChainModel::sweepBounds() const {
  // Every point of links j..n lies within (sum of their lengths) + width/2 of joint j.
  Eigen::VectorXd bounds(dof());
  double reach = 0.0;
  for (int j = dof() - 1; j >= 0; --j) {
    reach += spec_.link_lengths[j];
    bounds[j] = reach + 0.5 * spec_.link_width;
  }
  return bounds;
}

std::unique_ptr<RobotModel> loadPlanarChain(const RobotSource& source) {
  const YAML::Node root = source.text.empty() ? detail::loadYamlFile(source.file)
                                              : detail::loadYamlText(source.text, source.file.string());
  const SourceLocator locator(source.file.string());
  const detail::Fields top(root, "", locator);
  top.allowOnly({"planar_chain"});
  if (!top.has("planar_chain")) throw InputError(source.file.string(), "missing key 'planar_chain'");
  const detail::Fields chain = top.map("planar_chain");
  chain.allowOnly({"base", "link_lengths", "link_width", "joint_limits"});
  ChainSpec spec;
  const std::vector<double> base = chain.has("base") ? chain.numbers("base") : std::vector<double>{0, 0};
  if (base.size() != 2) chain.fail("base", "expected [x, y]");
  spec.base = Eigen::Vector2d(base[0], base[1]);
  spec.link_lengths = chain.numbers("link_lengths");
  if (spec.link_lengths.empty()) chain.fail("link_lengths", "needs at least one link");
  if (spec.link_lengths.size() > std::size_t(kMaxRobotJoints)) {
    chain.fail("link_lengths", "has " + std::to_string(spec.link_lengths.size()) + " links; at most " +
                                   std::to_string(kMaxRobotJoints) + " are supported");
  }
  for (double length : spec.link_lengths) {
    if (!(length > 0.0)) chain.fail("link_lengths", "every link length must be positive");
  }
  spec.link_width = chain.number("link_width", 2.0);
  if (!(spec.link_width > 0.0)) chain.fail("link_width", "must be positive");
  if (chain.has("joint_limits")) {
    const YAML::Node limits = chain.node("joint_limits");
    if (!limits.IsSequence()) chain.fail("joint_limits", "expected a list of [lower, upper] pairs");
    if (limits.size() != spec.link_lengths.size()) {
      chain.fail("joint_limits", "has " + std::to_string(limits.size()) + " entries for " +
                                     std::to_string(spec.link_lengths.size()) + " joints");
    }
    for (std::size_t j = 0; j < limits.size(); ++j) {
      const std::string where = chain.where("joint_limits") + " (joint " + std::to_string(j + 1) + ")";
      const std::vector<double> pair = detail::toNumbers(limits[j], where);
      if (pair.size() != 2) throw InputError(where, "planar_chain.joint_limits: expected [lower, upper]");
      if (!(pair[0] < pair[1])) {
        throw InputError(where, "planar_chain.joint_limits: joint " + std::to_string(j + 1) +
                                    " limit is inverted or empty (lower must be < upper)");
      }
      constexpr double kRadiansPerDegree = std::numbers::pi / 180.0;
      spec.joint_limits.push_back({pair[0] * kRadiansPerDegree, pair[1] * kRadiansPerDegree});
    }
  }
  return std::make_unique<PlanarChainModel>(std::move(spec));
}

}  // namespace varplan::planar_chain
