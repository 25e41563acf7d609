// Forward kinematics by hand, Jacobians against finite differences, the sweep bound,
// and loading of planar chain robot files.
#include "planar_chain_model.h"

#include <gtest/gtest.h>

#include <fstream>
#include <random>

#include "support/finite_difference.h"
#include "support/planar_fixtures.h"
#include "varplan/plugin/errors.h"

namespace varplan::test {
namespace {

constexpr double kExact = 1e-12;

TEST(PlanarChain, TwoLinkForwardKinematicsByHand) {
  auto chain = makeChain({5, 5});
  // Up along +y, then a right turn: joint 2 at (0, 5), the tip at (5, 5).
  const auto joints = chain->jointPositions(Eigen::Vector2d(deg(90), deg(-90)));
  EXPECT_NEAR(joints[1].x(), 0.0, kExact);
  EXPECT_NEAR(joints[1].y(), 5.0, kExact);
  EXPECT_NEAR(joints[2].x(), 5.0, kExact);
  EXPECT_NEAR(joints[2].y(), 5.0, kExact);
  const auto poses = chain->linkPoses(Eigen::Vector2d(deg(90), deg(-90)));
  EXPECT_NEAR(poses[1].translation().y(), 5.0, kExact);
  EXPECT_NEAR(poses[1].linear()(0, 0), 1.0, kExact);  // link 2 points along +x
}

TEST(PlanarChain, ThreeLinkForwardKinematicsByHand) {
  planar_chain::ChainSpec spec;
  spec.base = {1, -1};
  spec.link_lengths = {1, 2, 3};
  planar_chain::PlanarChainModel chain(spec);
  const auto joints = chain.jointPositions(Eigen::Vector3d(0, deg(90), deg(90)));
  const std::vector<Eigen::Vector2d> expected{{1, -1}, {2, -1}, {2, 1}, {-1, 1}};
  for (std::size_t k = 0; k < expected.size(); ++k) {
    EXPECT_NEAR((joints[k] - expected[k]).norm(), 0.0, kExact) << "joint " << k;
  }
  // Link 3's body is centred half-way along it, at (0.5, 1).
  const auto poses = chain.linkPoses(Eigen::Vector3d(0, deg(90), deg(90)));
  const Eigen::Vector3d centre = poses[2] * chain.linkBodies(2)[0].pose.translation();
  EXPECT_NEAR(centre.x(), 0.5, kExact);
  EXPECT_NEAR(centre.y(), 1.0, kExact);
}

TEST(PlanarChain, PointJacobianMatchesFiniteDifferences) {
  auto chain = makeChain({4, 3, 2, 1});
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> angle(-3, 3);
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::Vector4d q;
    for (int j = 0; j < 4; ++j) q[j] = angle(rng);
    const int link = trial % 4;
    const Eigen::Vector3d local(0.7, 0.3, 0.0);  // a point fixed in the link frame
    const Eigen::Vector3d point = chain->linkPoses(q)[link] * local;
    const Eigen::Matrix3Xd jacobian = chain->pointJacobian(q, link, point);
    const Eigen::MatrixXd numeric = centralJacobian(
        [&](const Eigen::VectorXd& x) -> Eigen::VectorXd { return chain->linkPoses(x)[link] * local; }, q,
        1e-7);
    for (int j = 0; j < 4; ++j) {
      EXPECT_NEAR((numeric.col(j) - jacobian.col(j)).norm(), 0.0, 1e-7);  // O(h^2) plus rounding O(1e-16/h)
    }
  }
}

TEST(PlanarChain, SweepBoundCoversEveryCornerMotion) {
  auto chain = makeChain({10, 9, 8, 7, 6, 5});
  const Eigen::VectorXd r = chain->sweepBounds();
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> angle(-3, 3), step(-0.3, 0.3);
  for (int trial = 0; trial < 200; ++trial) {
    Eigen::VectorXd a(6), delta(6);
    for (int j = 0; j < 6; ++j) {
      a[j] = angle(rng);
      delta[j] = step(rng);
    }
    const double bound = r.dot(delta.cwiseAbs());
    const auto pa = chain->linkPoses(a), pb = chain->linkPoses(a + delta);
    for (int link = 0; link < 6; ++link) {
      const double length = chain->spec().link_lengths[link];
      for (const Eigen::Vector3d& corner : {Eigen::Vector3d(0, -1, 0), Eigen::Vector3d(length, 1, 0)}) {
        EXPECT_LE((pa[link] * corner - pb[link] * corner).norm(), bound + 1e-12);
      }
    }
  }
}

TEST(PlanarChain, AdjacentLinksAreNotChecked) {
  auto chain = makeChain({1, 1, 1, 1});
  const std::vector<std::pair<int, int>> expected{{0, 2}, {0, 3}, {1, 3}};
  EXPECT_EQ(chain->selfCollisionPairs(), expected);
}

TEST(PlanarChain, LoadsARobotFileAndConvertsLimitsToRadians) {
  RobotSource source;
  source.file = "inline.yaml";
  source.text =
      "planar_chain:\n  base: [1, 2]\n  link_lengths: [3, 4]\n  link_width: 1\n"
      "  joint_limits: [[-90, 90], [-45, 45]]\n";
  auto robot = planar_chain::loadPlanarChain(source);
  EXPECT_EQ(robot->dof(), 2);
  EXPECT_NEAR(robot->jointLimit(1).upper, deg(45), kExact);
}

std::string loadError(const std::string& text) {
  RobotSource source;
  source.file = "robot.yaml";
  source.text = text;
  try {
    planar_chain::loadPlanarChain(source);
  } catch (const InputError& error) {
    return error.what();
  }
  return "no error";
}

TEST(PlanarChain, LoadErrorsNameLineAndCause) {
  EXPECT_EQ(loadError("planar_chain:\n  link_lengths: [3, 4]\n  link_widht: 1\n"),
            "robot.yaml:3:3: unknown key 'planar_chain.link_widht' (allowed here: base, link_lengths, "
            "link_width, joint_limits)");
  EXPECT_NE(loadError("planar_chain:\n  link_lengths: [3, 4]\n  joint_limits: [[10, -10], [0, 1]]\n")
                .find("robot.yaml:3:17 (joint 1): planar_chain.joint_limits: joint 1 limit is inverted"),
            std::string::npos);
  EXPECT_NE(loadError("planar_chain:\n  link_lengths: [3, 4]\n  joint_limits: [[0, 1]]\n")
                .find("1 entries for 2 joints"),
            std::string::npos);
  EXPECT_NE(loadError("planar_chain:\n  link_lengths: [3, -4]\n").find("must be positive"),
            std::string::npos);
  EXPECT_NE(loadError("planar_chain:\n  link_lengths: [3, .nan]\n").find("finite"), std::string::npos);
}

}  // namespace
}  // namespace varplan::test
