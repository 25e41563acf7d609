// The fcl backend's mesh hulls: convexHull (qhull) gives outward triangles over input points
// that keep every point inside (checked here with our own plane test), refuses flat point
// sets, and fcl's default model (hulls) never reports more distance than its exact one
// (triangles), never misses a collision of it, on the Panda's and the UR5's meshes in
// MotionBenchMaker scenes; the largest difference is printed (docs/spatial.md). The coarse
// hulls' lower bounds change no least distance and no verdict of either model.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <iomanip>
#include <iostream>
#include <random>

#include "convex_hull.h"
#include "mesh_loader.h"
#include "support/installed_plugins.h"
#include "support/mbm_scene.h"

namespace varplan::test {
namespace {

using fcl_backend::ConvexHull;
using fcl_backend::convexHull;

/** The largest height of a point above a face plane of the hull (outward normals). */
double largestHeightAboveFaces(const ConvexHull& hull, const std::vector<Eigen::Vector3d>& points) {
  double worst = -INFINITY;
  for (const auto& t : hull.triangles) {
    const Eigen::Vector3d a = hull.vertices[std::size_t(t[0])];
    const Eigen::Vector3d n =
        (hull.vertices[std::size_t(t[1])] - a).cross(hull.vertices[std::size_t(t[2])] - a).normalized();
    for (const Eigen::Vector3d& p : points) worst = std::max(worst, n.dot(p - a));
  }
  return worst;
}

TEST(ConvexHull, OfACubeWithPointsInsideIsTheCubesCornersAsTwelveOutwardTriangles) {
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 8; ++i) points.emplace_back(i & 1 ? 1 : -1, i & 2 ? 2 : -2, i & 4 ? 3 : -3);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> inside(-0.9, 0.9);
  for (int i = 0; i < 200; ++i) points.emplace_back(inside(rng), 2 * inside(rng), 3 * inside(rng));
  const auto hull = convexHull(points);
  ASSERT_TRUE(hull.has_value());
  EXPECT_EQ(hull->vertices.size(), 8u);
  EXPECT_EQ(hull->triangles.size(), 12u);
  EXPECT_EQ(hull->grown, 0.0);
  for (const Eigen::Vector3d& v : hull->vertices)
    EXPECT_DOUBLE_EQ(v.cwiseAbs().cwiseQuotient(Eigen::Vector3d(1, 2, 3)).minCoeff(), 1.0);
  // Outward: the centre lies 1, 2 or 3 below every face.
  const double centre_height = largestHeightAboveFaces(*hull, {Eigen::Vector3d::Zero()});
  EXPECT_NEAR(centre_height, -1.0, 1e-12);
  EXPECT_LE(largestHeightAboveFaces(*hull, points), 1e-12);
}

TEST(ConvexHull, RefusesPointsInOnePlaneOrTooFewOfThem) {
  std::vector<Eigen::Vector3d> flat;
  for (int i = 0; i < 30; ++i) flat.emplace_back(std::cos(i), std::sin(i), 0.5 * std::cos(i));
  EXPECT_FALSE(convexHull(flat).has_value());
  EXPECT_FALSE(convexHull({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}).has_value());
}

/** Every robot mesh of a MotionBenchMaker robot: its hull holds all its vertices. */
void expectHullsHoldTheirMeshes(const std::string& robot_name) {
  const MbmScene scene = loadMbmScene(installedPlugins(), robot_name, "table_pick_" + robot_name, "0001");
  int meshes = 0;
  for (int link = 0; link < scene.robot->linkCount(); ++link) {
    for (const Body& body : scene.robot->linkBodies(link)) {
      const auto* mesh = std::get_if<Mesh>(&body.shape);
      if (mesh == nullptr) continue;
      const auto triangles = varplan::mesh::loadMesh(mesh->file, mesh->scale);
      const auto hull = convexHull(triangles->vertices);
      ASSERT_TRUE(hull.has_value()) << mesh->file;
      ++meshes;
      EXPECT_LE(largestHeightAboveFaces(*hull, triangles->vertices), 0.0) << mesh->file;
      EXPECT_LT(hull->grown, 1e-12) << mesh->file;
      std::cout << robot_name << " " << mesh->file.filename().string() << ": " << triangles->vertices.size()
                << " vertices, hull " << hull->vertices.size() << ", grown by " << hull->grown << '\n';
    }
  }
  EXPECT_GT(meshes, 5);
}

TEST(ConvexHull, OfEveryPandaAndUr5MeshHoldsAllItsVertices) {
  expectHullsHoldTheirMeshes("panda");
  expectHullsHoldTheirMeshes("ur5");
}

/** Random configurations in two scene kinds per robot: the default model (hulls) is
 *  conservative against the triangles. */
void expectHullsConservative(const std::string& robot_name, const std::vector<std::string>& kinds,
                             int per_kind) {
  std::mt19937 rng(20261219);
  int separated = 0, colliding = 0;
  double largest_shortfall = 0.0;
  for (const std::string& kind : kinds) {
    const MbmScene scene = loadMbmScene(installedPlugins(), robot_name, kind, "0001");
    const RobotModel& robot = *scene.robot;
    const auto hulls = installedPlugins().createCollisionBackend("fcl", robot, scene.world, {});
    const auto exact = installedPlugins().createCollisionBackend("fcl", robot, scene.world, fclOnTriangles());
    for (int k = 0; k < per_kind; ++k) {
      Eigen::VectorXd q(robot.dof());
      for (int j = 0; j < q.size(); ++j) {
        q[j] =
            std::uniform_real_distribution<double>(robot.jointLimit(j).lower, robot.jointLimit(j).upper)(rng);
      }
      const DistanceResult truth = exact->distance(q), modelled = hulls->distance(q);
      if (exact->inCollision(q)) {
        ++colliding;
        ASSERT_TRUE(hulls->inCollision(q)) << kind << " q " << q.transpose();
        ASSERT_LE(modelled.distance, 0.0) << kind << " q " << q.transpose();
        continue;
      }
      ++separated;
      ASSERT_LE(modelled.distance, truth.distance + 1e-9)
          << std::setprecision(17) << kind << " q " << q.transpose() << " exceeds by "
          << modelled.distance - truth.distance << "; " << hulls->describe(modelled) << " / "
          << exact->describe(truth);
      largest_shortfall = std::max(largest_shortfall, truth.distance - std::max(modelled.distance, 0.0));
    }
  }
  std::cout << robot_name << ": " << separated << " separated, " << colliding
            << " colliding; largest distance the hulls lose " << largest_shortfall << '\n';
  EXPECT_GT(separated, per_kind / 2);
  EXPECT_GT(colliding, per_kind / 10);
}

TEST(FclMeshHulls, NeverReportMoreDistanceNorMissACollisionOfTheTriangles) {
  expectHullsConservative("panda", {"bookshelf_small_panda", "cage_panda"}, 300);
  expectHullsConservative("ur5", {"table_pick_ur5", "bookshelf_tall_ur5"}, 150);
}

/** A configuration on a planned path of MotionBenchMaker's bookshelf_tall_ur5 0002 where FCL's
 *  GJK stopped short between wrist_2_link's hull and the shelf's top: it read 0.0131 m with
 *  witnesses along whose direction the gap was -0.00025, so the query said "collides" between
 *  neighbours at 9 mm and the audit refused a path bullet certified. Core's GJK, asked when the
 *  gap lies more than 1 % below FCL's distance, measures what bullet's hulls measure. */
TEST(FclMeshHulls, AskCoreGjkWhereFclsStopsShortOfTheUr5WristAndTheShelf) {
  const MbmScene scene = loadMbmScene(installedPlugins(), "ur5", "bookshelf_tall_ur5", "0002");
  const auto hulls = installedPlugins().createCollisionBackend("fcl", *scene.robot, scene.world, {});
  const auto triangles =
      installedPlugins().createCollisionBackend("fcl", *scene.robot, scene.world, fclOnTriangles());
  const auto bullet = installedPlugins().createCollisionBackend("bullet", *scene.robot, scene.world, {});
  Eigen::VectorXd q(6);
  q << -1.6179798561637437, -1.4405039221426934, 0.9866323021406788, -0.6125934190913207,
      -0.32398742562839156, -1.301813676503817;
  const DistanceResult fcl = hulls->distance(q);
  EXPECT_NEAR(fcl.distance, 0.00965, 1e-4) << hulls->describe(fcl);
  EXPECT_NEAR(fcl.distance, bullet->distance(q).distance, 1e-6) << bullet->describe(bullet->distance(q));
  EXPECT_LE(fcl.distance, triangles->distance(q).distance + 1e-9);
  EXPECT_FALSE(hulls->inCollision(q));
}

CollisionOptions fclOptions(const std::string& mesh_model, double coarse_tolerance) {
  CollisionOptions options;
  options.parameters = ParameterSet(
      {ParameterSpec{"mesh_model", std::string(), ""}, ParameterSpec{"coarse_tolerance", 0.0, ""}},
      "collision_backend.fcl");
  options.parameters.set("mesh_model", mesh_model, "test");
  options.parameters.set("coarse_tolerance", coarse_tolerance, "test");
  return options;
}

/** Random Panda configurations in two scene kinds, for each mesh model: the coarse hulls'
 *  lower bounds leave the least distance and the verdict as the search without them. */
TEST(FclCoarseHulls, LeaveTheLeastDistanceAndTheVerdictAsTheModelWithoutThemGives) {
  std::mt19937 rng(20261220);
  int compared = 0, colliding = 0;
  for (const std::string model : {"convex_hull", "triangles"}) {
    for (const char* kind : {"bookshelf_small_panda", "table_pick_panda"}) {
      const MbmScene scene = loadMbmScene(installedPlugins(), "panda", kind, "0001");
      const RobotModel& robot = *scene.robot;
      const auto whole =
          installedPlugins().createCollisionBackend("fcl", robot, scene.world, fclOptions(model, 0));
      const auto coarse =
          installedPlugins().createCollisionBackend("fcl", robot, scene.world, fclOptions(model, 0.01));
      for (int k = 0; k < 250; ++k) {
        Eigen::VectorXd q(robot.dof());
        for (int j = 0; j < q.size(); ++j) {
          q[j] = std::uniform_real_distribution<double>(robot.jointLimit(j).lower,
                                                        robot.jointLimit(j).upper)(rng);
        }
        const DistanceResult expected = whole->distance(q), got = coarse->distance(q);
        ASSERT_EQ(coarse->inCollision(q), whole->inCollision(q))
            << model << " " << kind << " q " << q.transpose();
        if (expected.distance <= 0.0) {
          ++colliding;
          ASSERT_LE(got.distance, 0.0) << model << " " << kind << " q " << q.transpose();
          continue;
        }
        ++compared;
        ASSERT_NEAR(got.distance, expected.distance, 1e-9) << model << " " << kind << " q " << q.transpose();
      }
    }
  }
  EXPECT_GT(compared, 500);
  EXPECT_GT(colliding, 100);
}

}  // namespace
}  // namespace varplan::test
