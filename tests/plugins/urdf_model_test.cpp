// The urdf robot model: kinematics by hand, Jacobians and sweep bounds against motion,
// which pairs are checked, tip links, and positioned errors for broken files.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>

#include "support/finite_difference.h"
#include "urdf_model.h"
#include "varplan/kit/spatial/bounding_box.h"
#include "varplan/plugin/errors.h"

namespace varplan::test {
namespace {

// base (cylinder) -rev z @0.1- link1 (cylinder) -rev y @0.5- link2 (box) -fixed @0.4- tool (sphere);
// two prismatic fingers branch off link2.
std::string armUrdf(bool finger = false) {
  std::string text = R"(<?xml version="1.0"?>
<robot name="arm">
  <link name="base"><collision><origin xyz="0 0 0.05"/><geometry><cylinder radius="0.1" length="0.1"/></geometry></collision></link>
  <link name="link1"><collision><origin xyz="0 0 0.25"/><geometry><cylinder radius="0.05" length="0.3"/></geometry></collision></link>
  <link name="link2"><collision><origin xyz="0 0 0.2"/><geometry><box size="0.05 0.05 0.3"/></geometry></collision></link>
  <link name="tool"><collision><geometry><sphere radius="0.03"/></geometry></collision></link>
  <joint name="j1" type="continuous"><parent link="base"/><child link="link1"/><origin xyz="0 0 0.1"/><axis xyz="0 0 1"/></joint>
  <joint name="j2" type="revolute"><parent link="link1"/><child link="link2"/><origin xyz="0 0 0.5"/><axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="1" velocity="1"/></joint>
  <joint name="tool_joint" type="fixed"><parent link="link2"/><child link="tool"/><origin xyz="0 0 0.4"/></joint>
)";
  if (finger) {
    text +=
        R"(  <link name="finger"><collision><geometry><box size="0.01 0.01 0.04"/></geometry></collision></link>
  <joint name="slide" type="prismatic"><parent link="link2"/><child link="finger"/><origin xyz="0.05 0 0.3"/>
    <axis xyz="1 0 0"/><limit lower="0.01" upper="0.04" effort="1" velocity="1"/></joint>
  <link name="finger2"><collision><geometry><box size="0.01 0.01 0.04"/></geometry></collision></link>
  <joint name="slide2" type="prismatic"><parent link="link2"/><child link="finger2"/><origin xyz="-0.05 0 0.3"/>
    <axis xyz="-1 0 0"/><limit lower="0.01" upper="0.04" effort="1" velocity="1"/></joint>
)";
  }
  return text + "</robot>\n";
}

std::unique_ptr<RobotModel> load(const std::string& text, std::vector<std::string> tips = {},
                                 std::vector<std::pair<std::string, std::string>> allowed = {}) {
  RobotSource source;
  source.file = "arm.urdf";
  source.text = text;
  source.tip_links = std::move(tips);
  source.allowed_collisions = std::move(allowed);
  return urdf::loadUrdf(source);
}

int linkIndex(const RobotModel& robot, const std::string& name) {
  for (int l = 0; l < robot.linkCount(); ++l) {
    if (robot.linkName(l) == name) return l;
  }
  return -1;
}

TEST(UrdfModel, ForwardKinematicsByHand) {
  const auto robot = load(armUrdf());
  ASSERT_EQ(robot->dof(), 2);
  EXPECT_EQ(robot->jointName(0), "j1");
  EXPECT_TRUE(std::isinf(robot->jointLimit(0).upper));  // continuous: unbounded
  EXPECT_EQ(robot->jointLimit(1).lower, -2.0);
  const auto poses = robot->linkPoses(Eigen::Vector2d(M_PI / 2, M_PI / 2));
  // The tool: 0.4 up link2, turned by j2 about y to +x of link1, turned by j1 to +y.
  EXPECT_TRUE(poses[std::size_t(linkIndex(*robot, "tool"))].translation().isApprox(
      Eigen::Vector3d(0, 0.4, 0.6), 1e-12));
  EXPECT_TRUE(poses[std::size_t(linkIndex(*robot, "link2"))].translation().isApprox(
      Eigen::Vector3d(0, 0, 0.6), 1e-12));
}

TEST(UrdfModel, PointJacobianMatchesFiniteDifferences) {
  const auto robot = load(armUrdf(true), {"tool", "finger"});
  ASSERT_EQ(robot->dof(), 3);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  const int finger = linkIndex(*robot, "finger");
  const Eigen::Vector3d local(0.01, 0.02, 0.03);
  for (int s = 0; s < 20; ++s) {
    Eigen::Vector3d q(u(rng), u(rng), 0.02);
    const Eigen::Vector3d p = robot->linkPoses(q)[std::size_t(finger)] * local;
    const Eigen::Matrix3Xd J = robot->pointJacobian(q, finger, p);
    const Eigen::MatrixXd fd = centralJacobian(
        [&](const Eigen::VectorXd& x) -> Eigen::VectorXd {
          return robot->linkPoses(x)[std::size_t(finger)] * local;
        },
        q, 1e-7);
    for (int j = 0; j < 3; ++j) {
      EXPECT_TRUE(J.col(j).isApprox(fd.col(j), 1e-6))
          << J.col(j).transpose() << " vs " << fd.col(j).transpose();
    }
  }
}

TEST(UrdfModel, SweepBoundsCoverTheMotionOfEveryBodyPoint) {
  const auto robot = load(armUrdf(true), {"tool", "finger"});
  const Eigen::VectorXd r = robot->sweepBounds();
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.5, 1.5), slide(0.01, 0.04);
  for (int s = 0; s < 200; ++s) {
    const Eigen::Vector3d a(u(rng), u(rng), slide(rng)), b(u(rng), u(rng), slide(rng));
    const double bound = r.cwiseProduct((b - a).cwiseAbs()).sum();
    // The corners of every body's bounding box, along the segment.
    for (int link = 0; link < robot->linkCount(); ++link) {
      for (const Body& body : robot->linkBodies(link)) {
        const Aabb box = *primitiveBounds(body.shape);
        for (int corner = 0; corner < 8; ++corner) {
          const Eigen::Vector3d point = body.pose * Eigen::Vector3d(corner & 1 ? box.hi.x() : box.lo.x(),
                                                                    corner & 2 ? box.hi.y() : box.lo.y(),
                                                                    corner & 4 ? box.hi.z() : box.lo.z());
          double travelled = 0.0;
          Eigen::Vector3d last = robot->linkPoses(a)[std::size_t(link)] * point;
          for (int k = 1; k <= 50; ++k) {
            const Eigen::Vector3d now = robot->linkPoses(a + (b - a) * (k / 50.0))[std::size_t(link)] * point;
            travelled += (now - last).norm();
            last = now;
          }
          EXPECT_LE(travelled, bound + 1e-9);
        }
      }
    }
  }
}

/** On the Panda, sweepBoundsAt (tested for every robot model in the conformance suite) is
 *  well below the global bounds: a bent arm sweeps less than a stretched one. */
TEST(UrdfModel, SweepBoundsAtAConfigurationAreBelowTheGlobalOnesOnThePanda) {
  RobotSource source;
  source.file = VARPLAN_SOURCE_DIR "/robots/panda/panda.urdf";
  source.srdf = VARPLAN_SOURCE_DIR "/robots/panda/panda.srdf";
  const auto robot = urdf::loadUrdf(source);
  const Eigen::VectorXd r = robot->sweepBounds();
  std::mt19937 rng(12);
  std::vector<double> shares;
  for (int s = 0; s < 101; ++s) {
    Eigen::VectorXd q(7), dq(7);
    for (int j = 0; j < 7; ++j) {
      q[j] =
          std::uniform_real_distribution<double>(robot->jointLimit(j).lower, robot->jointLimit(j).upper)(rng);
      dq[j] = std::uniform_real_distribution<double>(0.0, 1.0)(rng);
    }
    shares.push_back(robot->sweepBoundsAt(robot->linkPoses(q)).dot(dq) / r.dot(dq));
  }
  std::nth_element(shares.begin(), shares.begin() + 50, shares.end());
  std::cout << "Panda: the local sweep rate is a median " << shares[50] << " of the global one\n";
  EXPECT_LT(shares[50], 0.9);
}

TEST(UrdfModel, AdjacentAndRigidPairsAreSkippedAndAllowedPairsToo) {
  const auto robot = load(armUrdf());
  auto names = [&](const RobotModel& model) {
    std::vector<std::pair<std::string, std::string>> out;
    for (auto [a, b] : model.selfCollisionPairs()) out.emplace_back(model.linkName(a), model.linkName(b));
    return out;
  };
  // link1-tool: tool is folded into link2, which is adjacent to link1.
  const std::vector<std::pair<std::string, std::string>> expected{{"base", "link2"}, {"base", "tool"}};
  EXPECT_EQ(names(*robot), expected);
  const auto allowed = load(armUrdf(), {}, {{"tool", "base"}});
  EXPECT_EQ(names(*allowed), (std::vector<std::pair<std::string, std::string>>{{"base", "link2"}}));
}

TEST(UrdfModel, ABranchedRobotWithoutATipMovesEveryJointAndWithOneHoldsTheOthers) {
  // No tip: both branches' terminal joints give a tip, in the order of their names.
  const auto all = load(armUrdf(true));
  ASSERT_EQ(all->dof(), 4);
  const std::vector<std::string> expected = {"j1", "j2", "slide", "slide2"};
  for (int j = 0; j < all->dof(); ++j) EXPECT_EQ(all->jointName(j), expected[std::size_t(j)]);
  EXPECT_EQ(all->jointKind(2), JointKind::Prismatic);
  const auto robot = load(armUrdf(true), {"tool"});
  ASSERT_EQ(robot->dof(), 2);
  // Each finger is held at its limit nearest zero: 0.01 m out along its axis.
  const auto poses = robot->linkPoses(Eigen::Vector2d(0, 0));
  EXPECT_TRUE(poses[std::size_t(linkIndex(*robot, "finger"))].translation().isApprox(
      Eigen::Vector3d(0.06, 0, 0.9), 1e-12));
  EXPECT_TRUE(poses[std::size_t(linkIndex(*robot, "finger2"))].translation().isApprox(
      Eigen::Vector3d(-0.06, 0, 0.9), 1e-12));
}

TEST(UrdfModel, LoadsThePandaWithItsLimitsAndMeshes) {
  RobotSource source;
  source.file = VARPLAN_SOURCE_DIR "/robots/panda/panda.urdf";
  source.srdf = VARPLAN_SOURCE_DIR "/robots/panda/panda.srdf";
  const auto robot = urdf::loadUrdf(source);
  ASSERT_EQ(robot->dof(), 7);
  for (int j = 0; j < 7; ++j) EXPECT_EQ(robot->jointName(j), "panda_joint" + std::to_string(j + 1));
  EXPECT_NEAR(robot->jointLimit(0).upper, 2.9671, 1e-9);  // the <limit> tags, not the soft limits
  EXPECT_NEAR(robot->jointLimit(3).upper, 0.0873, 1e-9);
  EXPECT_TRUE(std::holds_alternative<Mesh>(robot->linkBodies(linkIndex(*robot, "panda_link3")).at(0).shape));
  EXPECT_FALSE(robot->selfCollisionPairs().empty());
}

struct BrokenUrdf {
  std::string name;
  std::string text;
  std::string where;    ///< expected location prefix
  std::string message;  ///< expected part of the message
  std::vector<std::string> tips = {};
};

class BrokenUrdfs : public ::testing::TestWithParam<BrokenUrdf> {};

TEST_P(BrokenUrdfs, NameTheFileTheLineAndTheProblem) {
  const BrokenUrdf& c = GetParam();
  try {
    load(c.text, c.tips);
    FAIL() << "expected an InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(error.where(), c.where) << error.what();
    EXPECT_NE(error.message().find(c.message), std::string::npos) << error.what();
  }
}

/** A robot element holding `depth` nested <a> elements. */
std::string nestedXml(int depth) {
  std::string text = "<robot name=\"r\">";
  for (int i = 0; i < depth; ++i) text += "<a>";
  for (int i = 0; i < depth; ++i) text += "</a>";
  return text + "</robot>";
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  text.replace(text.find(from), from.size(), to);
  return text;
}

INSTANTIATE_TEST_SUITE_P(
    UrdfModel, BrokenUrdfs,
    ::testing::Values(
        BrokenUrdf{"malformed_xml", replaced(armUrdf(), "</robot>", "</robt>"), "arm.urdf:11:1",
                   "not well-formed XML"},
        BrokenUrdf{"unknown_joint_type", replaced(armUrdf(), "type=\"continuous\"", "type=\"hinge\""),
                   "arm.urdf:7", "unknown type 'hinge'"},
        BrokenUrdf{"missing_limit",
                   replaced(armUrdf(), "<limit lower=\"-2\" upper=\"2\" effort=\"1\" velocity=\"1\"/>", ""),
                   "arm.urdf:8", "has no <limit>"},
        BrokenUrdf{"unknown_parent",
                   replaced(armUrdf(), "<parent link=\"link1\"/>", "<parent link=\"link9\"/>"), "arm.urdf:8",
                   "unknown parent link 'link9'"},
        BrokenUrdf{"missing_mesh",
                   replaced(armUrdf(), "<sphere radius=\"0.03\"/>", "<mesh filename=\"meshes/none.stl\"/>"),
                   "arm.urdf:6", "mesh file not found"},
        BrokenUrdf{"unknown_tip", armUrdf(), "arm.urdf", "tip link 'hand' is not a link", {"hand"}},
        BrokenUrdf{
            "no_geometry",
            "<robot name=\"r\"><link name=\"a\"/><link name=\"b\"/><joint name=\"j\" type=\"continuous\">"
            "<parent link=\"a\"/><child link=\"b\"/></joint></robot>",
            "arm.urdf", "no link has <collision> geometry"},
        BrokenUrdf{"infinite_size",
                   replaced(armUrdf(), "<sphere radius=\"0.03\"/>", "<sphere radius=\"inf\"/>"), "arm.urdf:6",
                   "<sphere radius> must be 1 positive finite number, got 'inf'"},
        BrokenUrdf{"nan_collision_origin",
                   replaced(armUrdf(), "<origin xyz=\"0 0 0.2\"/>", "<origin xyz=\"0 nan 0.2\"/>"),
                   "arm.urdf:5", "<origin xyz> must be 3 finite numbers, got '0 nan 0.2'"},
        BrokenUrdf{"nan_joint_origin",
                   replaced(armUrdf(), "<origin xyz=\"0 0 0.5\"/>", "<origin xyz=\"0 0 nan\"/>"),
                   "arm.urdf:8", "<origin xyz> must be 3 finite numbers, got '0 0 nan'"},
        BrokenUrdf{"deep_nesting", nestedXml(100000), "arm.urdf:1", "XML nested more than 256 elements deep"},
        // found by fuzz_urdf: urdfdom leaks graphs that are not trees, so they are refused before it
        BrokenUrdf{
            "two_parents",
            "<robot name=\"r\"><link name=\"a\"/><link name=\"b\"/><link name=\"c\"/>\n"
            "<joint name=\"j1\" type=\"fixed\"><parent link=\"a\"/><child link=\"c\"/></joint>\n"
            "<joint name=\"j2\" type=\"fixed\"><parent link=\"b\"/><child link=\"c\"/></joint></robot>",
            "arm.urdf:3", "link 'c' is the child of joint 'j2' and of the joint at arm.urdf:2"},
        BrokenUrdf{
            "loop",
            "<robot name=\"r\"><link name=\"a\"/><link name=\"b\"/>\n"
            "<joint name=\"j1\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/></joint>\n"
            "<joint name=\"j2\" type=\"fixed\"><parent link=\"b\"/><child link=\"a\"/></joint></robot>",
            "arm.urdf:3", "the joints form a loop through link 'a'"}),
    [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace varplan::test
