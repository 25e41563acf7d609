// The slab hulls of a concave mesh (plugins/mesh_slabs): every point of the UR5 forearm's surface (its
// vertices and 20,000 random points of its triangles) lies in one of its slabs' hulls, which together enclose
// less than the mesh's single hull and no less than the mesh; the Panda's nearly convex links stay one hull;
// and the UR5 configuration a MotionBenchMaker problem starts from, where the single hulls of forearm and
// wrist_2 overlapped by 8 mm, is free for bullet's and fcl's hull models as for fcl on the true triangles,
// neither's distance above the truth. The packed form the cache keeps the pieces in unpacks to them and
// refuses an entry whose counts or indices do not describe pieces.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <random>

#include "convex_hull.h"
#include "mesh_loader.h"
#include "mesh_slabs.h"
#include "slab_cache.h"
#include "support/installed_plugins.h"
#include "support/mbm_scene.h"

namespace varplan::test {
namespace {

using mesh::planSlabs;
using mesh::slabPoints;

/** The hull's volume and area by qhull, as fcl builds its hulls. */
mesh::HullMeasure qhullMeasure(const std::vector<Eigen::Vector3d>& points) {
  mesh::HullMeasure measure;
  const auto hull = fcl_backend::convexHull(points);
  if (!hull) return measure;
  for (const auto& t : hull->triangles) {
    const Eigen::Vector3d &a = hull->vertices[std::size_t(t[0])], &b = hull->vertices[std::size_t(t[1])],
                          &c = hull->vertices[std::size_t(t[2])];
    measure.volume += a.dot(b.cross(c)) / 6.0;
    measure.area += 0.5 * (b - a).cross(c - a).norm();
  }
  return measure;
}

const std::filesystem::path kRobots = std::filesystem::path(VARPLAN_SOURCE_DIR) / "robots";

/** The largest height of `p` above the face planes of the points' hull (qhull's, outward
 *  triangles, as fcl's hulls are built): <= 0 inside. */
double heightAboveHull(const fcl_backend::ConvexHull& hull, const Eigen::Vector3d& p) {
  double worst = -INFINITY;
  for (const auto& t : hull.triangles) {
    const Eigen::Vector3d a = hull.vertices[std::size_t(t[0])];
    const Eigen::Vector3d n =
        (hull.vertices[std::size_t(t[1])] - a).cross(hull.vertices[std::size_t(t[2])] - a).normalized();
    worst = std::max(worst, n.dot(p - a));
  }
  return worst;
}

std::vector<Eigen::Vector3d> surfaceSamples(const mesh::TriangleMesh& mesh, int count) {
  std::vector<Eigen::Vector3d> samples = mesh.vertices;
  std::mt19937 rng(7);
  std::uniform_int_distribution<std::size_t> pick(0, mesh.triangles.size() - 1);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < count; ++i) {
    const auto& t = mesh.triangles[pick(rng)];
    double u = unit(rng), v = unit(rng);
    if (u + v > 1.0) u = 1.0 - u, v = 1.0 - v;
    samples.push_back(mesh.vertices[std::size_t(t[0])] +
                      u * (mesh.vertices[std::size_t(t[1])] - mesh.vertices[std::size_t(t[0])]) +
                      v * (mesh.vertices[std::size_t(t[2])] - mesh.vertices[std::size_t(t[0])]));
  }
  return samples;
}

TEST(MeshSlabs, TheUr5ForearmsSlabHullsHoldItsSurfaceAndEncloseLessThanItsHull) {
  const auto forearm = mesh::loadMesh(kRobots / "ur5_robotiq85/meshes/ur5/collision/forearm.stl");
  const mesh::SlabPlan plan = planSlabs(*forearm, qhullMeasure(forearm->vertices), qhullMeasure);
  EXPECT_GE(plan.slabs, 2);
  const auto slabs = slabPoints(*forearm, plan.axis, plan.slabs);
  double sliced = 0.0;
  for (const auto& points : slabs) sliced += qhullMeasure(points).volume;
  const double enclosed = mesh::enclosedVolume(*forearm);
  const mesh::HullMeasure whole = qhullMeasure(forearm->vertices);
  EXPECT_GT(enclosed, 0.0);
  EXPECT_LT(sliced, whole.volume - mesh::kSlabDepth * whole.area);
  EXPECT_GE(sliced, enclosed * (1.0 - 1e-9));
  std::vector<fcl_backend::ConvexHull> hulls;
  for (const auto& points : slabs) {
    if (auto hull = fcl_backend::convexHull(points)) hulls.push_back(*hull);
  }
  int outside = 0;
  for (const Eigen::Vector3d& p : surfaceSamples(*forearm, 20000)) {
    double least = INFINITY;
    for (const auto& hull : hulls) least = std::min(least, heightAboveHull(hull, p));
    outside += least > 1e-12;
  }
  EXPECT_EQ(outside, 0);
}

TEST(MeshSlabs, ThePandasLinksStayOneHull) {
  for (const auto& entry : std::filesystem::directory_iterator(kRobots / "panda/meshes/collision")) {
    if (entry.path().extension() != ".obj") continue;
    const auto mesh = mesh::loadMesh(entry.path());
    EXPECT_EQ(planSlabs(*mesh, qhullMeasure(mesh->vertices), qhullMeasure).slabs, 1) << entry.path();
  }
}

TEST(MeshSlabs, TheUr5StartOfTableUnderPick0028IsFreeAsOnTheTrueTriangles) {
  const PluginRegistry& registry = installedPlugins();
  MbmScene scene = loadMbmScene(registry, "ur5", "table_under_pick_ur5", "0001");
  // MotionBenchMaker's table_under_pick_ur5 0028 (not staged) starts here: wrist_2 folded
  // against the forearm, 8 mm inside their single hulls.
  Eigen::VectorXd q(6);
  q << -2.1828321775088719, -2.7697895130891088, -1.6111401328659261, 1.2423884763920059, 1.2267886408137929,
      -0.00021876252250329779;
  const auto exact = registry.createCollisionBackend("fcl", *scene.robot, scene.world, fclOnTriangles());
  const DistanceResult truth = exact->distance(q);
  for (const char* name : {"bullet", "fcl"}) {  // both hull models
    const auto hulls = registry.createCollisionBackend(name, *scene.robot, scene.world, {});
    const DistanceResult modelled = hulls->distance(q);
    EXPECT_GT(modelled.distance, 0.0) << name << ": " << hulls->describe(modelled);
    EXPECT_LE(modelled.distance, truth.distance + 1e-6) << name << ": " << exact->describe(truth);
  }
}

std::vector<mesh::TriangleMesh> twoPieces() {
  const mesh::TriangleMesh tetrahedron{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}},
                                       {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}}};
  const mesh::TriangleMesh points{{{2, 0, 0}, {3, 0, 0}, {2, 1, 0}}, {}};  // a piece without triangles
  return {tetrahedron, points};
}

TEST(SlabCache, PackedPiecesUnpackToThemselves) {
  const auto pieces = twoPieces();
  const auto unpacked = mesh::unpackedPieces(mesh::packedPieces(pieces));
  ASSERT_TRUE(unpacked);
  ASSERT_EQ(unpacked->size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ((*unpacked)[i].vertices, pieces[i].vertices);
    EXPECT_EQ((*unpacked)[i].triangles, pieces[i].triangles);
  }
}

TEST(SlabCache, AnEntryThatDoesNotDescribePiecesIsRefused) {
  const mesh::TriangleMesh good = mesh::packedPieces(twoPieces());
  const auto refused = [](mesh::TriangleMesh packed) { return !mesh::unpackedPieces(packed).has_value(); };
  EXPECT_TRUE(refused({}));
  auto changed = good;
  changed.vertices[0].x() = 0.0;  // no piece
  EXPECT_TRUE(refused(changed));
  changed = good, changed.vertices[0].x() = 1.5;  // not a count
  EXPECT_TRUE(refused(changed));
  changed = good, changed.vertices[0].x() = 40.0;  // more pieces than vertices
  EXPECT_TRUE(refused(changed));
  changed = good, changed.vertices[1].x() = 5.0;  // the first piece runs into the second
  EXPECT_TRUE(refused(changed));
  changed = good, changed.vertices[2].y() = 1.0;  // a triangle the list does not hold
  EXPECT_TRUE(refused(changed));
  changed = good, changed.triangles[0][1] = 7;  // a triangle into the second piece
  EXPECT_TRUE(refused(changed));
  changed = good, changed.vertices.emplace_back(0, 0, 0);  // a vertex no piece uses
  EXPECT_TRUE(refused(changed));
}

TEST(SlabCache, PiecesAreKeptBetweenRunsWithAndWithoutTriangles) {
  const auto directory = std::filesystem::temp_directory_path() / "varplan_slab_cache_test";
  std::filesystem::remove_all(directory);
  const mesh::TriangleMesh mesh = twoPieces()[0];
  for (const bool with_triangles : {true, false}) {
    int computed = 0;
    const auto compute = [&] {
      ++computed;
      auto pieces = twoPieces();
      if (!with_triangles) pieces[0].triangles.clear();
      return pieces;
    };
    const auto first = mesh::cachedPieces("test " + std::to_string(with_triangles), mesh, with_triangles,
                                          compute, directory);
    const auto second = mesh::cachedPieces("test " + std::to_string(with_triangles), mesh, with_triangles,
                                           compute, directory);
    EXPECT_EQ(computed, 1) << with_triangles;
    ASSERT_EQ(second.size(), first.size());
    EXPECT_EQ(second[0].vertices, first[0].vertices);
    EXPECT_EQ(second[0].triangles, first[0].triangles);
  }
  std::filesystem::remove_all(directory);
}

}  // namespace
}  // namespace varplan::test
