// SBL on planar problems that need a detour: certified, within limits, deterministic,
// recovering from colliding lazy edges, and failing cleanly when no path exists.
#include "sbl_planner.h"

#include <gtest/gtest.h>

#include "support/independent_check.h"
#include "support/planar_fixtures.h"

namespace varplan::test {
namespace {

using sbl::SblPlanner;

struct Detour {
  // A 2-link arm (links 5, 5) must turn from pointing down to pointing up past a box
  // on the 45-degree line; the straight joint-space segment goes through it.
  std::unique_ptr<planar_chain::PlanarChainModel> chain =
      makeChain({5, 5}, 2.0, {{deg(-180), deg(180)}, {deg(-170), deg(170)}});
  World world;
  std::unique_ptr<planar_polygon::PlanarPolygonBackend> backend;
  std::unique_ptr<PathChecker> checker;
  Eigen::Vector2d start{deg(-90), 0}, goal{deg(90), 0};

  Detour() {
    world.obstacles.push_back(square(4, 4, 3));
    world.bounds = PlanarBounds{{-12, -12}, {12, 12}};
    backend = std::make_unique<planar_polygon::PlanarPolygonBackend>(*chain, world, CollisionOptions{});
    checker = std::make_unique<PathChecker>(*chain, *backend);
  }

  SeedResult plan(SblPlanner& planner, std::uint64_t seed, double rho_deg = 15,
                  std::int64_t milestones = 20000) {
    ParameterSet parameters(sbl::sblParameters(), "seed_planner.sbl");
    parameters.set("rho", deg(rho_deg), "test");
    parameters.set("max_milestones", milestones, "test");
    return planner.plan({*checker, start, goal, parameters, seed, Termination(30.0)});
  }
};

TEST(Sbl, TheDetourIsNeeded) {
  Detour detour;
  EXPECT_FALSE(detour.checker->segmentFree(detour.start, detour.goal));
}

TEST(Sbl, FindsACertifiedPathWithinLimits) {
  Detour detour;
  SblPlanner planner;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const SeedResult result = detour.plan(planner, seed);
    ASSERT_EQ(result.status, SeedStatus::Found) << result.message;
    EXPECT_EQ(result.path.front(), detour.start);
    EXPECT_EQ(result.path.back(), detour.goal);
    for (const Configuration& q : result.path) EXPECT_TRUE(detour.chain->withinLimits(q));
    EXPECT_GT(detour.checker->pathDistance(result.path).lower_bound, 0.0);
    EXPECT_FALSE(pathCollidesIndependently(detour.chain->spec(), detour.world, result.path, deg(0.05)));
  }
}

TEST(Sbl, OneSeedOnePathOtherSeedsOtherPaths) {
  Detour detour;
  SblPlanner planner;
  const SeedResult first = detour.plan(planner, 7);
  const SeedResult again = detour.plan(planner, 7);
  const SeedResult other = detour.plan(planner, 8);
  ASSERT_EQ(first.status, SeedStatus::Found);
  ASSERT_EQ(other.status, SeedStatus::Found);
  ASSERT_EQ(first.path.size(), again.path.size());
  for (std::size_t k = 0; k < first.path.size(); ++k) EXPECT_EQ(first.path[k], again.path[k]);
  const bool same = first.path.size() == other.path.size() &&
                    std::equal(first.path.begin(), first.path.end(), other.path.begin());
  EXPECT_FALSE(same);
}

TEST(Sbl, RecoversWhenALazyEdgeCollides) {
  // With rho = 60 degrees lazy edges are long, and candidate paths cut through the box:
  // their colliding edges are removed (subtrees handed over) and the search goes on.
  Detour detour;
  SblPlanner planner;
  std::size_t removed = 0, moved = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const SeedResult result = detour.plan(planner, seed, 60);
    ASSERT_EQ(result.status, SeedStatus::Found) << "seed " << seed << ": " << result.message;
    EXPECT_TRUE(detour.checker->pathFree(result.path));
    removed += planner.lastStatistics().edges_removed;
    moved += planner.lastStatistics().subtrees_moved;
  }
  EXPECT_GT(removed, 0u);
  EXPECT_GT(moved, 0u);
}

TEST(Sbl, SeparateFreeComponentsEndAtTheMilestoneLimit) {
  // One link that cannot pass a wall at 90 degrees: start at 0, goal at 170, limits +-180.
  auto chain = makeChain({10}, 2.0, {{deg(-180), deg(180)}});
  World world;
  world.obstacles.push_back(polygonBody({{-1.5, 4}, {1.5, 4}, {1.5, 14}, {-1.5, 14}}));
  planar_polygon::PlanarPolygonBackend backend(*chain, world, {});
  PathChecker checker(*chain, backend);
  ParameterSet parameters(sbl::sblParameters(), "seed_planner.sbl");
  parameters.set("max_milestones", std::int64_t{300}, "test");
  SblPlanner planner;
  const SeedResult result =
      planner.plan({checker, Eigen::VectorXd::Constant(1, 0.0), Eigen::VectorXd::Constant(1, deg(170)),
                    parameters, 1, Termination(30.0)});
  EXPECT_EQ(result.status, SeedStatus::MilestoneLimit);
  EXPECT_LE(result.milestones, 300u);
}

TEST(Sbl, InvalidStartIsReported) {
  Detour detour;
  detour.start = Eigen::Vector2d(deg(45), 0);  // through the box
  SblPlanner planner;
  const SeedResult result = detour.plan(planner, 1);
  EXPECT_EQ(result.status, SeedStatus::InvalidStart);
  EXPECT_NE(result.message.find("collision"), std::string::npos);
}

TEST(Sbl, ProjectsOnTheJointsThatMoveTheMostGeometry) {
  auto chain = makeChain({10, 9, 8, 7, 6, 5});
  EXPECT_EQ(sbl::projectionJoints(*chain), (std::vector<int>{0, 1}));
}

}  // namespace
}  // namespace varplan::test
