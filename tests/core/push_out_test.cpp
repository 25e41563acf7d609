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
  double offset = 12.0;     // of the square's near face along the ray
  double half_width = 1.0;  // of the square across the ray

  /** `shift` turns the whole swing; the square stays on the ray of the tip at shoulder 0. */
  explicit GrazingSwing(double width = 1.0, double shift = 0.0) : half_width(width) {
    for (int k = 0; k <= 40; ++k) seed.push_back(Eigen::Vector2d(shift - 0.6 + 1.2 * k / 40.0, 0.8));
    offset += kGrazing - leastPointDistance(offset);
    leastPointDistance(offset);
  }
  double leastPointDistance(double near_face) {
    const Eigen::Vector2d tip =
        Eigen::Vector2d(6.0, 0.0) + 5.0 * Eigen::Vector2d(std::cos(0.8), std::sin(0.8));
    const Eigen::Vector2d along = tip.normalized(), across(-along.y(), along.x());
    const Eigen::Vector2d a = near_face * along;
    const Eigen::Vector2d side = half_width * across;
    world.obstacles = {polygonBody({a - side, a + 2 * along - side, a + 2 * along + side, a + side})};
    backend = std::make_unique<planar_polygon::PlanarPolygonBackend>(*chain, world, CollisionOptions{});
    checker = std::make_unique<PathChecker>(*chain, *backend);
    double least = 1e9;
    for (const Configuration& q : resamplePath(seed, 2001))
      least = std::min(least, backend->distance(q, false).distance);
    return least;
  }
};

VariationalSettings settingsFor(double clearance, int mesh_points = 40) {
  VariationalSettings settings;
  settings.formulation = Formulation::Penalty;
  settings.c1 = 0.5 * 1.2 * 1.2;  // the straight segment's kinetic energy, as the default pipeline
  settings.d0 = std::sqrt(2.0) * (clearance > 0.0 ? clearance : kClearance);
  settings.weights = Eigen::Vector2d::Ones();
  settings.mesh_points = mesh_points;
  settings.clearance = clearance;
  return settings;
}

OptimizationOutcome relax(const GrazingSwing& scene, double clearance, int mesh_points = 40) {
  const PluginRegistry& registry = installedPlugins();
  auto solver = registry.createBvpSolver("kinsol");
  const ParameterSet parameters(registry.info(PluginKind::BvpSolver, "kinsol", "test").parameters);
  return optimizePath(*scene.checker, scene.seed, settingsFor(clearance, mesh_points), *solver, parameters,
                      BvpOptions{});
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

/** A post 0.1 wide grazed at 1e-4 a quarter of the way between two of 10 mesh points: every
 *  mesh point and every segment midpoint (where the relaxation's forces act) keeps the
 *  clearance, only the segment between them dips. */
TEST(PushOut, ADipBetweenTwoMeshPointsIsMovedOutToTheStatedClearance) {
  constexpr int kMeshPoints = 10;
  constexpr double kPostClearance = 0.1;
  constexpr double kSpacing = 1.2 / (kMeshPoints - 1);
  double dip = 0.0;  // the shoulder angle of the least distance along the unshifted swing
  {
    GrazingSwing probe(0.05);
    double least = 1e9;
    for (const Configuration& q : resamplePath(probe.seed, 2001)) {
      const double d = probe.backend->distance(q, false).distance;
      if (d < least) {
        least = d;
        dip = q[0];
      }
    }
  }
  GrazingSwing scene(0.05, dip - 0.25 * kSpacing - (-0.6 + 4 * kSpacing));  // point 4 a quarter before
  EXPECT_NEAR(scene.leastPointDistance(scene.offset), kGrazing, 2e-5);
  const Path mesh = resamplePath(scene.seed, kMeshPoints);
  for (std::size_t k = 0; k + 1 < mesh.size(); ++k) {
    EXPECT_GT(scene.backend->distance(mesh[k], false).distance, kPostClearance);
    EXPECT_GT(scene.backend->distance(0.5 * (mesh[k] + mesh[k + 1]), false).distance, kPostClearance);
  }

  const OptimizationOutcome outcome = relax(scene, kPostClearance, kMeshPoints);
  EXPECT_GT(outcome.push_out_iterations, 0);
  EXPECT_GT(outcome.path.size(), mesh.size());  // refined where the segment dips
  ASSERT_TRUE(scene.checker->pathFree(outcome.path));
  EXPECT_EQ(outcome.path.front(), scene.seed.front());
  EXPECT_EQ(outcome.path.back(), scene.seed.back());
  // Continuous, not only at the mesh points: the whole path keeps the clearance, less the
  // relaxation's 10 % slack and the push-out's 5 % stopping share.
  EXPECT_GT(scene.checker->pathDistance(outcome.path).lower_bound, 0.85 * kPostClearance);
}

}  // namespace
}  // namespace varplan::test
