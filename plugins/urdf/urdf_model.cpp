#include "urdf_model.h"

#include <algorithm>
#include <set>
#include <stdexcept>

namespace varplan::urdf {

UrdfModel::UrdfModel(TreeSpec spec) : spec_(std::move(spec)) {
  const std::size_t n = spec_.links.size();
  if (spec_.body_radius.size() != n) throw std::invalid_argument("UrdfModel: one body radius per link");
  moving_joints_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const LinkNode& link = spec_.links[i];
    if (link.parent >= int(i)) throw std::invalid_argument("UrdfModel: links must be parent-first");
    if (link.parent >= 0) moving_joints_[i] = moving_joints_[std::size_t(link.parent)];
    if (link.joint >= 0) moving_joints_[i].push_back(int(i));
  }

  // Groups next to each other across a degree of freedom.
  std::set<std::pair<int, int>> adjacent_groups;
  for (const LinkNode& link : spec_.links) {
    if (link.parent < 0 || link.joint < 0) continue;
    const int a = spec_.links[std::size_t(link.parent)].rigid_group, b = link.rigid_group;
    adjacent_groups.emplace(std::min(a, b), std::max(a, b));
  }
  std::set<std::pair<int, int>> allowed;
  for (auto [a, b] : spec_.allowed_pairs) allowed.emplace(std::min(a, b), std::max(a, b));
  for (std::size_t a = 0; a < n; ++a) {
    if (spec_.links[a].bodies.empty()) continue;
    for (std::size_t b = a + 1; b < n; ++b) {
      if (spec_.links[b].bodies.empty()) continue;
      const int ga = spec_.links[a].rigid_group, gb = spec_.links[b].rigid_group;
      if (ga == gb || adjacent_groups.count({std::min(ga, gb), std::max(ga, gb)})) continue;
      if (allowed.count({int(a), int(b)})) continue;
      self_pairs_.emplace_back(int(a), int(b));
    }
  }

  // reach[i]: farthest any body of link i's subtree can be from link i's frame origin,
  // over every configuration (prismatic travel counted at its largest).
  std::vector<double> reach(spec_.body_radius);
  for (std::size_t i = n; i-- > 1;) {
    const LinkNode& link = spec_.links[i];
    if (link.parent < 0) continue;
    double offset = link.origin.translation().norm();
    if (link.joint >= 0 && link.kind == JointKind::Prismatic) {
      const JointLimit& limit = spec_.joints[std::size_t(link.joint)].limit;
      offset += std::max(std::abs(limit.lower), std::abs(limit.upper));
    }
    double& parent = reach[std::size_t(link.parent)];
    parent = std::max(parent, offset + reach[i]);
  }
  sweep_.resize(dof());
  for (int j = 0; j < dof(); ++j) {
    const JointSpec& joint = spec_.joints[std::size_t(j)];
    // A revolute joint moves a point at most (its distance from the joint origin) per radian.
    sweep_[j] = joint.kind == JointKind::Prismatic ? 1.0 : reach[std::size_t(joint.child_link)];
  }
}

int UrdfModel::linkIndex(const std::string& name) const {
  for (std::size_t i = 0; i < spec_.links.size(); ++i) {
    if (spec_.links[i].name == name) return int(i);
  }
  return -1;
}

std::vector<Eigen::Isometry3d> UrdfModel::linkPoses(const Configuration& q) const {
  std::vector<Eigen::Isometry3d> poses(spec_.links.size());
  for (std::size_t i = 0; i < spec_.links.size(); ++i) {
    const LinkNode& link = spec_.links[i];
    Eigen::Isometry3d pose =
        link.parent < 0 ? Eigen::Isometry3d::Identity() : poses[std::size_t(link.parent)];
    pose = pose * link.origin;
    if (link.joint >= 0) {
      const double value = q[link.joint];
      if (link.kind == JointKind::Revolute) {
        pose.rotate(Eigen::AngleAxisd(value, link.axis));
      } else {
        pose.translate(value * link.axis);
      }
    }
    poses[i] = pose;
  }
  return poses;
}

Eigen::VectorXd UrdfModel::sweepBoundsAt(const std::vector<Eigen::Isometry3d>& poses) const {
  Eigen::VectorXd bounds = Eigen::VectorXd::Zero(dof());
  for (int j = 0; j < dof(); ++j) {
    if (spec_.joints[std::size_t(j)].kind == JointKind::Prismatic) bounds[j] = 1.0;
  }
  // A revolute joint moves a point at its distance from the axis per radian; a link's bodies
  // lie within body_radius of its frame origin.
  for (std::size_t link = 0; link < spec_.links.size(); ++link) {
    if (spec_.links[link].bodies.empty()) continue;
    for (int mover : moving_joints_[link]) {
      const LinkNode& node = spec_.links[std::size_t(mover)];
      if (node.kind != JointKind::Revolute) continue;
      const Eigen::Isometry3d& frame = poses[std::size_t(mover)];  // the joint frame after its motion
      const Eigen::Vector3d axis = frame.linear() * node.axis;
      const Eigen::Vector3d offset = poses[link].translation() - frame.translation();
      const double from_axis = (offset - offset.dot(axis) * axis).norm() + spec_.body_radius[link];
      bounds[node.joint] = std::max(bounds[node.joint], from_axis);
    }
  }
  return bounds.cwiseMin(sweep_);
}

Eigen::Matrix3Xd UrdfModel::pointJacobian(const Configuration& q, int link,
                                          const Eigen::Vector3d& point) const {
  return pointJacobianAt(q, linkPoses(q), link, point);
}

Eigen::Matrix3Xd UrdfModel::pointJacobianAt(const Configuration&, const std::vector<Eigen::Isometry3d>& poses,
                                            int link, const Eigen::Vector3d& point) const {
  Eigen::Matrix3Xd jacobian = Eigen::Matrix3Xd::Zero(3, dof());
  for (int mover : moving_joints_.at(std::size_t(link))) {
    const LinkNode& node = spec_.links[std::size_t(mover)];
    const Eigen::Isometry3d& frame = poses[std::size_t(mover)];  // the joint frame after its motion
    const Eigen::Vector3d axis = frame.linear() * node.axis;
    jacobian.col(node.joint) =
        node.kind == JointKind::Revolute ? Eigen::Vector3d(axis.cross(point - frame.translation())) : axis;
  }
  return jacobian;
}

}  // namespace varplan::urdf
