// Every seed-planner plugin: a path between the exact ends that an independent dense check
// accepts, invalid ends refused with their status, a cancelled search that returns no path,
// and the same path for the same seed.
#include "conformance/conformance.h"
#include "support/independent_check.h"

namespace varplan::test {
namespace {

/** A problem, its scene, and the chain spec behind the independent check. */
struct Planar {
  Problem problem;
  Scene scene;
  planar_chain::ChainSpec spec;

  explicit Planar(const std::string& file)
      : problem(loadProblem(file)),
        scene(buildScene(problem, installedPlugins())),
        spec(chainSpecOf(problem.robot)) {}

  Configuration start() const { return toInternal(problem, *scene.robot, problem.start, "start"); }
  Configuration goal() const { return toInternal(problem, *scene.robot, problem.goal, "goal"); }
};

// A free straight segment (every planner finds it) and a problem that needs a search.
const std::string kFree = VARPLAN_TEST_DATA_DIR "/good/free_move.yaml";
const std::string kDetour = VARPLAN_PROBLEMS_DIR "/planar/six_link_five_obstacles.yaml";

class SeedPlannerConformance : public ::testing::TestWithParam<std::string> {
 protected:
  SeedResult plan(const Planar& p, const Configuration& start, const Configuration& goal, std::uint64_t seed,
                  const CancelToken* cancel = nullptr, double seconds = 30.0) const {
    const ParameterSet parameters(
        installedPlugins().info(PluginKind::SeedPlanner, GetParam(), "test").parameters,
        "seed_planner." + GetParam());
    auto planner = installedPlugins().createSeedPlanner(GetParam());
    return planner->plan({*p.scene.checker, start, goal, parameters, seed, Termination(seconds, cancel)});
  }

  /** A configuration in collision, found by sampling. */
  static Configuration colliding(const Planar& p) {
    std::mt19937 rng(1);
    for (;;) {
      const Configuration q = randomConfiguration(*p.scene.robot, rng);
      if (p.scene.backend->distance(q).distance < 0.0) return q;
    }
  }
};

TEST_P(SeedPlannerConformance, FindsAPathBetweenTheExactEndsThatADenseCheckAccepts) {
  const Planar p(kFree);
  const SeedResult result = plan(p, p.start(), p.goal(), 1);
  ASSERT_EQ(result.status, SeedStatus::Found) << result.message;
  ASSERT_GE(result.path.size(), 2u);
  EXPECT_EQ(result.path.front(), p.start());
  EXPECT_EQ(result.path.back(), p.goal());
  EXPECT_TRUE(p.scene.checker->pathFree(result.path));
  EXPECT_FALSE(pathCollidesIndependently(p.spec, p.problem.world, result.path, 1e-3));
  for (const Configuration& q : result.path) EXPECT_TRUE(p.scene.robot->withinLimits(q));
}

TEST_P(SeedPlannerConformance, RefusesAStartOrGoalInCollision) {
  const Planar p(kFree);
  EXPECT_EQ(plan(p, colliding(p), p.goal(), 1).status, SeedStatus::InvalidStart);
  EXPECT_EQ(plan(p, p.start(), colliding(p), 1).status, SeedStatus::InvalidGoal);
}

TEST_P(SeedPlannerConformance, ACancelledSearchReturnsNoPath) {
  const Planar p(kDetour);
  ASSERT_FALSE(p.scene.checker->segmentFree(p.start(), p.goal())) << "the problem must need a search";
  CancelToken cancel;
  cancel.cancel();
  const SeedResult result = plan(p, p.start(), p.goal(), 1, &cancel);
  EXPECT_NE(result.status, SeedStatus::Found);
  EXPECT_TRUE(result.path.empty() || !p.scene.checker->pathFree(result.path));
}

TEST_P(SeedPlannerConformance, ACheckerStoppedByTheLimitNeverYieldsAnUncertifiedPath) {
  // What the pipeline hands a planner once the limit has passed: a stopped checker refuses what
  // it has not certified, and whatever the planner then calls found must still be free.
  for (const std::string& file : {kFree, kDetour}) {
    const Planar p(file);
    CancelToken cancel;
    cancel.cancel();
    const Termination stopped(0.0, &cancel);
    const PathChecker limited = p.scene.checker->withStop(stopped);
    const ParameterSet parameters(
        installedPlugins().info(PluginKind::SeedPlanner, GetParam(), "test").parameters,
        "seed_planner." + GetParam());
    auto planner = installedPlugins().createSeedPlanner(GetParam());
    const SeedResult result = planner->plan({limited, p.start(), p.goal(), parameters, 1, stopped});
    if (result.status == SeedStatus::Found) {
      EXPECT_TRUE(p.scene.checker->pathFree(result.path)) << file << ": " << result.message;
    }
  }
}

TEST_P(SeedPlannerConformance, TheSameSeedGivesTheSamePath) {
  const Planar p(kDetour);
  const SeedResult first = plan(p, p.start(), p.goal(), 3), second = plan(p, p.start(), p.goal(), 3);
  EXPECT_EQ(first.status, second.status);
  ASSERT_EQ(first.path.size(), second.path.size());
  for (std::size_t k = 0; k < first.path.size(); ++k)
    EXPECT_EQ(first.path[k], second.path[k]) << "point " << k;
  if (first.status == SeedStatus::Found) {
    EXPECT_FALSE(pathCollidesIndependently(p.spec, p.problem.world, first.path, 1e-3));
  }
}

INSTANTIATE_TEST_SUITE_P(Installed, SeedPlannerConformance,
                         ::testing::ValuesIn(pluginsOfKind(PluginKind::SeedPlanner)), paramName);

}  // namespace
}  // namespace varplan::test
