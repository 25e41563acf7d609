// QueryContext: the link poses of one configuration computed once for a distance, its
// gradient and a collision check; scratch kept per owner and type, the least recently used
// giving way; results the same with an explicit context, the thread's, and on other threads.
#include <gtest/gtest.h>

#include <optional>
#include <thread>

#include "support/planar_fixtures.h"
#include "varplan/plugin/query_context.h"

namespace varplan::test {
namespace {

/** A planar chain that counts its forward kinematics. */
class CountingChain final : public RobotModel {
 public:
  explicit CountingChain(std::unique_ptr<RobotModel> inner) : inner_(std::move(inner)) {}
  int dof() const override { return inner_->dof(); }
  JointKind jointKind(int j) const override { return inner_->jointKind(j); }
  std::string jointName(int j) const override { return inner_->jointName(j); }
  JointLimit jointLimit(int j) const override { return inner_->jointLimit(j); }
  int linkCount() const override { return inner_->linkCount(); }
  std::string linkName(int link) const override { return inner_->linkName(link); }
  const std::vector<Body>& linkBodies(int link) const override { return inner_->linkBodies(link); }
  std::vector<Eigen::Isometry3d> linkPoses(const Configuration& q) const override {
    ++kinematics;
    return inner_->linkPoses(q);
  }
  Eigen::Matrix3Xd pointJacobian(const Configuration& q, int link, const Eigen::Vector3d& p) const override {
    return pointJacobianAt(q, linkPoses(q), link, p);
  }
  Eigen::Matrix3Xd pointJacobianAt(const Configuration& q, const std::vector<Eigen::Isometry3d>& poses,
                                   int link, const Eigen::Vector3d& p) const override {
    return inner_->pointJacobianAt(q, poses, link, p);
  }
  const std::vector<std::pair<int, int>>& selfCollisionPairs() const override {
    return inner_->selfCollisionPairs();
  }
  Eigen::VectorXd sweepBounds() const override { return inner_->sweepBounds(); }
  bool isPlanar() const override { return true; }

  mutable int kinematics = 0;

 private:
  std::unique_ptr<RobotModel> inner_;
};

World twoSquares() {
  World world;
  world.obstacles = {square(6, 2, 2), square(-3, 7, 2)};
  return world;
}

TEST(QueryContext, ADistanceItsGradientAndACheckAtOneConfigurationRunTheKinematicsOnce) {
  const CountingChain robot(makeChain({4, 3, 2}, 1.0));
  const planar_polygon::PlanarPolygonBackend backend(robot, twoSquares(), {});
  QueryContext context;
  const Eigen::Vector3d q(-0.5, 0.2, 0.1);
  const DistanceResult with_gradient = backend.distance(q, context, true);
  EXPECT_GT(with_gradient.distance, 0.0);
  EXPECT_FALSE(backend.inCollision(q, context));
  EXPECT_EQ(robot.kinematics, 1);
  EXPECT_EQ(with_gradient.gradient.size(), 3);
  backend.distance(Eigen::Vector3d(-0.5, 0.2, 0.11), context);
  EXPECT_EQ(robot.kinematics, 2) << "a new configuration is posed anew";
  // Without a context the gradient still needs no second pass of the kinematics.
  robot.kinematics = 0;
  const DistanceResult again = backend.distance(Eigen::Vector3d(1.0, 0.2, -0.3), true);
  EXPECT_EQ(robot.kinematics, 1);
  EXPECT_EQ(again.gradient.size(), 3);
}

TEST(QueryContext, ResultsAreTheSameWithAnyContextAndOnAnyThread) {
  const auto robot = makeChain({4, 3, 2}, 1.0);
  const planar_polygon::PlanarPolygonBackend backend(*robot, twoSquares(), {});
  std::vector<Eigen::Vector3d> configurations;
  for (int k = 0; k < 50; ++k) configurations.emplace_back(0.1 * k, -0.05 * k, 0.03 * k * k);
  std::vector<double> own, elsewhere(configurations.size());
  QueryContext context;
  for (const auto& q : configurations) own.push_back(backend.distance(q, context, true).distance);
  std::thread other([&] {
    for (std::size_t k = 0; k < configurations.size(); ++k)
      elsewhere[k] = backend.distance(configurations[k], true).distance;
  });
  other.join();
  for (std::size_t k = 0; k < configurations.size(); ++k) {
    EXPECT_EQ(own[k], elsewhere[k]) << k;
    EXPECT_EQ(own[k], backend.distance(configurations[k]).distance) << k;
  }
}

TEST(QueryContext, PosesAModelAnewThatTakesAFreedModelsAddress) {
  std::optional<planar_chain::PlanarChainModel> robot;
  planar_chain::ChainSpec spec;
  spec.link_lengths = {4, 3};
  robot.emplace(spec);
  QueryContext context;
  const Eigen::Vector2d q(0.2, 0.1);
  const Eigen::Vector3d first_elbow = context.linkPoses(*robot, q)[1].translation();
  const RobotModel* address = &*robot;
  spec.link_lengths = {1, 1};
  robot.emplace(spec);  // the same storage, the same joint count, the same configuration
  ASSERT_EQ(&*robot, address);
  const std::vector<Eigen::Isometry3d>& poses = context.linkPoses(*robot, q);
  EXPECT_NEAR((poses[1].translation() - first_elbow).norm(), 3.0, 1e-12) << "link 2 starts 1 along, not 4";
}

TEST(QueryContext, KeepsScratchPerOwnerAndTypeAndLetsTheLeastRecentlyUsedGo) {
  QueryContext context;
  int owners[QueryContext::kSlots + 1] = {};
  std::vector<int>& first = context.scratch<std::vector<int>>(&owners[0]);
  first.push_back(7);
  EXPECT_EQ(&context.scratch<std::vector<int>>(&owners[0]), &first);
  EXPECT_EQ(context.scratch<std::vector<int>>(&owners[0]).front(), 7);
  EXPECT_TRUE(context.scratch<std::vector<double>>(&owners[0]).empty()) << "another type, another slot";
  EXPECT_TRUE(context.scratch<std::vector<int>>(&owners[1]).empty()) << "another owner, another slot";
  for (std::size_t k = 1; k <= QueryContext::kSlots; ++k)
    context.scratch<std::vector<int>>(&owners[k]).push_back(1);
  // owners[0]'s two slots were used least recently: they gave way, and come back empty.
  EXPECT_TRUE(context.scratch<std::vector<int>>(&owners[0]).empty());
}

}  // namespace
}  // namespace varplan::test
