// The spheres backend: its covers contain their solids (vertices, dense surface samples and, for
// primitives, volume samples inside the union) and reach no farther beyond them than stated; its
// distances bracket FCL's exact ones on the Panda and the UR5 in MotionBenchMaker scenes; its
// point distances to primitives match hand-computed values; the cache changes nothing.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <random>

#include "mesh_loader.h"
#include "obstacle_shape.h"
#include "sphere_cache.h"
#include "sphere_cover.h"
#include "sphere_file.h"
#include "spheres_backend.h"
#include "support/installed_plugins.h"
#include "support/mbm_scene.h"
#include "support/spatial_fixtures.h"
#include "triangle_geometry.h"
#include "varplan/plugin/errors.h"

namespace varplan::test {
namespace {
using spheres::SphereCover;

constexpr std::size_t kMaxVoxels = std::size_t(1) << 23;

bool insideUnion(const SphereCover& cover, const Eigen::Vector3d& p) {
  for (const Eigen::Vector4d& s : cover.spheres) {
    if ((p - s.head<3>()).norm() <= s[3]) return true;
  }
  return false;
}

/** A uniformly random point of a triangle. */
Eigen::Vector3d onTriangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                           std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  double s = u(rng), t = u(rng);
  if (s + t > 1.0) {
    s = 1.0 - s;
    t = 1.0 - t;
  }
  return a + s * (b - a) + t * (c - a);
}

/** Points of every sphere's surface not inside another sphere lie on the union's boundary, which
 *  is outside the solid (the union contains it): their distance to the surface is their distance
 *  to the solid, at most the stated overestimate. Returns the largest found. */
double largestReachBeyond(const SphereCover& cover, const spheres::TriangleTree& surface) {
  std::mt19937 rng(7);
  std::normal_distribution<double> n(0.0, 1.0);
  double largest = 0.0;
  for (std::size_t i = 0; i < cover.spheres.size(); ++i) {
    for (int k = 0; k < 64; ++k) {
      const Eigen::Vector3d p = cover.spheres[i].head<3>() +
                                cover.spheres[i][3] * Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
      bool inner = false;
      for (std::size_t j = 0; j < cover.spheres.size() && !inner; ++j)
        inner = j != i && (p - cover.spheres[j].head<3>()).norm() < cover.spheres[j][3];
      if (!inner) largest = std::max(largest, surface.nearest(p).distance);
    }
  }
  return largest;
}

/** A sphere file's spheres of a link (link frame), in the frame of the link's body. */
std::vector<Eigen::Vector4d> givenSpheres(const std::map<std::string, spheres::FileSpheres>* file,
                                          const std::string& link, const Body& body) {
  std::vector<Eigen::Vector4d> given;
  if (file == nullptr || file->count(link) == 0) return given;
  for (const Eigen::Vector4d& s : file->at(link).spheres) {
    const Eigen::Vector3d c = body.pose.inverse() * Eigen::Vector3d(s.head<3>());
    given.emplace_back(c.x(), c.y(), c.z(), s[3]);
  }
  return given;
}

/** Every link mesh of a robot: the cover (completing the sphere file's spheres, if given) holds
 *  each vertex and 4,000 area-weighted surface samples, and reaches no farther than it states;
 *  a generated cover at most max_overestimate, a completed one starts with the file's spheres. */
void expectMeshCoversContainTheirMeshes(
    const std::string& robot_name, const std::map<std::string, spheres::FileSpheres>* sphere_file = nullptr) {
  const MbmScene scene = loadMbmScene(installedPlugins(), robot_name, "table_pick_" + robot_name, "0001");
  constexpr double kMaxOverestimate = 0.01;
  std::mt19937 rng(11);
  int meshes = 0;
  std::size_t total = 0;
  for (int link = 0; link < scene.robot->linkCount(); ++link) {
    for (const Body& body : scene.robot->linkBodies(link)) {
      const auto* file = std::get_if<Mesh>(&body.shape);
      if (file == nullptr) continue;
      const auto mesh = mesh::loadMesh(file->file, file->scale);
      const std::vector<Eigen::Vector4d> given = givenSpheres(sphere_file, scene.robot->linkName(link), body);
      const SphereCover cover =
          spheres::coverSurface(mesh->vertices, mesh->triangles, kMaxOverestimate, kMaxVoxels, given);
      ++meshes;
      total += cover.spheres.size();
      ASSERT_GE(cover.spheres.size(), given.size());
      for (std::size_t i = 0; i < given.size(); ++i) EXPECT_EQ(cover.spheres[i], given[i]) << file->file;
      if (given.empty()) {
        EXPECT_LE(cover.overestimate, kMaxOverestimate * (1 + 1e-9)) << file->file;
      }
      for (const Eigen::Vector3d& v : mesh->vertices)
        ASSERT_TRUE(insideUnion(cover, v)) << file->file << " " << v.transpose();
      std::vector<double> areas;
      for (const auto& t : mesh->triangles) {
        areas.push_back((mesh->vertices[std::size_t(t[1])] - mesh->vertices[std::size_t(t[0])])
                            .cross(mesh->vertices[std::size_t(t[2])] - mesh->vertices[std::size_t(t[0])])
                            .norm());
      }
      std::discrete_distribution<std::size_t> pick(areas.begin(), areas.end());
      for (int k = 0; k < 4000; ++k) {
        const auto& t = mesh->triangles[pick(rng)];
        const Eigen::Vector3d p =
            onTriangle(mesh->vertices[std::size_t(t[0])], mesh->vertices[std::size_t(t[1])],
                       mesh->vertices[std::size_t(t[2])], rng);
        ASSERT_TRUE(insideUnion(cover, p)) << file->file << " " << p.transpose();
      }
      const double reach = largestReachBeyond(cover, spheres::TriangleTree(mesh->vertices, mesh->triangles));
      EXPECT_LE(reach, cover.overestimate + 1e-9) << file->file;
      std::cout << robot_name << " " << scene.robot->linkName(link) << ": " << cover.spheres.size()
                << " spheres (" << given.size() << " given), stated overestimate " << cover.overestimate
                << ", largest found " << reach << "\n";
    }
  }
  EXPECT_GT(meshes, 5);
  std::cout << robot_name << ": " << total << " spheres over " << meshes << " meshes\n";
}

TEST(SphereCover, ContainsEveryPandaMeshAndReachesNoFartherThanStated) {
  expectMeshCoversContainTheirMeshes("panda");
}

TEST(SphereCover, ContainsEveryUr5MeshAndReachesNoFartherThanStated) {
  expectMeshCoversContainTheirMeshes("ur5");
}

TEST(SphereCover, CompletesVampsSpherizedPandaUntilItContainsEveryMesh) {
  const auto file = spheres::readSphereFile(VARPLAN_SOURCE_DIR "/robots/panda/panda_spherized.urdf");
  std::size_t given = 0;
  for (const auto& [link, spheres] : file) given += spheres.spheres.size();
  EXPECT_EQ(given, 59u);  // VAMP's decomposition (robots/panda/SOURCE.txt)
  expectMeshCoversContainTheirMeshes("panda", &file);
}

/** The solid box of half sizes `half` about the origin, as twelve triangles. */
std::pair<std::vector<Eigen::Vector3d>, std::vector<std::array<int, 3>>> boxTriangles(
    const Eigen::Vector3d& half) {
  std::vector<Eigen::Vector3d> corners;
  for (int i = 0; i < 8; ++i)
    corners.emplace_back((i & 1 ? 1 : -1) * half.x(), (i & 2 ? 1 : -1) * half.y(),
                         (i & 4 ? 1 : -1) * half.z());
  return {corners,
          {{0, 1, 3},
           {0, 3, 2},
           {4, 5, 7},
           {4, 7, 6},
           {0, 1, 5},
           {0, 5, 4},
           {2, 3, 7},
           {2, 7, 6},
           {0, 2, 6},
           {0, 6, 4},
           {1, 3, 7},
           {1, 7, 5}}};
}

TEST(SphereCover, KeepsGivenSpheresAndFillsInWhatTheyLeaveOut) {
  const Eigen::Vector3d half(0.2, 0.05, 0.1);
  const auto [corners, faces] = boxTriangles(half);
  // One sphere over the left half of the box, reaching 0.07 beyond its sides in y.
  const std::vector<Eigen::Vector4d> given = {{-0.1, 0.0, 0.0, 0.12}};
  const SphereCover cover = spheres::coverSurface(corners, faces, 0.01, kMaxVoxels, given);
  ASSERT_GT(cover.spheres.size(), 1u);
  EXPECT_EQ(cover.spheres.front(), given.front());
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < 20000; ++k) {
    const Eigen::Vector3d in_box = half.cwiseProduct(Eigen::Vector3d(u(rng), u(rng), u(rng)));
    ASSERT_TRUE(insideUnion(cover, in_box)) << in_box.transpose();
  }
  for (const Eigen::Vector3d& c : corners) EXPECT_TRUE(insideUnion(cover, c));
  const double reach = largestReachBeyond(cover, spheres::TriangleTree(corners, faces));
  EXPECT_GE(reach, 0.06);                       // the given sphere's overhang (0.07) is found ...
  EXPECT_LE(reach, cover.overestimate + 1e-9);  // ... and stated
}

TEST(SphereCover, AddsNothingToGivenSpheresThatContainTheSolid) {
  const Eigen::Vector3d half(0.2, 0.05, 0.1);
  const auto [corners, faces] = boxTriangles(half);
  const std::vector<Eigen::Vector4d> given = {{0.0, 0.0, 0.0, half.norm() + 0.01}};
  const SphereCover cover = spheres::coverSurface(corners, faces, 0.02, kMaxVoxels, given);
  ASSERT_EQ(cover.spheres.size(), 1u);
  EXPECT_GE(cover.overestimate, half.norm() + 0.01 - half.y());  // the sphere's top lies that far off
}

TEST(SphereCover, ContainsTheVolumeOfABoxAndOfACapsule) {
  const Eigen::Vector3d half(0.2, 0.05, 0.1);
  std::vector<Eigen::Vector3d> corners;
  for (int i = 0; i < 8; ++i)
    corners.emplace_back((i & 1 ? 1 : -1) * half.x(), (i & 2 ? 1 : -1) * half.y(),
                         (i & 4 ? 1 : -1) * half.z());
  const std::vector<std::array<int, 3>> faces = {{0, 1, 3}, {0, 3, 2}, {4, 5, 7}, {4, 7, 6},
                                                 {0, 1, 5}, {0, 5, 4}, {2, 3, 7}, {2, 7, 6},
                                                 {0, 2, 6}, {0, 6, 4}, {1, 3, 7}, {1, 7, 5}};
  const SphereCover box = spheres::coverSurface(corners, faces, 0.01, kMaxVoxels);
  const SphereCover capsule = spheres::coverCapsule(0.05, 0.3, 0.005);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < 20000; ++k) {
    const Eigen::Vector3d in_box = half.cwiseProduct(Eigen::Vector3d(u(rng), u(rng), u(rng)));
    ASSERT_TRUE(insideUnion(box, in_box)) << in_box.transpose();
    const Eigen::Vector3d p(0.05 * u(rng), 0.05 * u(rng), 0.2 * u(rng));
    const bool in_capsule =
        Eigen::Vector3d(p.x(), p.y(), p.z() - std::clamp(p.z(), -0.15, 0.15)).norm() <= 0.05;
    if (in_capsule) {
      ASSERT_TRUE(insideUnion(capsule, p)) << p.transpose();
    }
  }
  // The box's corners are its farthest points from any inner ball: a sphere must reach them.
  for (const Eigen::Vector3d& c : corners) EXPECT_TRUE(insideUnion(box, c));
  EXPECT_LE(box.overestimate, 0.01 * (1 + 1e-9));
  EXPECT_EQ(capsule.overestimate, 0.005);
}

TEST(SpheresPointDistance, MatchesHandComputedValues) {
  using spheres::pointDistance;
  const spheres::ObstacleSolid box = Box{{2.0, 4.0, 6.0}};               // half sizes 1, 2, 3
  EXPECT_DOUBLE_EQ(pointDistance(box, {4.0, 6.0, 3.0}).distance, 5.0);   // 3-4-5 from the edge (1, 2, z)
  EXPECT_DOUBLE_EQ(pointDistance(box, {0.5, 0.0, 0.0}).distance, -0.5);  // nearest face x = 1
  EXPECT_TRUE(pointDistance(box, {0.5, 0.0, 0.0}).normal.isApprox(Eigen::Vector3d::UnitX()));
  const spheres::ObstacleSolid cylinder = Cylinder{1.0, 2.0};
  EXPECT_DOUBLE_EQ(pointDistance(cylinder, {4.0, 0.0, 5.0}).distance, 5.0);  // from the rim (1, 0, 1)
  EXPECT_DOUBLE_EQ(pointDistance(cylinder, {0.0, 0.2, 0.0}).distance, -0.8);
  EXPECT_DOUBLE_EQ(pointDistance(cylinder, {0.0, 0.0, 0.9}).distance, -0.1);
  const spheres::ObstacleSolid capsule = Capsule{0.5, 2.0};
  EXPECT_DOUBLE_EQ(pointDistance(capsule, {0.0, 0.0, 3.0}).distance, 1.5);
  EXPECT_DOUBLE_EQ(pointDistance(capsule, {0.2, 0.0, 0.3}).distance, -0.3);
  ConvexPrism cube;
  for (int i = 0; i < 8; ++i) cube.vertices.emplace_back(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1);
  cube.triangles = {{0, 1, 3}, {0, 3, 2}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
                    {2, 3, 7}, {2, 7, 6}, {0, 2, 6}, {0, 6, 4}, {1, 3, 7}, {1, 7, 5}};
  const spheres::ObstacleSolid polytope = spheres::makePolytope(cube);
  EXPECT_NEAR(pointDistance(polytope, {3.0, 3.0, 0.0}).distance, std::sqrt(8.0), 1e-12);
  EXPECT_NEAR(pointDistance(polytope, {0.0, 0.0, 0.25}).distance, -0.75, 1e-12);
}

TEST(SphereCache, GivesBitIdenticalCoversAndRebuildsAFileThatDoesNotParse) {
  const auto directory =
      std::filesystem::temp_directory_path() / ("varplan_sphere_cache_" + std::to_string(::getpid()));
  std::filesystem::remove_all(directory);
  const std::vector<Eigen::Vector3d> v = {{0, 0, 0}, {0.1, 0, 0}, {0, 0.1, 0}, {0, 0, 0.1}};
  const std::vector<std::array<int, 3>> t = {{0, 1, 2}, {0, 1, 3}, {0, 2, 3}, {1, 2, 3}};
  const SphereCover direct = spheres::coverSurface(v, t, 0.01, kMaxVoxels);
  const SphereCover written = spheres::cachedSurfaceCover(v, t, 0.01, kMaxVoxels, directory);
  ASSERT_EQ(std::distance(std::filesystem::directory_iterator(directory), {}), 1);
  const std::filesystem::path file = std::filesystem::directory_iterator(directory)->path();
  const SphereCover read = spheres::cachedSurfaceCover(v, t, 0.01, kMaxVoxels, directory);
  std::ofstream(file) << "varplan-spheres-1 garbage";
  const SphereCover rebuilt = spheres::cachedSurfaceCover(v, t, 0.01, kMaxVoxels, directory);
  for (const SphereCover* c : {&written, &read, &rebuilt}) {
    ASSERT_EQ(c->spheres.size(), direct.spheres.size());
    for (std::size_t i = 0; i < direct.spheres.size(); ++i) EXPECT_EQ(c->spheres[i], direct.spheres[i]);
    EXPECT_EQ(c->overestimate, direct.overestimate);
  }
  std::filesystem::remove_all(directory);
}

/** What a comparison with fcl's exact distances found. */
struct Bracket {
  int separated = 0, colliding = 0;
  double largest_shortfall = 0.0;
};

/** `per_scene` random configurations within the joint limits in each of the 7 MotionBenchMaker
 *  scene kinds of a robot: the spheres contain the links, so their distance never exceeds FCL's
 *  (exact triangles), never misses a collision, and falls short by at most the covers'
 *  overestimate (twice it for a pair of links). */
void expectBracketsFcl(const std::string& robot_name, const CollisionOptions& options, int per_scene,
                       std::mt19937& rng, Bracket& found) {
  constexpr double kTolerance = 1e-9;
  for (const char* kind : {"bookshelf_small", "bookshelf_tall", "bookshelf_thin", "box", "cage", "table_pick",
                           "table_under_pick"}) {
    const MbmScene scene =
        loadMbmScene(installedPlugins(), robot_name, std::string(kind) + "_" + robot_name, "0001");
    const RobotModel& robot = *scene.robot;
    const auto fcl = installedPlugins().createCollisionBackend("fcl", robot, scene.world, fclOnTriangles());
    const spheres::SpheresBackend spheres(robot, scene.world, options);
    const double bound = 2.0 * spheres.largestOverestimate();
    // What the path checker widens the sweep bounds by: the covers reach beyond the links.
    ASSERT_EQ(static_cast<const CollisionBackend&>(spheres).robotModelReach(), spheres.largestOverestimate());
    ASSERT_GT(spheres.largestOverestimate(), 0.0);
    for (int k = 0; k < per_scene; ++k) {
      Eigen::VectorXd q(robot.dof());
      for (int j = 0; j < q.size(); ++j)
        q[j] =
            std::uniform_real_distribution<double>(robot.jointLimit(j).lower, robot.jointLimit(j).upper)(rng);
      const double exact = fcl->distance(q).distance, covered = spheres.distance(q).distance;
      if (fcl->inCollision(q)) {
        ++found.colliding;
        ASSERT_TRUE(spheres.inCollision(q)) << kind << " q " << q.transpose();
        continue;
      }
      ++found.separated;
      ASSERT_LE(covered, exact + kTolerance) << kind << " q " << q.transpose();
      ASSERT_GE(covered, exact - bound - kTolerance) << kind << " q " << q.transpose();
      found.largest_shortfall = std::max(found.largest_shortfall, exact - covered);
    }
  }
}

/** 10,010 configurations, the Panda's and the UR5's generated covers. */
TEST(SpheresDistanceProperty, BracketsFclsExactDistancesOnThePandaAndTheUr5) {
  std::mt19937 rng(20261217);
  Bracket found;
  for (const std::string robot_name : {"panda", "ur5"}) {
    expectBracketsFcl(robot_name, {}, 715, rng, found);
    if (HasFatalFailure()) return;
  }
  std::cout << "fcl vs spheres: " << found.separated << " separated, " << found.colliding
            << " colliding; the spheres' largest shortfall " << found.largest_shortfall << " m\n";
  EXPECT_GT(found.separated, 1000);
  EXPECT_GT(found.colliding, 1000);
}

/** A 3 m slab at the derived budget (1 % of the robot's reach, about 2 cm) needs a grid of
 *  about 10^8 voxels, over the cap: the derived budget grows until the grid fits, the cover
 *  still contains the slab, and the overestimate it states is what distances fall short by.
 *  A budget the problem gives is refused instead, naming the setting. */
TEST(SpheresBackend, ADerivedBudgetGrowsForASolidTooLargeForTheGridAGivenOneIsRefused) {
  const auto robot = installedPlugins().createRobotModel(
      "urdf", probeSource(R"(<geometry><box size="3 3 0.5"/></geometry>)"));
  World world;
  world.obstacles.push_back(obstacle(Sphere{0.1}, {1.0, 1.0, 0.25 + 0.5 + 0.1}));  // 0.5 above the top
  CollisionOptions derived;
  derived.parameters = ParameterSet({ParameterSpec{"cache", false, ""}}, "collision_backend.spheres");
  const spheres::SpheresBackend backend(*robot, world, derived);
  const double overestimate = backend.largestOverestimate();
  EXPECT_GT(overestimate, 0.01 * 2.0);  // grew past 1 % of the slab's reach
  EXPECT_LT(overestimate, 0.5);
  const double distance = backend.distance(Eigen::VectorXd::Zero(1)).distance;
  EXPECT_LE(distance, 0.5 + 1e-9);
  EXPECT_GE(distance, 0.5 - overestimate - 1e-9);
  EXPECT_FALSE(backend.inCollision(Eigen::VectorXd::Zero(1)));
  std::cout << "a 3 m slab: "
            << backend.approximationOf(BodyRef{BodyRef::Kind::RobotLink, 1, 0}, Box{{3, 3, 0.5}}) << "\n";

  CollisionOptions given;
  given.parameters =
      ParameterSet({ParameterSpec{"max_overestimate", 0.0, ""}, ParameterSpec{"cache", false, ""}},
                   "collision_backend.spheres");
  given.parameters.set("max_overestimate", 0.02, "problem.yaml:7");
  try {
    const spheres::SpheresBackend refused(*robot, world, given);
    FAIL() << "a given budget too fine for the grid was accepted";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("raise max_overestimate"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("problem.yaml:7"), std::string::npos) << error.what();
  }
}

/** 1,001 configurations, the Panda's links modelled by VAMP's spheres completed where they
 *  leave a mesh uncovered (collision_backend.spheres.sphere_file). */
TEST(SpheresDistanceProperty, ASphereFileModelBracketsFclsExactDistancesOnThePanda) {
  std::mt19937 rng(20261218);
  CollisionOptions options;
  options.parameters =
      ParameterSet({ParameterSpec{"sphere_file", std::string(), ""}}, "collision_backend.spheres");
  options.parameters.set("sphere_file", std::string(VARPLAN_SOURCE_DIR "/robots/panda/panda_spherized.urdf"),
                         "test");
  Bracket found;
  expectBracketsFcl("panda", options, 143, rng, found);
  if (HasFatalFailure()) return;
  std::cout << "fcl vs spheres with the sphere file: " << found.separated << " separated, " << found.colliding
            << " colliding; the spheres' largest shortfall " << found.largest_shortfall << " m\n";
  EXPECT_GT(found.separated, 100);
  EXPECT_GT(found.colliding, 100);
}

}  // namespace
}  // namespace varplan::test
