// The certified continuous check against geometry built to fool sampling: walls thinner than
// any sampling step, long fast links, an obstacle touching the start, paths grazing an
// obstacle at 1e-9. Single-link sweeps have exact answers (a link turning about its joint
// sweeps an annular sector), so those are checked against closed forms; random thin-wall
// cases against the independent check, sampled finely enough that no body point moves
// more than half a wall's thickness between samples.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "support/independent_check.h"
#include "support/planar_fixtures.h"
#include "varplan/plugin/path_checker.h"

namespace varplan::test {
namespace {

/** One link turning about the origin, with the world given. */
struct TurningLink {
  TurningLink(double length, double width, World world_in)
      : chain(makeChain({length}, width)),
        world(std::move(world_in)),
        backend(*chain, world, {}),
        checker(*chain, backend) {}
  std::unique_ptr<planar_chain::PlanarChainModel> chain;
  World world;
  planar_polygon::PlanarPolygonBackend backend;
  PathChecker checker;
};

Eigen::VectorXd angle(double radians) {
  return Eigen::VectorXd::Constant(1, radians);
}

/** A thin rectangle along the ray at `direction`, from radius r0 to r1, `thickness` wide. */
Body radialWall(double direction, double r0, double r1, double thickness) {
  const Pt along(std::cos(direction), std::sin(direction)), across(-along.y(), along.x());
  const double h = 0.5 * thickness;
  return polygonBody(
      {r0 * along - h * across, r1 * along - h * across, r1 * along + h * across, r0 * along + h * across});
}

/** A square of side `side` centred at polar (radius, direction). */
Body squareAt(double radius, double direction, double side) {
  const Pt c = radius * Pt(std::cos(direction), std::sin(direction));
  const double h = 0.5 * side;
  return polygonBody({c + Pt(-h, -h), c + Pt(h, -h), c + Pt(h, h), c + Pt(-h, h)});
}

TEST(AdversarialCertificate, AWallThinnerThanAnySamplingStepIsFound) {
  // A 1e-9-thick wall on the 45-degree ray, radii 4 to 6; a 1e-6-wide link of length 10. Turning
  // from 0 to 90 degrees sweeps every direction between: the link crosses the wall (exact).
  World world;
  world.obstacles.push_back(radialWall(M_PI / 4, 4.0, 6.0, 1e-9));
  const TurningLink arm(10.0, 1e-6, world);
  ASSERT_TRUE(arm.checker.isValid(angle(0.0)));
  ASSERT_TRUE(arm.checker.isValid(angle(M_PI / 2)));
  EXPECT_FALSE(arm.checker.segmentFree(angle(0.0), angle(M_PI / 2)));
  EXPECT_LE(arm.checker.segmentDistance(angle(0.0), angle(M_PI / 2)).lower_bound, 0.0);
  EXPECT_FALSE(arm.checker.pathFree({angle(0.0), angle(M_PI / 2)}));
  // Sampling every 1e-3 rad misses it: the link is never on the wall at a sample.
  int samples_touching = 0;
  for (int s = 0; s <= 1571; ++s) samples_touching += arm.checker.isValid(angle(s * 1e-3)) ? 0 : 1;
  EXPECT_EQ(samples_touching, 0);
  // Stopping one degree short is free: the nearest wall point (radius 4) is 4 sin(1 deg) from
  // the link's axis at 44 degrees, less the halves of the widths.
  const double exact = 4.0 * std::sin(M_PI / 180) - 0.5e-6 - 0.5e-9 * std::cos(M_PI / 180);
  EXPECT_TRUE(arm.checker.segmentFree(angle(0.0), angle(44 * M_PI / 180)));
  const ContinuousDistance d = arm.checker.segmentDistance(angle(0.0), angle(44 * M_PI / 180));
  EXPECT_LE(d.lower_bound, exact + 1e-12);
  EXPECT_GE(d.lower_bound, exact - std::max(PathChecker::kAbsTolerance, PathChecker::kRelTolerance * exact));
}

TEST(AdversarialCertificate, ALongFastLinkCannotJumpASmallObstacle) {
  // A 1000-long link turning 0.01 rad: its tip moves 10 while a 1e-3 square waits at radius
  // 999.5 in the middle of the turn. Beyond the tip (radius 1000.5) the same turn is free.
  World blocked;
  blocked.obstacles.push_back(squareAt(999.5, 0.005, 1e-3));
  const TurningLink arm(1000.0, 1e-3, blocked);
  ASSERT_TRUE(arm.checker.isValid(angle(0.0)));
  ASSERT_TRUE(arm.checker.isValid(angle(0.01)));
  EXPECT_FALSE(arm.checker.segmentFree(angle(0.0), angle(0.01)));
  EXPECT_LE(arm.checker.segmentDistance(angle(0.0), angle(0.01)).lower_bound, 0.0);

  World clear;
  clear.obstacles.push_back(squareAt(1000.5, 0.005, 1e-3));
  const TurningLink free_arm(1000.0, 1e-3, clear);
  EXPECT_TRUE(free_arm.checker.segmentFree(angle(0.0), angle(0.01)));
  // Exact: the turn sweeps a sector of the disc reaching the link's corners, whose direction
  // includes that of the square's corner nearest the joint; the gap between them is the least.
  const double cx = 1000.5 * std::cos(0.005), cy = 1000.5 * std::sin(0.005);
  const double exact = std::hypot(cx - 0.5e-3, cy - 0.5e-3) - std::hypot(1000.0, 0.5e-3);
  const ContinuousDistance d = free_arm.checker.segmentDistance(angle(0.0), angle(0.01));
  EXPECT_LE(d.lower_bound, exact + 1e-9);
  EXPECT_GE(d.lower_bound, exact - PathChecker::kRelTolerance * exact);
}

TEST(AdversarialCertificate, AnObstacleTouchingTheStartMakesItInvalid) {
  // The link (width 2) spans y in [-1, 1] at angle 0; a square whose lower edge is y = 1.
  World world;
  world.obstacles.push_back(polygonBody({{2, 1}, {4, 1}, {4, 3}, {2, 3}}));
  const TurningLink arm(10.0, 2.0, world);
  EXPECT_DOUBLE_EQ(arm.checker.distance(angle(0.0)), 0.0);
  EXPECT_FALSE(arm.checker.isValid(angle(0.0)));
  EXPECT_FALSE(arm.checker.segmentFree(angle(0.0), angle(-0.5)));
  EXPECT_TRUE(arm.checker.segmentDistance(angle(0.0), angle(-0.5)).collides());
  EXPECT_FALSE(arm.checker.pathFree({angle(0.0), angle(-0.5)}));
}

/** A link of length 10 and width 2 turning from 0 to 90 degrees sweeps a quarter disc of the
 *  radius its outer corners reach, sqrt(101); an axis-aligned unit square on the 45-degree ray
 *  has its corner nearest the joint on that ray: placed `gap` beyond the disc, it is missed by
 *  exactly `gap` (penetrated when negative). */
TurningLink grazing(double gap) {
  const double reach = std::sqrt(101.0);
  World world;
  world.obstacles.push_back(squareAt(reach + gap + 0.5 * std::sqrt(2.0), M_PI / 4, 1.0));
  return TurningLink(10.0, 2.0, world);
}

TEST(AdversarialCertificate, AGrazingPathIsNeverCertifiedAboveItsTrueClearance) {
  for (double gap : {1e-9, 1e-6, 1e-3}) {
    const TurningLink arm = grazing(gap);
    const ContinuousDistance d = arm.checker.segmentDistance(angle(0.0), angle(M_PI / 2));
    EXPECT_LE(d.lower_bound, gap + 1e-12) << gap;
    EXPECT_GT(d.upper_bound, 0.0) << gap;
    EXPECT_GE(d.lower_bound, gap - PathChecker::kAbsTolerance) << gap;
    // Certified free only with a clearance above the certification tolerance.
    if (gap > PathChecker::kAbsTolerance) {
      EXPECT_TRUE(arm.checker.segmentFree(angle(0.0), angle(M_PI / 2)));
    }
  }
}

TEST(AdversarialCertificate, APathPenetratingByOneNanometreIsRefused) {
  for (double gap : {-1e-9, -1e-6, -1e-3}) {
    const TurningLink arm = grazing(gap);
    ASSERT_TRUE(arm.checker.isValid(angle(0.0)));
    ASSERT_TRUE(arm.checker.isValid(angle(M_PI / 2)));
    EXPECT_FALSE(arm.checker.segmentFree(angle(0.0), angle(M_PI / 2))) << gap;
    EXPECT_LE(arm.checker.segmentDistance(angle(0.0), angle(M_PI / 2)).lower_bound, 0.0) << gap;
    EXPECT_FALSE(arm.checker.pathFree({angle(0.0), angle(M_PI / 4 - 0.3), angle(M_PI / 2)})) << gap;
  }
}

/** Random segments of a 3-link chain among walls 0.01 thick: certified free is never
 *  contradicted by a sampling in which no body point moves more than 0.004 per step. */
TEST(AdversarialCertificate, RandomSegmentsAmongThinWallsAgreeWithAFineSampling) {
  const std::vector<double> lengths{6.0, 5.0, 4.0};
  const auto chain = makeChain(lengths, 0.05);
  World world;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int k = 0; k < 6; ++k) {
    const double direction = 2 * M_PI * unit(rng), r0 = 2.0 + 10.0 * unit(rng);
    world.obstacles.push_back(radialWall(direction, r0, r0 + 1.0 + 3.0 * unit(rng), 0.01));
  }
  const planar_polygon::PlanarPolygonBackend backend(*chain, world, {});
  const PathChecker checker(*chain, backend);
  const double reach = 15.0;  // each joint's sweep bound is at most the chain's length
  int free = 0, blocked = 0;
  std::uniform_real_distribution<double> any_angle(-M_PI, M_PI);
  for (int trial = 0; free + blocked < 60 && trial < 1000; ++trial) {
    Eigen::VectorXd a(3), b(3);
    for (int j = 0; j < 3; ++j) {
      a[j] = any_angle(rng);
      b[j] = a[j] + 0.6 * any_angle(rng);
    }
    if (!checker.isValid(a) || !checker.isValid(b)) continue;
    const double step = 0.004 / (3 * reach);  // radians per joint per sample: <= 0.004 of motion
    const bool sampled_collides = pathCollidesIndependently(chain->spec(), world, {a, b}, step);
    const bool certified_free = checker.segmentFree(a, b);
    if (certified_free) {
      EXPECT_FALSE(sampled_collides) << a.transpose() << " -> " << b.transpose();
    }
    if (sampled_collides) {
      EXPECT_FALSE(certified_free) << a.transpose() << " -> " << b.transpose();
    }
    (certified_free ? free : blocked)++;
  }
  EXPECT_GT(free, 5);
  EXPECT_GT(blocked, 5);
}

}  // namespace
}  // namespace varplan::test
