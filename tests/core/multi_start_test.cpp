// Multi-start: both homotopy classes of a two-class problem are found, the choice does not
// depend on the number of threads, and a time budget ends the runs.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "varplan/pipeline/multi_start.h"

#include "support/installed_plugins.h"

namespace varplan::test {
namespace {

const PluginRegistry& registry() {
  return installedPlugins();
}

const std::string kTwoClasses = VARPLAN_TEST_DATA_DIR "/good/two_classes.yaml";

/** Turns of the closed loop (path a, then b backwards) around point c, in the joint plane. */
double winding(const Path& a, const Path& b, const Eigen::Vector2d& c) {
  Path loop = a;
  for (auto it = b.rbegin() + 1; it + 1 != b.rend(); ++it) loop.push_back(*it);
  double turns = 0.0;
  for (std::size_t k = 0; k < loop.size(); ++k) {
    const Eigen::Vector2d u = loop[k].head<2>() - c, v = loop[(k + 1) % loop.size()].head<2>() - c;
    turns += std::atan2(u.x() * v.y() - u.y() * v.x(), u.dot(v));
  }
  return turns / (2 * std::numbers::pi);
}

TEST(MultiStart, FindsBothWaysRoundTheObstacle) {
  const Problem problem = loadProblem(kTwoClasses);
  const MultiStartResult result = planMultiStart(problem, registry());
  ASSERT_GE(result.best, 0);
  EXPECT_GE(result.topologies, 2);
  // (45, 0) degrees, the straight arm through the box, is in collision: a loop of two
  // paths that winds round it cannot be shrunk in free space, so they differ in class.
  const Scene scene = buildScene(problem, registry());
  const Eigen::Vector2d inside(45.0, 0.0);
  ASSERT_TRUE(scene.backend->inCollision(inside * std::numbers::pi / 180.0));
  const Path& best = result.runs[std::size_t(result.best)].result.path;
  bool other_class = false;
  for (int k : result.alternatives) {
    const double turns = winding(best, result.runs[std::size_t(k)].result.path, inside);
    EXPECT_NEAR(turns, std::round(turns), 1e-6);
    other_class = other_class || std::abs(std::round(turns)) == 1.0;
  }
  EXPECT_TRUE(other_class) << "no alternative goes round the other side";
  // The best is the shortest success.
  for (const StartRun& run : result.runs) {
    if (run.topology >= 0) {
      EXPECT_GE(run.length, result.runs[std::size_t(result.best)].length);
    }
  }
}

TEST(MultiStart, TheChoiceDoesNotDependOnThreads) {
  const MultiStartResult one =
      planMultiStart(loadProblem(kTwoClasses, {"multi_start.threads=1"}), registry());
  const MultiStartResult two =
      planMultiStart(loadProblem(kTwoClasses, {"multi_start.threads=2"}), registry());
  EXPECT_EQ(one.threads, 1);
  EXPECT_EQ(two.threads, 2);
  ASSERT_EQ(one.best, two.best);
  EXPECT_EQ(one.topologies, two.topologies);
  EXPECT_EQ(one.alternatives, two.alternatives);
  const Path& a = one.runs[std::size_t(one.best)].result.path;
  const Path& b = two.runs[std::size_t(two.best)].result.path;
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) EXPECT_EQ(a[k], b[k]);
}

TEST(MultiStart, ATimeBudgetEndsTheRuns) {
  const Problem problem =
      loadProblem(VARPLAN_PROBLEMS_DIR "/planar/twelve_link_four_obstacles.yaml",
                  {"multi_start.seeds=16", "multi_start.threads=1", "multi_start.time_budget=0.05"});
  const MultiStartResult result = planMultiStart(problem, registry());
  EXPECT_TRUE(result.budget_exhausted);
  int not_run = 0;
  for (const StartRun& run : result.runs) not_run += run.ran ? 0 : 1;
  EXPECT_GT(not_run, 0);
  EXPECT_LT(result.wall_s, 30.0);  // cancelled, not run to the end (a bound, not a timing claim)
}

TEST(MultiStart, OmplRunsUseTheirRecordedSeedsOnAnyThread) {
  // OMPL's generator is process-wide: each run must restart it from its own seed, and the
  // generators RRTConnect and the simplifier make while runs search side by side must get the
  // seeds they get alone, so run k of a parallel multi-start equals a plan of its own with
  // rng_seed + k.
  const std::string file = VARPLAN_PROBLEMS_DIR "/planar/six_link_five_obstacles.yaml";
  const std::vector<std::string> one{"plugins.seed=ompl", "plugins.solver=none",
                                     "seed_planner.ompl.simplify=max"};
  std::vector<std::string> sets = one;
  sets.insert(sets.end(), {"seed_planner.rng_seed=7", "multi_start.seeds=4", "multi_start.threads=2"});
  const MultiStartResult result = planMultiStart(loadProblem(file, sets), registry());
  ASSERT_EQ(result.runs.size(), 4u);
  for (std::size_t k = 0; k < result.runs.size(); ++k) {
    const StartRun& run = result.runs[k];
    EXPECT_EQ(run.rng_seed, 7 + k);
    std::vector<std::string> alone_sets = one;
    alone_sets.push_back("seed_planner.rng_seed=" + std::to_string(run.rng_seed));
    const PlanResult alone = plan(loadProblem(file, alone_sets), registry());
    ASSERT_EQ(run.result.path.size(), alone.path.size()) << "run " << k;
    for (std::size_t i = 0; i < alone.path.size(); ++i)
      EXPECT_EQ(run.result.path[i], alone.path[i]) << "run " << k;
  }
  EXPECT_NE(result.runs[0].result.path, result.runs[1].result.path);  // different seeds, different searches
}

}  // namespace
}  // namespace varplan::test
