// Property tests of the distance every backend reports, over 10,000 random cases each:
// planar_polygon against brute force over polygon edges (tests/support/independent_check.h,
// its own kinematics), fcl and bullet on the same worlds extruded to prisms, and fcl against
// bullet on the Panda in a MotionBenchMaker scene. The worst disagreements are printed.
#include <gtest/gtest.h>

#include <iostream>
#include <numeric>
#include <random>

#include "support/independent_check.h"
#include "support/installed_plugins.h"
#include "support/mbm_scene.h"
#include "support/planar_fixtures.h"

namespace varplan::test {
namespace {

constexpr int kWorlds = 1000;
constexpr int kConfigurationsPerWorld = 10;  // 10,000 cases

/** A simple polygon, star-shaped about its centre (concave when the radii vary), anticlockwise. */
std::vector<Pt> randomStarPolygon(std::mt19937& rng, const Pt& centre, double radius) {
  const int sides = std::uniform_int_distribution<int>(3, 8)(rng);
  std::vector<double> angles;
  const double sector = 2 * M_PI / sides;
  for (int k = 0; k < sides; ++k) {
    angles.push_back(k * sector + std::uniform_real_distribution<double>(0.1, 0.9)(rng) * sector);
  }
  std::vector<Pt> vertices;
  for (double a : angles) {
    const double r = radius * std::uniform_real_distribution<double>(0.35, 1.0)(rng);
    vertices.push_back(centre + r * Pt(std::cos(a), std::sin(a)));
  }
  return vertices;
}

struct RandomPlanarCase {
  planar_chain::ChainSpec spec;
  World world;
  double padding = 0.0;
};

/** 1 to 8 links, 1 to 4 obstacles within reach, bounds in half the cases, padding in a third. */
RandomPlanarCase randomPlanarCase(std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  RandomPlanarCase c;
  const int links = std::uniform_int_distribution<int>(1, 8)(rng);
  double reach = 0.0;
  for (int i = 0; i < links; ++i) {
    c.spec.link_lengths.push_back(1.0 + 9.0 * unit(rng));
    reach += c.spec.link_lengths.back();
  }
  c.spec.link_width = 0.2 + 1.8 * unit(rng);
  const int obstacles = std::uniform_int_distribution<int>(1, 4)(rng);
  for (int k = 0; k < obstacles; ++k) {
    const double r = reach * std::sqrt(unit(rng)) + 1.0, a = 2 * M_PI * unit(rng);
    const Pt centre = r * Pt(std::cos(a), std::sin(a));
    c.world.obstacles.push_back(polygonBody(randomStarPolygon(rng, centre, 0.5 + 0.3 * reach * unit(rng))));
  }
  if (unit(rng) < 0.5) {
    const double half = reach * (0.6 + 0.6 * unit(rng));
    c.world.bounds = PlanarBounds{{-half, -half}, {half, half}};
  }
  if (unit(rng) < 1.0 / 3.0) c.padding = 0.3 * unit(rng);
  return c;
}

Eigen::VectorXd randomAngles(std::mt19937& rng, int dof) {
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  Eigen::VectorXd q(dof);
  for (int j = 0; j < dof; ++j) q[j] = angle(rng);
  return q;
}

/** Disagreement counts and the worst, per backend. */
struct Tally {
  int separated = 0, overlapping = 0;
  double worst_error = 0.0;        ///< |backend - exact| where both say separated
  double worst_above_exact = 0.0;  ///< backend - exact at its largest (conservative: <= 0)
};

void printTally(const std::string& what, const Tally& t) {
  std::cout << what << ": " << t.separated << " separated, " << t.overlapping
            << " overlapping; worst |error| " << t.worst_error << ", worst above exact "
            << t.worst_above_exact << '\n';
}

TEST(DistanceProperty, PlanarPolygonEqualsBruteForceOverEdges) {
  std::mt19937 rng(20261215);
  Tally tally;
  for (int w = 0; w < kWorlds; ++w) {
    const RandomPlanarCase c = randomPlanarCase(rng);
    const planar_chain::PlanarChainModel chain(c.spec);
    const planar_polygon::PlanarPolygonBackend backend(chain, c.world, CollisionOptions{c.padding});
    for (int k = 0; k < kConfigurationsPerWorld; ++k) {
      const Eigen::VectorXd q = randomAngles(rng, chain.dof());
      const IndependentDistance exact = distanceIndependently(c.spec, c.world, q);
      const double d = backend.distance(q).distance;
      ASSERT_EQ(backend.inCollision(q), exact.collides(c.padding)) << "world " << w << " q " << q.transpose();
      if (exact.collides(c.padding)) {
        ++tally.overlapping;
        ASSERT_LE(d, 1e-12) << "world " << w << " q " << q.transpose();
        continue;
      }
      ++tally.separated;
      const double error = d - exact.padded(c.padding);
      tally.worst_error = std::max(tally.worst_error, std::abs(error));
      tally.worst_above_exact = std::max(tally.worst_above_exact, error);
      ASSERT_NEAR(error, 0.0, 1e-9) << "world " << w << " q " << q.transpose();
    }
  }
  printTally("planar_polygon vs brute force", tally);
  EXPECT_GT(tally.separated, 1000);
  EXPECT_GT(tally.overlapping, 1000);
}

/** The same random cases through the 3D backends (the polygons extruded to prisms): exact
 *  shapes, so the distance is the planar one up to the solvers' tolerance, and an overlap is
 *  never reported as separated. */
class ExtrudedDistanceProperty : public ::testing::TestWithParam<std::string> {};

TEST_P(ExtrudedDistanceProperty, EqualsBruteForceOverEdges) {
  std::mt19937 rng(20261215);
  Tally tally;
  int disagreeing_collision_checks = 0;
  for (int w = 0; w < kWorlds; ++w) {
    const RandomPlanarCase c = randomPlanarCase(rng);
    const planar_chain::PlanarChainModel chain(c.spec);
    const auto backend = installedPlugins().createCollisionBackend(GetParam(), chain, c.world, {c.padding});
    const double reach = std::accumulate(c.spec.link_lengths.begin(), c.spec.link_lengths.end(), 0.0);
    const double tolerance = 1e-6 * reach;
    for (int k = 0; k < kConfigurationsPerWorld; ++k) {
      const Eigen::VectorXd q = randomAngles(rng, chain.dof());
      const IndependentDistance exact = distanceIndependently(c.spec, c.world, q);
      const double d = backend->distance(q).distance;
      const double expected = exact.padded(c.padding);
      if (exact.collides(c.padding)) {
        ++tally.overlapping;
        ASSERT_LE(d, tolerance) << "an overlap reported as separated: world " << w << " q " << q.transpose();
      } else {
        ++tally.separated;
        tally.worst_error = std::max(tally.worst_error, std::abs(d - expected));
        tally.worst_above_exact = std::max(tally.worst_above_exact, d - expected);
        ASSERT_NEAR(d, expected, tolerance) << "world " << w << " q " << q.transpose();
      }
      // The boolean check may differ from the exact one only within the tolerance of contact.
      if (backend->inCollision(q) != exact.collides(c.padding)) {
        ++disagreeing_collision_checks;
        ASSERT_LT(std::abs(expected), tolerance) << "world " << w << " q " << q.transpose();
      }
    }
  }
  printTally(GetParam() + " (extruded) vs brute force", tally);
  std::cout << "  boolean checks disagreeing within the tolerance of contact: "
            << disagreeing_collision_checks << '\n';
  EXPECT_GT(tally.separated, 1000);
  EXPECT_GT(tally.overlapping, 1000);
}

INSTANTIATE_TEST_SUITE_P(Spatial, ExtrudedDistanceProperty, ::testing::Values("fcl", "bullet"));

/** The Panda's meshes in every MotionBenchMaker scene kind, 10,010 random configurations within
 *  the joint limits: bullet models each mesh by its convex hull, which contains it, so bullet
 *  never reports more than fcl (exact triangles) and never misses a collision fcl finds. */
TEST(SpatialDistanceProperty, BulletsHullsNeverAboveFclsMeshesOnThePanda) {
  const char* const kinds[] = {
      "bookshelf_small_panda", "bookshelf_tall_panda",  "bookshelf_thin_panda", "box_panda", "cage_panda",
      "table_pick_panda",      "table_under_pick_panda"};
  constexpr int kPerScene = 1430;
  constexpr double kTolerance = 1e-6;  // metres: the GJK solvers' tolerances
  std::mt19937 rng(20261215);
  int separated = 0, colliding = 0;
  double worst_above = -INFINITY, largest_hull_gap = 0.0;
  for (const char* kind : kinds) {
    const MbmScene scene = loadMbmScene(installedPlugins(), "panda", kind, "0001");
    const RobotModel& robot = *scene.robot;
    const auto fcl = installedPlugins().createCollisionBackend("fcl", robot, scene.world, fclOnTriangles());
    const auto bullet = installedPlugins().createCollisionBackend("bullet", robot, scene.world, {});
    for (int k = 0; k < kPerScene; ++k) {
      Eigen::VectorXd q(robot.dof());
      for (int j = 0; j < q.size(); ++j) {
        q[j] =
            std::uniform_real_distribution<double>(robot.jointLimit(j).lower, robot.jointLimit(j).upper)(rng);
      }
      const double exact = fcl->distance(q).distance, hulls = bullet->distance(q).distance;
      if (fcl->inCollision(q)) {
        ++colliding;
        ASSERT_TRUE(bullet->inCollision(q)) << kind << " q " << q.transpose();
        ASSERT_LE(hulls, kTolerance) << kind << " q " << q.transpose();
        continue;
      }
      ++separated;
      worst_above = std::max(worst_above, hulls - exact);
      largest_hull_gap = std::max(largest_hull_gap, exact - hulls);
      ASSERT_LE(hulls, exact + kTolerance)
          << kind << " q " << q.transpose() << ": " << bullet->describe(bullet->distance(q));
    }
  }
  std::cout << "Panda, fcl vs bullet: " << separated << " separated, " << colliding
            << " colliding; bullet - fcl at most " << worst_above << " m; the hulls' largest shortfall "
            << largest_hull_gap << " m\n";
  EXPECT_GT(separated, 1000);
  EXPECT_GT(colliding, 1000);
}

/** A configuration on a path of MotionBenchMaker's table_pick 0003 where bullet's GJK stopped
 *  early with a direction along which the hand's hull and the box did not separate: the query
 *  read 0 (a false contact) between neighbours at 6.8 and 7.3 mm, and the bench's audit
 *  refused the path. The pair detector's normal separates them. */
TEST(SpatialDistanceProperty, BulletSeparatesTheHandWhereGjkStoppedEarly) {
  const MbmScene scene = loadMbmScene(installedPlugins(), "panda", "table_pick_panda", "0003");
  const auto fcl =
      installedPlugins().createCollisionBackend("fcl", *scene.robot, scene.world, fclOnTriangles());
  const auto bullet = installedPlugins().createCollisionBackend("bullet", *scene.robot, scene.world, {});
  Eigen::VectorXd q(7);
  q << -0.18724201639034438, 1.1013517368006285, -1.5721741002275729, -0.3426965000828859,
      -1.8414756418921385, 3.0984986296536476, 1.4175957267459658;
  const double exact = fcl->distance(q).distance, hulls = bullet->distance(q).distance;
  EXPECT_NEAR(exact, 0.00704, 1e-4) << fcl->describe(fcl->distance(q));
  EXPECT_GT(hulls, 0.9 * exact) << bullet->describe(bullet->distance(q));
  EXPECT_LE(hulls, exact + 1e-6);
  EXPECT_FALSE(bullet->inCollision(q));
}

/** A configuration on a shortcut of MotionBenchMaker's table_under_pick 0001 where bullet's GJK
 *  stopped with witnesses whose direction barely separated the hand's hull from a box: the gap
 *  along it, the query's lower bound, read 2.6e-6 m where fcl measures 0.0216, and the shortened
 *  path was reported at 8 mm. Started again from that direction GJK converges. */
TEST(SpatialDistanceProperty, BulletRestartsGjkWhoseWitnessesBarelySeparate) {
  const MbmScene scene = loadMbmScene(installedPlugins(), "panda", "table_under_pick_panda", "0001");
  const auto fcl =
      installedPlugins().createCollisionBackend("fcl", *scene.robot, scene.world, fclOnTriangles());
  const auto bullet = installedPlugins().createCollisionBackend("bullet", *scene.robot, scene.world, {});
  Eigen::VectorXd q(7);
  q << -2.510376035717071, -1.5858696840592266, -0.57504649884226589, -1.1047667921153939, 0.51502352809939,
      3.3593305644198339, 1.0510320919935077;
  const double exact = fcl->distance(q).distance, hulls = bullet->distance(q).distance;
  EXPECT_NEAR(exact, 0.02157, 1e-4) << fcl->describe(fcl->distance(q));
  EXPECT_GT(hulls, 0.99 * exact) << bullet->describe(bullet->distance(q));
  EXPECT_LE(hulls, exact + 1e-6);
}

}  // namespace
}  // namespace varplan::test
