#pragma once
/** \file
 * \brief Robot model of a URDF (urdfdom): a tree of links moved by its chosen joints.
 */
#include <string>
#include <utility>
#include <vector>

#include "varplan/plugin/plugin_registry.h"
#include "varplan/plugin/robot_model.h"

namespace varplan::urdf {

/** \brief One link of the tree, in parent-before-child order. */
struct LinkNode {
  std::string name;
  int parent = -1;                                           ///< index of the parent link; -1 for the root
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  ///< parent link frame to joint frame
  int joint = -1;                                            ///< degree of freedom moving it; -1: rigid
  JointKind kind = JointKind::Revolute;
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  ///< unit, joint frame
  std::vector<Body> bodies;
  int rigid_group = 0;  ///< links joined only by fixed (or held) joints share a group
};

/** \brief A degree of freedom: one non-fixed URDF joint on the chain to the tip(s). */
struct JointSpec {
  std::string name;
  JointKind kind;
  JointLimit limit;
  int child_link;
};

/** \brief Description of the modelled tree, validated by the loader. */
struct TreeSpec {
  std::vector<LinkNode> links;
  std::vector<JointSpec> joints;
  /** Link pairs never checked against each other, beyond rigid groups and adjacency. */
  std::vector<std::pair<int, int>> allowed_pairs;
  /** Per link, the farthest point of its bodies from its frame origin (loader computes it,
   *  meshes included). */
  std::vector<double> body_radius;
};

/** \brief Every link of the URDF is kept (so the whole robot collides); joints off the
 *  chain are held at zero, or at the limit nearest zero. Fixed and held joints fold
 *  their links into rigid groups: links of one group are never checked against each
 *  other, nor against the groups next to theirs across a degree of freedom. */
class UrdfModel final : public RobotModel {
 public:
  explicit UrdfModel(TreeSpec spec);

  int dof() const override { return static_cast<int>(spec_.joints.size()); }
  JointKind jointKind(int joint) const override { return spec_.joints.at(std::size_t(joint)).kind; }
  std::string jointName(int joint) const override { return spec_.joints.at(std::size_t(joint)).name; }
  JointLimit jointLimit(int joint) const override { return spec_.joints.at(std::size_t(joint)).limit; }
  int linkCount() const override { return static_cast<int>(spec_.links.size()); }
  std::string linkName(int link) const override { return spec_.links.at(std::size_t(link)).name; }
  const std::vector<Body>& linkBodies(int link) const override {
    return spec_.links.at(std::size_t(link)).bodies;
  }
  std::vector<Eigen::Isometry3d> linkPoses(const Configuration& q) const override;
  Eigen::Matrix3Xd pointJacobian(const Configuration& q, int link,
                                 const Eigen::Vector3d& point) const override;
  Eigen::Matrix3Xd pointJacobianAt(const Configuration& q, const std::vector<Eigen::Isometry3d>& link_poses,
                                   int link, const Eigen::Vector3d& point) const override;
  const std::vector<std::pair<int, int>>& selfCollisionPairs() const override { return self_pairs_; }
  Eigen::VectorXd sweepBounds() const override { return sweep_; }
  Eigen::VectorXd sweepBoundsAt(const std::vector<Eigen::Isometry3d>& link_poses) const override;
  bool isPlanar() const override { return false; }

  const TreeSpec& spec() const { return spec_; }
  int linkIndex(const std::string& name) const;  ///< -1 when unknown

 private:
  TreeSpec spec_;
  std::vector<std::vector<int>> moving_joints_;  ///< per link: the links whose joint moves it
  std::vector<std::pair<int, int>> self_pairs_;
  Eigen::VectorXd sweep_;
};

/** \brief Reads a URDF (and an SRDF); InputError names file, line and problem. */
std::unique_ptr<RobotModel> loadUrdf(const RobotSource& source);

}  // namespace varplan::urdf
