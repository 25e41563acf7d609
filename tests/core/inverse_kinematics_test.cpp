// Pose goals: the link Jacobian against finite differences, inverse kinematics to known poses,
// and plan() to a pose end to end, its path checked densely with another backend.
#include <gtest/gtest.h>

#include <random>

#include "support/installed_plugins.h"
#include "varplan/pipeline/inverse_kinematics.h"
#include "varplan/pipeline/planner.h"
#include "varplan/plugin/path_utils.h"

namespace varplan {
namespace {

const std::string kPoseProblem = VARPLAN_SOURCE_DIR "/tests/data/good/seven_dof_pose.yaml";

struct Loaded {
  Problem problem;
  Scene scene;
};

Loaded load(const std::vector<std::string>& sets = {}) {
  Problem problem = loadProblem(kPoseProblem, sets);
  Scene scene = buildScene(problem, test::installedPlugins());
  return {std::move(problem), std::move(scene)};
}

Configuration randomWithinLimits(const RobotModel& robot, std::mt19937_64& rng) {
  Configuration q(robot.dof());
  for (int j = 0; j < robot.dof(); ++j) {
    const JointLimit limit = robot.jointLimit(j);
    q[j] =
        std::uniform_real_distribution<double>(std::max(limit.lower, -3.0), std::min(limit.upper, 3.0))(rng);
  }
  return q;
}

TEST(InverseKinematics, TheLinkJacobianIsTheDerivativeOfTheLinkPose) {
  const Loaded s = load();
  const RobotModel& robot = *s.scene.robot;
  const int hand = findLink(robot, "hand");
  ASSERT_GE(hand, 0);
  std::mt19937_64 rng(3);
  const Configuration q = randomWithinLimits(robot, rng);
  const Eigen::MatrixXd jacobian = linkJacobian(robot, q, hand);
  const Eigen::Isometry3d pose = robot.linkPoses(q)[std::size_t(hand)];
  constexpr double h = 1e-6;
  for (int j = 0; j < robot.dof(); ++j) {
    Configuration moved = q;
    moved[j] += h;
    const Eigen::Isometry3d next = robot.linkPoses(moved)[std::size_t(hand)];
    const Eigen::AngleAxisd turn(next.linear() * pose.linear().transpose());
    EXPECT_LT((jacobian.col(j).head<3>() - (next.translation() - pose.translation()) / h).norm(), 1e-5);
    EXPECT_LT((jacobian.col(j).tail<3>() - turn.angle() * turn.axis() / h).norm(), 1e-5);
  }
}

TEST(InverseKinematics, ReachesThePoseOfAKnownConfigurationFromNearby) {
  const Loaded s = load();
  const RobotModel& robot = *s.scene.robot;
  const int hand = findLink(robot, "hand");
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 10; ++trial) {
    const Configuration target = randomWithinLimits(robot, rng);
    const Eigen::Isometry3d pose = robot.linkPoses(target)[std::size_t(hand)];
    PoseGoal goal;
    goal.link = "hand";
    goal.position = pose.translation();
    goal.orientation = Eigen::Quaterniond(pose.linear());
    Configuration from = target;
    for (int j = 0; j < robot.dof(); ++j) from[j] += 0.2 * (j % 2 ? 1 : -1);
    const Configuration q = solveInverseKinematics(robot, hand, goal, from);
    EXPECT_TRUE(robot.withinLimits(q));
    const PoseError error = poseError(robot, q, hand, goal);
    EXPECT_LE(error.position, goal.position_tolerance) << "trial " << trial;
    EXPECT_LE(error.orientation, goal.orientation_tolerance) << "trial " << trial;
  }
}

TEST(InverseKinematics, TheSearchFindsDistinctFreeSolutionsAndRepeatsForASeed) {
  const Loaded s = load();
  const RobotModel& robot = *s.scene.robot;
  const int hand = findLink(robot, "hand");
  const Configuration start = toInternal(s.problem, robot, s.problem.start, "start");
  const auto far = std::chrono::steady_clock::now() + std::chrono::hours(1);
  const GoalSearch a =
      findGoalConfigurations(robot, *s.scene.backend, hand, *s.problem.goal_pose, start, 9, far);
  const GoalSearch b =
      findGoalConfigurations(robot, *s.scene.backend, hand, *s.problem.goal_pose, start, 9, far);
  ASSERT_EQ(a.solutions.size(), std::size_t(s.problem.goal_pose->solutions));
  ASSERT_EQ(a.solutions.size(), b.solutions.size());
  for (std::size_t k = 0; k < a.solutions.size(); ++k) {
    EXPECT_EQ(a.solutions[k], b.solutions[k]);
    EXPECT_TRUE(robot.withinLimits(a.solutions[k]));
    EXPECT_GT(s.scene.backend->distance(a.solutions[k]).distance, 0.0);
    const PoseError error = poseError(robot, a.solutions[k], hand, *s.problem.goal_pose);
    EXPECT_LE(error.position, 1e-3);
    EXPECT_LE(error.orientation, 0.01);
    if (k > 0) {
      EXPECT_GE((a.solutions[k] - a.solutions[k - 1]).cwiseAbs().maxCoeff(), 0.1);      // distinct
      EXPECT_GE((a.solutions[k] - start).norm(), (a.solutions[k - 1] - start).norm());  // nearest first
    }
  }
}

TEST(PoseGoal, PlansToTheShortestOfTheSolutionsAndItsPathEndsAtThePose) {
  // Limits far beyond what the plans take, so that no time limit decides the outcome on a slow
  // machine or under the sanitizers (the seed planner is deterministic when it finds a path).
  const Loaded s = load({"plugins.collision=bullet", "goal_pose.solutions=2", "goal_pose.time_limit=100000",
                         "seed_planner.time_limit=100000"});
  PlanOptions options;
  options.trajectory = true;
  const PlanResult result = plan(s.problem, test::installedPlugins(), options);
  ASSERT_EQ(result.status, PlanStatus::Success) << result.message;
  ASSERT_TRUE(result.goal_pose.has_value());
  const GoalPoseReport& report = *result.goal_pose;
  ASSERT_GE(report.chosen, 0);
  const GoalPoseReport::Candidate& chosen = report.candidates[std::size_t(report.chosen)];
  for (const GoalPoseReport::Candidate& c : report.candidates) {
    if (c.status == "success") {
      EXPECT_LE(chosen.path_length, c.path_length);
    }
  }
  const std::vector<double> last(result.path.back().data(),
                                 result.path.back().data() + result.path.back().size());
  EXPECT_EQ(last, result.goal);  // the path ends exactly at the goal reported
  if (report.slide_from_point < 0) {
    EXPECT_EQ(result.goal, chosen.goal);
  } else {  // the end slid along the goal set: shorter by the gain reported
    EXPECT_GT(report.slide_gain, 0.0);
    EXPECT_NEAR(pathLength(result.path), chosen.path_length - report.slide_gain, 1e-9 * chosen.path_length);
    EXPECT_EQ(result.path.size(), std::size_t(report.slide_from_point) + 2);
  }
  const std::vector<double> first(result.path.front().data(),
                                  result.path.front().data() + result.path.front().size());
  EXPECT_EQ(first, s.problem.start);
  // Independently of the planner's backend: fcl, sampled densely, on the path and the trajectory.
  const Scene audit = buildScene(loadProblem(kPoseProblem), test::installedPlugins());
  const int hand = findLink(*audit.robot, "hand");
  const Path path = toInternalPath(s.problem, *audit.robot, result.path);
  const PoseError error = poseError(*audit.robot, path.back(), hand, *s.problem.goal_pose);
  EXPECT_LE(error.position, 1e-3);
  EXPECT_LE(error.orientation, 0.01);
  ASSERT_TRUE(result.trajectory.has_value());
  const Path timed = toInternalPath(s.problem, *audit.robot, result.trajectory->positions);
  for (const Path* p : {&path, &timed}) {
    for (const Configuration& q : densifyPath(*p, 0.002)) {
      ASSERT_GT(audit.backend->distance(q).distance, 0.0);
      ASSERT_TRUE(audit.robot->withinLimits(q));
    }
  }
  EXPECT_EQ(result.trajectory->positions.front(), result.path.front());
  EXPECT_EQ(result.trajectory->positions.back(), result.path.back());
  EXPECT_LT(result.trajectory->duration, result.trajectory->per_segment_duration);
}

TEST(PoseGoal, AnUnreachablePoseIsNoGoalNamingTheClosestError) {
  const Loaded s = load({"goal_pose.position=[5, 0, 0.7]", "goal_pose.attempts=5"});
  const PlanResult result = plan(s.problem, test::installedPlugins());
  EXPECT_EQ(result.status, PlanStatus::NoGoal);
  EXPECT_EQ(exitCode(result.status), 1);
  EXPECT_NE(result.message.find("no configuration within the joint limits"), std::string::npos)
      << result.message;
  EXPECT_NE(result.message.find("5 inverse-kinematics starts"), std::string::npos) << result.message;
}

TEST(PoseGoal, APoseInsideAnObstacleIsNoGoalNamingTheCollision) {
  // The hand inside the shelf's middle board.
  const Loaded s = load({"goal_pose.position=[0.65, 0, 0.70]", "goal_pose.attempts=20"});
  const PlanResult result = plan(s.problem, test::installedPlugins());
  EXPECT_EQ(result.status, PlanStatus::NoGoal);
  EXPECT_NE(result.message.find("collides"), std::string::npos) << result.message;
  EXPECT_NE(result.message.find("shelf_middle"), std::string::npos) << result.message;
}

}  // namespace
}  // namespace varplan
