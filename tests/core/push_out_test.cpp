// A seed that grazes an obstacle: the paper's relaxation cannot move it (its force fades
// to zero at contact and its iterates may not come closer), while with a clearance to keep
// the smooth push-out first moves it out, every iterate certified free.
#include <gtest/gtest.h>

#include <cmath>

#include "support/installed_plugins.h"
#include "support/planar_fixtures.h"
#include "varplan/pipeline/variational.h"
#include "varplan/plugin/path_utils.h"

namespace varplan::test {
namespace {

constexpr double kGrazing = 1e-4;
constexpr double kClearance = 0.5;

/** Two links (6, 5), the elbow bent at 0.8 rad, the shoulder swinging from -0.6 to 0.6 rad;
 *  a square on the ray through the tip at mid-swing, just beyond its reach, moved along the
 *  ray until the swing passes it at kGrazing. Folding the elbow further pulls the tip in:
 *  there is free space to keep kClearance. */
struct GrazingSwing {
  std::unique_ptr<planar_chain::PlanarChainModel> chain = makeChain({6, 5}, 1.0);
  World world;
  std::unique_ptr<planar_polygon::PlanarPolygonBackend> backend;
  std::unique_ptr<PathChecker> checker;
  Path seed;
  double offset = 12.0;  // of the square's near face along the ray

  GrazingSwing() {
    for (int k = 0; k <= 40; ++k) seed.push_back(Eigen::Vector2d(-0.6 + 1.2 * k / 40.0, 0.8));
    offset += kGrazing - leastPointDistance(offset);
    leastPointDistance(offset);
  }
  double leastPointDistance(double near_face) {
    const Eigen::Vector2d tip =
        Eigen::Vector2d(6.0, 0.0) + 5.0 * Eigen::Vector2d(std::cos(0.8), std::sin(0.8));
    const Eigen::Vector2d along = tip.normalized(), across(-along.y(), along.x());
    const Eigen::Vector2d a = near_face * along;
    world.obstacles = {polygonBody({a - across, a + 2 * along - across, a + 2 * along + across, a + across})};
    backend = std::make_unique<planar_polygon::PlanarPolygonBackend>(*chain, world, CollisionOptions{});
    checker = std::make_unique<PathChecker>(*chain, *backend);
    double least = 1e9;
    for (const Configuration& q : resamplePath(seed, 2001))
      least = std::min(least, backend->distance(q, false).distance);
    return least;
  }
};

VariationalSettings settingsFor(double clearance) {
  VariationalSettings settings;
  settings.formulation = Formulation::Penalty;
  settings.c1 = 0.5 * 1.2 * 1.2;  // the straight segment's kinetic energy, as the default pipeline
  settings.d0 = std::sqrt(2.0) * kClearance;
  settings.weights = Eigen::Vector2d::Ones();
  settings.mesh_points = 40;
  settings.clearance = clearance;
  return settings;
}

OptimizationOutcome relax(const GrazingSwing& scene, double clearance) {
  const PluginRegistry& registry = installedPlugins();
  auto solver = registry.createBvpSolver("kinsol");
  const ParameterSet parameters(registry.info(PluginKind::BvpSolver, "kinsol", "test").parameters);
  return optimizePath(*scene.checker, scene.seed, settingsFor(clearance), *solver, parameters, BvpOptions{});
}

TEST(PushOut, TheSeedReallyGrazes) {
  GrazingSwing scene;
  const double least = scene.leastPointDistance(scene.offset);
  EXPECT_NEAR(least, kGrazing, 2e-5);
  EXPECT_TRUE(scene.checker->pathFree(scene.seed));
}

TEST(PushOut, WithoutAClearanceTheRelaxationStaysAtTheObstacle) {
  GrazingSwing scene;
  const OptimizationOutcome outcome = relax(scene, 0.0);
  EXPECT_EQ(outcome.push_out_iterations, 0);
  EXPECT_LT(scene.checker->pathDistance(outcome.path).lower_bound, 0.05 * kClearance);
}

TEST(PushOut, AGrazingSeedIsMovedOutToTheStatedClearance) {
  GrazingSwing scene;
  const OptimizationOutcome outcome = relax(scene, kClearance);
  EXPECT_GT(outcome.push_out_iterations, 0);
  ASSERT_TRUE(scene.checker->pathFree(outcome.path));
  EXPECT_EQ(outcome.path.front(), scene.seed.front());
  EXPECT_EQ(outcome.path.back(), scene.seed.back());
  // The ends keep what they have; the interior keeps the clearance, less the relaxation's
  // 10 % slack below the pushed path.
  double interior = 1e9;
  for (std::size_t k = 1; k + 1 < outcome.path.size(); ++k)
    interior = std::min(interior, scene.backend->distance(outcome.path[k], false).distance);
  EXPECT_GT(interior, 0.85 * kClearance);
}

}  // namespace
}  // namespace varplan::test
