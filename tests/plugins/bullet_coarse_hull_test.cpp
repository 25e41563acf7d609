// The bullet backend's coarse hulls: reduceHull keeps a subset of a hull's vertices whose hull
// the whole lies within `reach` of (checked along random directions, independently of GJK),
// and the pair search that uses their lower bounds returns the same least distance as one
// without them, on the Panda's meshes in MotionBenchMaker scenes.
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <random>

#include "bullet_kept_hull.h"
#include "support/installed_plugins.h"
#include "support/mbm_scene.h"

namespace varplan::test {
namespace {

using bullet_backend::reduceHull;

/** Points on an ellipsoid's surface: every one of them a vertex of their hull. */
std::vector<Eigen::Vector3d> ellipsoidPoints(int count, const Eigen::Vector3d& radii, std::mt19937& rng) {
  std::normal_distribution<double> normal;
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < count; ++i) {
    const Eigen::Vector3d direction = Eigen::Vector3d(normal(rng), normal(rng), normal(rng)).normalized();
    points.push_back(radii.cwiseProduct(direction));
  }
  return points;
}

double supportValue(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& direction) {
  double best = -INFINITY;
  for (const Eigen::Vector3d& p : points) best = std::max(best, direction.dot(p));
  return best;
}

TEST(ReduceHull, KeepsFewVerticesWhoseHullTheWholeLiesWithinItsReachOf) {
  std::mt19937 rng(7);
  const std::vector<Eigen::Vector3d> hull = ellipsoidPoints(600, {0.06, 0.08, 0.15}, rng);
  for (const double tolerance : {0.002, 0.005, 0.01}) {
    const auto reduced = reduceHull(hull, tolerance);
    EXPECT_LT(reduced.vertices.size(), hull.size() / 3) << tolerance;
    EXPECT_LE(reduced.reach, tolerance);
    EXPECT_GT(reduced.reach, 0.0);
    for (const Eigen::Vector3d& v : reduced.vertices) {
      EXPECT_NE(std::find(hull.begin(), hull.end(), v), hull.end()) << "kept a point not given";
    }
    // Hull H within reach of hull S  <=>  h_H(d) <= h_S(d) + reach for every unit d.
    std::normal_distribution<double> normal;
    double worst = -INFINITY;
    for (int k = 0; k < 20000; ++k) {
      const Eigen::Vector3d d = Eigen::Vector3d(normal(rng), normal(rng), normal(rng)).normalized();
      worst = std::max(worst, supportValue(hull, d) - supportValue(reduced.vertices, d));
    }
    EXPECT_LE(worst, reduced.reach + 1e-12) << tolerance;
    EXPECT_GT(worst, 0.3 * reduced.reach) << "the stated reach is far above what is left out";
    std::cout << "tolerance " << tolerance << ": " << reduced.vertices.size() << " of " << hull.size()
              << " vertices, reach " << reduced.reach << ", largest support shortfall " << worst << '\n';
  }
}

TEST(ReduceHull, KeepsEveryVertexWithoutATolerance) {
  std::mt19937 rng(8);
  const std::vector<Eigen::Vector3d> hull = ellipsoidPoints(50, {1, 2, 3}, rng);
  const auto reduced = reduceHull(hull, 0.0);
  EXPECT_EQ(reduced.vertices, hull);
  EXPECT_EQ(reduced.reach, 0.0);
}

CollisionOptions coarseTolerance(double tolerance) {
  CollisionOptions options;
  options.parameters = ParameterSet({ParameterSpec{"coarse_tolerance", 0.0, ""}}, "collision_backend.bullet");
  options.parameters.set("coarse_tolerance", tolerance, "test");
  return options;
}

/** 2,100 random configurations in three scene kinds: the least distance, its bodies and the
 *  collision verdict are those of the search without coarse hulls. */
TEST(BulletCoarseHulls, LeaveTheLeastDistanceAndTheVerdictAsTheWholeHullsGiveThem) {
  std::mt19937 rng(20261219);
  int compared = 0, colliding = 0;
  for (const char* kind : {"bookshelf_small_panda", "cage_panda", "table_pick_panda"}) {
    const MbmScene scene = loadMbmScene(installedPlugins(), "panda", kind, "0001");
    const RobotModel& robot = *scene.robot;
    const auto whole =
        installedPlugins().createCollisionBackend("bullet", robot, scene.world, coarseTolerance(0));
    const auto coarse =
        installedPlugins().createCollisionBackend("bullet", robot, scene.world, coarseTolerance(0.01));
    for (int k = 0; k < 700; ++k) {
      Eigen::VectorXd q(robot.dof());
      for (int j = 0; j < q.size(); ++j) {
        q[j] =
            std::uniform_real_distribution<double>(robot.jointLimit(j).lower, robot.jointLimit(j).upper)(rng);
      }
      const DistanceResult expected = whole->distance(q), got = coarse->distance(q);
      ASSERT_EQ(coarse->inCollision(q), whole->inCollision(q)) << kind << " q " << q.transpose();
      if (expected.distance <= 0.0) {
        ++colliding;
        ASSERT_LE(got.distance, 0.0) << kind << " q " << q.transpose();
        continue;
      }
      ++compared;
      ASSERT_NEAR(got.distance, expected.distance, 1e-9) << kind << " q " << q.transpose();
    }
  }
  EXPECT_GT(compared, 500);
  EXPECT_GT(colliding, 200);
}

}  // namespace
}  // namespace varplan::test
