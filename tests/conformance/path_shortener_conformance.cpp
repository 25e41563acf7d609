// Every path-shortener plugin: a detour-laden certified seed comes back no longer, certified,
// between the exact ends, accepted by an independent dense check; the requested clearance is
// kept; the same seed gives the same path; a cancelled run still returns a valid path. And the
// public shorten() refuses whatever a shortener returns that is not a valid shorter path.
#include "conformance/conformance.h"
#include "support/independent_check.h"
#include "varplan/plugin/path_utils.h"

namespace varplan::test {
namespace {

/** An SBL seed (certified, with detours) of a planar problem that needs a search. */
struct Seeded {
  Problem problem = loadProblem(VARPLAN_PROBLEMS_DIR "/planar/six_link_five_obstacles.yaml",
                                {"plugins.seed=sbl", "plugins.solver=none"});
  Scene scene = buildScene(problem, installedPlugins());
  Path seed;
  planar_chain::ChainSpec spec;

  Seeded() {
    const PlanResult result = plan(problem, installedPlugins());
    seed = toInternalPath(problem, *scene.robot, result.seed_path);
    spec = chainSpecOf(problem.robot);
  }
};

const Seeded& seeded() {
  static const Seeded instance;
  return instance;
}

class PathShortenerConformance : public ::testing::TestWithParam<std::string> {
 protected:
  static ShortenerResult shorten(const Path& path, double clearance = 0.0, std::uint64_t seed = 1,
                                 const CancelToken* cancel = nullptr) {
    const Seeded& s = seeded();
    const ParameterSet parameters(
        installedPlugins().info(PluginKind::PathShortener, GetParam(), "test").parameters,
        "path_shortener." + GetParam());
    auto shortener = installedPlugins().createPathShortener(GetParam());
    return shortener->shorten(
        {*s.scene.checker, path, parameters, seed, Termination(0.0, cancel), clearance});
  }
};

TEST_P(PathShortenerConformance, ShortensACertifiedSeedBetweenTheExactEnds) {
  const Seeded& s = seeded();
  ASSERT_GE(s.seed.size(), 3u);
  const ShortenerResult result = shorten(s.seed);
  EXPECT_TRUE(result.message.empty()) << result.message;
  EXPECT_LT(pathLength(result.path), 0.9 * pathLength(s.seed)) << "an SBL seed has detours to remove";
  EXPECT_EQ(result.path.front(), s.seed.front());
  EXPECT_EQ(result.path.back(), s.seed.back());
  EXPECT_TRUE(s.scene.checker->pathFree(result.path));
  EXPECT_FALSE(pathCollidesIndependently(s.spec, s.problem.world, result.path, 1e-3));
}

TEST_P(PathShortenerConformance, KeepsTheRequestedClearance) {
  const Seeded& s = seeded();
  const double seed_clearance = s.scene.checker->pathDistance(s.seed).lower_bound;
  const double wanted = 1.0;  // cm, in the planar world's units
  const ShortenerResult result = shorten(s.seed, wanted);
  const double kept = s.scene.checker->pathDistance(result.path).lower_bound;
  EXPECT_GE(kept, std::min(wanted, seed_clearance) - 1e-3) << "seed had " << seed_clearance;
  EXPECT_LE(pathLength(result.path), pathLength(s.seed));
  const double free_only = s.scene.checker->pathDistance(shorten(s.seed, 0.0).path).lower_bound;
  EXPECT_GE(kept, free_only - 1e-3) << "asking for clearance may cost length, never clearance";
}

TEST_P(PathShortenerConformance, TheSameSeedGivesTheSamePath) {
  const Seeded& s = seeded();
  const ShortenerResult a = shorten(s.seed, 0.0, 5), b = shorten(s.seed, 0.0, 5);
  ASSERT_EQ(a.path.size(), b.path.size());
  for (std::size_t k = 0; k < a.path.size(); ++k) EXPECT_EQ(a.path[k], b.path[k]) << "point " << k;
}

TEST_P(PathShortenerConformance, ACancelledRunStillReturnsAValidPath) {
  const Seeded& s = seeded();
  CancelToken cancel;
  cancel.cancel();
  const ShortenerResult result = shorten(s.seed, 0.0, 1, &cancel);
  EXPECT_EQ(result.path.front(), s.seed.front());
  EXPECT_EQ(result.path.back(), s.seed.back());
  EXPECT_TRUE(s.scene.checker->pathFree(result.path));
  EXPECT_LE(pathLength(result.path), pathLength(s.seed));
}

INSTANTIATE_TEST_SUITE_P(Installed, PathShortenerConformance,
                         ::testing::ValuesIn(pluginsOfKind(PluginKind::PathShortener)), paramName);

/** Returns the straight segment from start to goal, which collides here. */
class CuttingCorners final : public PathShortener {
 protected:
  ShortenerResult doShorten(const ShortenerRequest& request) override {
    return {{request.path.front(), request.path.back()}, 1, 1, ""};
  }
};

TEST(PathShortener, ThePublicEntryRefusesAPathThatIsNotCertified) {
  const Seeded& s = seeded();
  ASSERT_FALSE(s.scene.checker->segmentFree(s.seed.front(), s.seed.back()));
  CuttingCorners shortener;
  const ShortenerResult result =
      shortener.shorten({*s.scene.checker, s.seed, ParameterSet{}, 1, Termination{}, 0.0});
  EXPECT_EQ(result.path, s.seed);
  EXPECT_NE(result.message.find("not certified free"), std::string::npos) << result.message;
}

}  // namespace
}  // namespace varplan::test
