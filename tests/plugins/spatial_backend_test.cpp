// Backend conformance: the same hand-computed distance cases through fcl and bullet
// (and planar_polygon where the case is planar), gradients against finite differences.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "support/finite_difference.h"
#include "support/spatial_fixtures.h"
#include "varplan/kit/spatial/planar_extrusion.h"
#include "varplan/pipeline/problem.h"

#include "support/installed_plugins.h"

namespace varplan::test {
namespace {

const PluginRegistry& registry() {
  return installedPlugins();
}

struct DistanceCase {
  std::string name;
  std::string probe;  ///< inner XML of the probe's <collision>
  Shape obstacle;
  Eigen::Vector3d at;
  std::function<double(double)> distance;  ///< exact distance at q
  std::vector<double> qs;
};

std::string mesh() {
  return std::string(R"(<geometry><mesh filename=")") + VARPLAN_TEST_DATA_DIR +
         R"(/meshes/cube_0.2.obj"/></geometry>)";
}

std::vector<DistanceCase> cases() {
  const double s3 = 0.7 * 0.7 * 2;
  return {
      {"sphere_sphere",
       R"(<geometry><sphere radius="0.1"/></geometry>)",
       Sphere{0.2},
       {1, 0, 0},
       [](double q) { return 1 - q - 0.3; },
       {-0.5, 0.0, 0.6}},
      {"box_box_faces",
       R"(<geometry><box size="0.2 0.2 0.2"/></geometry>)",
       Box{{0.4, 0.4, 0.4}},
       {1, 0, 0},
       [](double q) { return 1 - q - 0.3; },
       {-0.5, 0.0, 0.6}},
      {"box_box_corners",
       R"(<geometry><box size="0.2 0.2 0.2"/></geometry>)",
       Box{{0.4, 0.4, 0.4}},
       {1, 1, 1},
       [s3](double q) { return std::sqrt(std::pow(std::max(1 - q - 0.3, 0.0), 2) + s3); },
       {-0.5, 0.2, 0.9, 1.3}},
      {"sphere_box_edge",
       R"(<geometry><sphere radius="0.1"/></geometry>)",
       Box{{0.4, 0.4, 0.4}},
       {1, 1, 0},
       [](double q) { return std::hypot(std::max(0.8 - q, 0.0), 0.8) - 0.1; },
       {-0.5, 0.3, 1.0}},
      {"cylinder_box_side",
       R"(<geometry><cylinder radius="0.1" length="0.4"/></geometry>)",
       Box{{0.4, 0.4, 0.4}},
       {1, 0, 0},
       [](double q) { return 1 - q - 0.3; },
       {-0.5, 0.0, 0.6}},
      {"mesh_box",
       mesh(),
       Box{{0.4, 0.4, 0.4}},
       {1, 0, 0},
       [](double q) { return 1 - q - 0.3; },
       {-0.5, 0.0, 0.6}},
      {"mesh_sphere_corner",
       mesh(),
       Sphere{0.1},
       {1, 1, 1},
       [](double q) { return std::sqrt(std::pow(std::max(0.9 - q, 0.0), 2) + 0.81 + 0.81) - 0.1; },
       {-0.5, 0.5}},
  };
}

class Conformance : public ::testing::TestWithParam<std::string> {};

TEST_P(Conformance, HandComputedDistancesOfPrimitivesAndMeshes) {
  for (const DistanceCase& c : cases()) {
    SCOPED_TRACE(c.name);
    auto robot = registry().createRobotModel("urdf", probeSource(c.probe));
    World world;
    world.obstacles.push_back(obstacle(c.obstacle, c.at));
    auto backend = registry().createCollisionBackend(GetParam(), *robot, world, {});
    for (double q : c.qs) {
      const DistanceResult r = backend->distance(Eigen::VectorXd::Constant(1, q), true);
      EXPECT_NEAR(r.distance, c.distance(q), 1e-6) << "q = " << q;
      EXPECT_NEAR((r.point_a - r.point_b).norm(), r.distance, 1e-6) << "q = " << q;
      // Gradient against central differences of the distance.
      const double fd = centralDerivative(
          [&](double x) { return backend->distance(Eigen::VectorXd::Constant(1, x)).distance; }, q, 1e-6);
      EXPECT_NEAR(r.gradient[0], fd, 1e-4) << "q = " << q;
    }
  }
}

TEST_P(Conformance, CapsuleAgainstSphereByHand) {
  auto robot =
      registry().createRobotModel("urdf", probeSource(R"(<geometry><sphere radius="0.05"/></geometry>)"));
  World world;
  // Capsule along z through (1, 0, 0): segment from z = -0.2 to 0.2, radius 0.1.
  world.obstacles.push_back(obstacle(Capsule{0.1, 0.4}, {1, 0, 0.5}));
  auto backend = registry().createCollisionBackend(GetParam(), *robot, world, {});
  for (double q : {-0.5, 0.3, 0.8}) {
    // Nearest segment point to (q, 0, 0) is (1, 0, 0.3).
    EXPECT_NEAR(backend->distance(Eigen::VectorXd::Constant(1, q)).distance, std::hypot(1 - q, 0.3) - 0.15,
                1e-6);
  }
}

TEST_P(Conformance, PenetrationDepthOfOverlappingBoxes) {
  auto robot =
      registry().createRobotModel("urdf", probeSource(R"(<geometry><box size="0.2 0.2 0.2"/></geometry>)"));
  World world;
  world.obstacles.push_back(obstacle(Box{{0.4, 0.4, 0.4}}, {1, 0, 0}));
  auto backend = registry().createCollisionBackend(GetParam(), *robot, world, {});
  const DistanceResult r = backend->distance(Eigen::VectorXd::Constant(1, 0.75), true);
  ASSERT_TRUE(r.depth_known);
  EXPECT_NEAR(r.distance, -0.05, 1e-4);
  EXPECT_TRUE(backend->inCollision(Eigen::VectorXd::Constant(1, 0.75)));
  EXPECT_FALSE(backend->inCollision(Eigen::VectorXd::Constant(1, 0.6)));
  // Moving the probe away (decreasing q) reduces the overlap.
  EXPECT_LT(r.gradient[0], 0.0);
}

TEST_P(Conformance, PenetrationIsTheDeepestOfAnyObstacle) {
  // At q = 0.75 the probe spans x [0.65, 0.85], y and z [-0.1, 0.1]. Obstacle 0 overlaps it by
  // 0.05 along x; obstacle 1 (y from 0.02) by 0.08 along y. Both boxes overlap the probe's, so
  // neither box gap bounds the depth: the shallow one found first must not end the search.
  auto robot =
      registry().createRobotModel("urdf", probeSource(R"(<geometry><box size="0.2 0.2 0.2"/></geometry>)"));
  World world;
  world.obstacles.push_back(obstacle(Box{{0.4, 0.4, 0.4}}, {1, 0, 0}));
  world.obstacles.push_back(obstacle(Box{{0.4, 0.4, 0.4}}, {0.75, 0.22, 0}));
  auto backend = registry().createCollisionBackend(GetParam(), *robot, world, {});
  const DistanceResult r = backend->distance(Eigen::VectorXd::Constant(1, 0.75));
  ASSERT_TRUE(r.depth_known);
  EXPECT_NEAR(r.distance, -0.08, 1e-4);
  EXPECT_EQ(r.body_b.index, 1);
}

TEST_P(Conformance, PenetrationOfRoundSolidsIsExactAndTheSameBitsEveryTime) {
  // FCL's libccd EPA iterated hash sets of pointers: the same query's depth moved in its
  // eighth digit with the heap's addresses. Vectors of other sizes live between the queries.
  const std::vector<std::string> probes{R"(<geometry><sphere radius="0.1"/></geometry>)",
                                        R"(<geometry><cylinder radius="0.1" length="0.3"/></geometry>)",
                                        R"(<geometry><box size="0.2 0.1 0.3"/></geometry>)"};
  World world;
  world.obstacles.push_back(obstacle(Sphere{0.2}, {1, 0, 0}));
  world.obstacles.push_back(obstacle(Cylinder{0.15, 0.5}, {0.35, 0.15, 0.1}));
  world.obstacles.push_back(obstacle(Capsule{0.05, 0.4}, {0.8, -0.12, 0}));
  for (const std::string& probe : probes) {
    auto robot = registry().createRobotModel("urdf", probeSource(probe));
    auto backend = registry().createCollisionBackend(GetParam(), *robot, world, {});
    for (double q : {0.8, 0.4}) {
      const Eigen::VectorXd at = Eigen::VectorXd::Constant(1, q);
      const DistanceResult first = backend->distance(at, true);
      ASSERT_LT(first.distance, 0.0) << probe << " q = " << q;
      std::vector<std::vector<double>> churn;
      for (int repeat = 0; repeat < 30; ++repeat) {
        churn.emplace_back(std::size_t(1 + 13 * repeat));
        const DistanceResult again = backend->distance(at, true);
        ASSERT_EQ(again.distance, first.distance) << probe << " q = " << q << " repeat " << repeat;
        ASSERT_EQ(again.gradient, first.gradient) << probe << " q = " << q;
      }
    }
  }
  // The sphere probe at q = 0.8 overlaps the ball by 0.3 - 0.2 = 0.1, exactly.
  auto robot = registry().createRobotModel("urdf", probeSource(probes[0]));
  auto backend = registry().createCollisionBackend(GetParam(), *robot, world, {});
  EXPECT_NEAR(backend->distance(Eigen::VectorXd::Constant(1, 0.8)).distance, -0.1, 1e-9);
}

TEST_P(Conformance, PaddingIsSubtractedOnce) {
  auto robot =
      registry().createRobotModel("urdf", probeSource(R"(<geometry><sphere radius="0.1"/></geometry>)"));
  World world;
  world.obstacles.push_back(obstacle(Sphere{0.2}, {1, 0, 0}));
  CollisionOptions padded;
  padded.padding = 0.05;
  auto backend = registry().createCollisionBackend(GetParam(), *robot, world, padded);
  EXPECT_NEAR(backend->distance(Eigen::VectorXd::Constant(1, 0.0)).distance, 0.7 - 0.05, 1e-6);
  EXPECT_TRUE(backend->inCollision(Eigen::VectorXd::Constant(1, 0.66)));
}

TEST_P(Conformance, DescribesTheBodiesAndHowTheBackendModelsThem) {
  auto robot = registry().createRobotModel("urdf", probeSource(mesh()));
  World world;
  world.obstacles.push_back(obstacle(Box{{0.4, 0.4, 0.4}}, {1, 0, 0}));
  world.obstacles.back().name = "crate";
  auto backend = registry().createCollisionBackend(GetParam(), *robot, world, {});
  const std::string text = backend->describe(backend->distance(Eigen::VectorXd::Constant(1, 0.9)));
  EXPECT_NE(text.find(robot->linkName(robot->linkCount() - 1) + " to obstacle 1 (crate)"), std::string::npos)
      << text;
  // Both take a mesh's convex hull by default (exact for this cube); fcl on triangles says nothing.
  EXPECT_NE(text.find("by the convex hull of the mesh"), std::string::npos) << text;
  if (GetParam() == "fcl") {
    auto triangles = registry().createCollisionBackend("fcl", *robot, world, fclOnTriangles());
    const std::string exact = triangles->describe(triangles->distance(Eigen::VectorXd::Constant(1, 0.9)));
    EXPECT_EQ(exact.find("convex hull"), std::string::npos) << exact;
  }
}

INSTANTIATE_TEST_SUITE_P(Spatial, Conformance, ::testing::Values("fcl", "bullet"));

/** Planar problems through the 3D backends: extruded distances equal the planar ones. */
class PlanarThrough3d : public ::testing::TestWithParam<std::string> {};

TEST_P(PlanarThrough3d, AgreesWithThePlanarBackendOnRandomConfigurations) {
  const Problem problem = loadProblem(VARPLAN_PROBLEMS_DIR "/planar/six_link_five_obstacles.yaml");
  auto robot = registry().createRobotModel("planar_chain", problem.robot);
  auto planar = registry().createCollisionBackend("planar_polygon", *robot, problem.world, {});
  auto spatial = registry().createCollisionBackend(GetParam(), *robot, problem.world, {});
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  int separated = 0, overlapping = 0;
  for (int s = 0; s < 300; ++s) {
    Eigen::VectorXd q(robot->dof());
    for (int j = 0; j < q.size(); ++j) q[j] = angle(rng);
    const DistanceResult a = planar->distance(q, true), b = spatial->distance(q, true);
    if (a.distance > 1e-3) {
      ++separated;
      EXPECT_NEAR(b.distance, a.distance, 1e-5 * std::max(1.0, a.distance));
      if (a.distance > 1e-2 && (a.gradient - b.gradient).norm() > 1e-6 * (1 + a.gradient.norm())) {
        // Only a different closest pair at a tie may change the gradient.
        EXPECT_NEAR(std::abs(a.distance - b.distance), 0.0, 1e-6);
      }
    } else if (a.distance < -1e-3) {
      ++overlapping;
      EXPECT_LT(b.distance, 0.0) << "an overlap the 3D backend misses";
    }
    EXPECT_EQ(planar->inCollision(q), spatial->inCollision(q));
  }
  EXPECT_GT(separated, 20);
  EXPECT_GT(overlapping, 20);
}

INSTANTIATE_TEST_SUITE_P(Spatial, PlanarThrough3d, ::testing::Values("fcl", "bullet"));

TEST(PlanarExtrusion, PrismsAreClosedAndOutwardFacing) {
  const Polygon notch{{{0, 0}, {4, 0}, {4, 4}, {2, 1}, {0, 4}}};
  const std::vector<ConvexPrism> prisms = extrudePolygon(notch, 2.0);
  ASSERT_GE(prisms.size(), 2u);  // concave: more than one convex piece
  for (const ConvexPrism& prism : prisms) {
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (const auto& v : prism.vertices) centre += v / double(prism.vertices.size());
    double volume = 0.0;
    for (const auto& t : prism.triangles) {
      const Eigen::Vector3d a = prism.vertices[t[0]], b = prism.vertices[t[1]], c = prism.vertices[t[2]];
      const Eigen::Vector3d normal = (b - a).cross(c - a);
      EXPECT_GT(normal.dot(a - centre), 0.0) << "inward-facing triangle";
      volume += a.dot(b.cross(c)) / 6.0;
    }
    EXPECT_GT(volume, 0.0);
  }
}

}  // namespace
}  // namespace varplan::test
