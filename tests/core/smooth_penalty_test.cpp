// The smooth penalty: C1 across the obstacle boundary, linear in depth; it plans from a
// colliding straight guess where the paper's potential cannot start; and no iterate of
// the relaxation ever leaves the joint limits, even where the optimum would.
#include <gtest/gtest.h>

#include <numbers>

#include "planar_chain_model.h"
#include "support/finite_difference.h"
#include "support/independent_check.h"
#include "varplan/pipeline/planner.h"
#include "varplan/pipeline/variational.h"

#include "support/installed_plugins.h"

namespace varplan::test {
namespace {

const PluginRegistry& registry() {
  return installedPlugins();
}

TEST(SmoothPenalty, IsContinuousWithAContinuousSlopeAndGrowsWithDepth) {
  const double w = 3.0, m = 0.5;
  for (double d : {-2.0, -0.3, 0.0, 0.2, 0.49, 0.5, 0.7}) {
    const PotentialValue p = smoothPenalty(d, w, m);
    const double fd = centralDerivative([&](double x) { return smoothPenalty(x, w, m).value; }, d, 1e-7);
    EXPECT_NEAR(p.first, fd, 1e-6) << "d = " << d;
  }
  // Both sides of the boundary and of the margin agree in value and slope.
  EXPECT_NEAR(smoothPenalty(-1e-12, w, m).value, smoothPenalty(1e-12, w, m).value, 1e-9);
  EXPECT_NEAR(smoothPenalty(-1e-12, w, m).first, smoothPenalty(1e-12, w, m).first, 1e-9);
  EXPECT_NEAR(smoothPenalty(m - 1e-12, w, m).value, 0.0, 1e-9);
  EXPECT_EQ(smoothPenalty(m + 1e-3, w, m).value, 0.0);
  // Inside, each unit of depth costs w more.
  EXPECT_NEAR(smoothPenalty(-2.0, w, m).value - smoothPenalty(-1.0, w, m).value, w, 1e-12);
}

TEST(SmoothPenalty, OnlyItPlansFromTheCollidingStraightSegment) {
  const std::string file = VARPLAN_PROBLEMS_DIR "/planar/six_link_five_obstacles.yaml";
  const Problem paper = loadProblem(file, {"plugins.seed=straight_line"});
  EXPECT_EQ(plan(paper, registry()).status, PlanStatus::NoSeed);  // the segment collides

  // 200 mesh points, as the file had before it left its settings to the defaults: the smooth
  // penalty needs points no farther apart than its margin.
  const Problem smooth = loadProblem(
      file, {"plugins.seed=straight_line", "variational.potential=smooth", "variational.mesh_points=200"});
  const PlanResult result = plan(smooth, registry());
  ASSERT_EQ(result.status, PlanStatus::Success) << result.message;
  EXPECT_LT(result.seed->min_distance, 0.0);  // the guess did collide
  EXPECT_GT(result.optimized.path.min_distance, 0.0);
  EXPECT_GE(result.optimized.rounds, 1);
  auto robot = planar_chain::loadPlanarChain(smooth.robot);
  const auto& chain = dynamic_cast<const planar_chain::PlanarChainModel&>(*robot);
  const Path path = toInternalPath(smooth, *robot, result.path);
  for (const Configuration& q : path) EXPECT_TRUE(robot->withinLimits(q));
  EXPECT_FALSE(pathCollidesIndependently(chain.spec(), smooth.world, path, 0.05 * std::numbers::pi / 180.0));
  for (std::size_t j = 0; j < smooth.start.size(); ++j) {
    EXPECT_EQ(result.path.front()[Eigen::Index(j)], smooth.start[j]);
    EXPECT_EQ(result.path.back()[Eigen::Index(j)], smooth.goal[j]);
  }
}

TEST(JointLimits, NoIterateLeavesThemWhereTheOptimumWouldCrossThem) {
  const std::string data = VARPLAN_TEST_DATA_DIR "/good/";
  auto largest_q1 = [](const std::vector<Path>& iterates) {
    double largest = -1e9;
    for (const Path& path : iterates) {
      for (const Configuration& q : path) largest = std::max(largest, q[0]);
    }
    return largest;
  };
  const double limit = 4.0 * std::numbers::pi / 180.0;  // joint 1's upper limit in the tight robot
  // With wide limits the path pushed off the box swings joint 1 well past 4 degrees ...
  std::vector<Path> wide_iterates;
  PlanOptions wide_options;
  wide_options.on_iterate = [&wide_iterates](int, const Path& path) { wide_iterates.push_back(path); };
  const PlanResult wide = plan(loadProblem(data + "smooth_limits_wide.yaml"), registry(), wide_options);
  ASSERT_EQ(wide.status, PlanStatus::Success) << wide.message;
  EXPECT_GT(largest_q1(wide_iterates), 5.0 * limit);

  // ... and with joint 1 limited to 4 degrees no iterate goes past it, and some touch it.
  std::vector<Path> iterates;
  PlanOptions options;
  options.on_iterate = [&iterates](int, const Path& path) { iterates.push_back(path); };
  const Problem tight = loadProblem(data + "smooth_limits_tight.yaml");
  const PlanResult result = plan(tight, registry(), options);
  ASSERT_FALSE(iterates.empty());
  auto robot = planar_chain::loadPlanarChain(tight.robot);
  for (const Path& path : iterates) {
    for (const Configuration& q : path) ASSERT_TRUE(robot->withinLimits(q)) << q.transpose();
  }
  EXPECT_NEAR(largest_q1(iterates), limit, 1e-12);
  ASSERT_EQ(result.status, PlanStatus::Success) << result.message;
  for (const Configuration& q : toInternalPath(tight, *robot, result.path))
    EXPECT_TRUE(robot->withinLimits(q));
}

}  // namespace
}  // namespace varplan::test
