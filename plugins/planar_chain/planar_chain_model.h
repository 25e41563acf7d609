#pragma once
/** \file
 * \brief The contract's planar chain: revolute joints, rectangular links.
 */
#include <vector>

#include "varplan/plugin/plugin_registry.h"
#include "varplan/plugin/robot_model.h"

namespace varplan::planar_chain {

/** \brief Description of a planar chain, as in the robot file (limits in radians). */
struct ChainSpec {
  Eigen::Vector2d base = Eigen::Vector2d::Zero();
  std::vector<double> link_lengths;
  double link_width = 2.0;
  std::vector<JointLimit> joint_limits;  ///< empty: unbounded
};

/** \brief q1 is link 1's angle from +x; q_i (i > 1) is link i's angle relative to link i-1.
 *  Link i is the rectangle of its length and the chain's width, centred on the segment
 *  from joint i to joint i+1. Consecutive links are never checked against each other. */
class PlanarChainModel final : public RobotModel {
 public:
  explicit PlanarChainModel(ChainSpec spec);

  int dof() const override { return static_cast<int>(spec_.link_lengths.size()); }
  JointKind jointKind(int) const override { return JointKind::Revolute; }
  std::string jointName(int joint) const override;
  JointLimit jointLimit(int joint) const override;
  int linkCount() const override { return dof(); }
  std::string linkName(int link) const override;
  const std::vector<Body>& linkBodies(int link) const override;
  std::vector<Eigen::Isometry3d> linkPoses(const Configuration& q) const override;
  Eigen::Matrix3Xd pointJacobian(const Configuration& q, int link,
                                 const Eigen::Vector3d& point) const override;
  Eigen::Matrix3Xd pointJacobianAt(const Configuration& q, const std::vector<Eigen::Isometry3d>& link_poses,
                                   int link, const Eigen::Vector3d& point) const override;
  const std::vector<std::pair<int, int>>& selfCollisionPairs() const override { return self_pairs_; }
  Eigen::VectorXd sweepBounds() const override;
  bool isPlanar() const override { return true; }

  const ChainSpec& spec() const { return spec_; }
  /** \brief World positions of joints 1..n and of the end effector (n + 1 points). */
  std::vector<Eigen::Vector2d> jointPositions(const Configuration& q) const;

 private:
  ChainSpec spec_;
  std::vector<std::vector<Body>> bodies_;
  std::vector<std::pair<int, int>> self_pairs_;
};

/** \brief Reads a planar chain robot file (or source.text); InputError names file and line. */
std::unique_ptr<RobotModel> loadPlanarChain(const RobotSource& source);

}  // namespace varplan::planar_chain
