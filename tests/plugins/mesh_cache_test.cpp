// The mesh cache between runs (mesh_loader.h: readMesh(), cachedDerivedPoints(),
// cachedDerivedMesh()): a mesh read back is bit-identical to assimp's, and derived points and
// meshes to their computation's; a cache file that does not parse is rewritten; a changed mesh
// file, scale or input never gets another's entry.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <optional>

#include "mesh_loader.h"

namespace varplan::test {
namespace {

namespace fs = std::filesystem;

const fs::path kRobots = fs::path(VARPLAN_SOURCE_DIR) / "robots";

fs::path freshDirectory(const std::string& name) {
  const fs::path directory = fs::path(::testing::TempDir()) / ("mesh_cache_" + name);
  fs::remove_all(directory);
  return directory;
}

void expectSameMesh(const mesh::TriangleMesh& a, const mesh::TriangleMesh& b, const fs::path& file) {
  ASSERT_EQ(a.vertices.size(), b.vertices.size()) << file;
  ASSERT_EQ(a.triangles.size(), b.triangles.size()) << file;
  for (std::size_t i = 0; i < a.vertices.size(); ++i) ASSERT_EQ(a.vertices[i], b.vertices[i]) << file;
  for (std::size_t i = 0; i < a.triangles.size(); ++i) ASSERT_EQ(a.triangles[i], b.triangles[i]) << file;
}

std::size_t entries(const fs::path& directory) {
  std::size_t count = 0;
  for (const auto& entry : fs::directory_iterator(directory)) count += entry.path().extension() == ".mesh";
  return count;
}

TEST(MeshCache, AMeshReadBackIsAssimpsBitForBit) {
  const fs::path directory = freshDirectory("identical");
  const std::vector<fs::path> files = {kRobots / "panda/meshes/collision/link4.obj",
                                       kRobots / "panda/meshes/collision/hand.obj",
                                       kRobots / "ur5_robotiq85/meshes/ur5/collision/forearm.stl"};
  const Eigen::Vector3d scale(1.0, 1.0, 1.0);
  for (const fs::path& file : files) {
    const auto direct = mesh::readMesh(file, scale, {});
    const auto written = mesh::readMesh(file, scale, directory);
    const auto read_back = mesh::readMesh(file, scale, directory);
    expectSameMesh(*direct, *written, file);
    expectSameMesh(*direct, *read_back, file);
    EXPECT_GT(direct->triangles.size(), 100u) << file;
  }
  EXPECT_EQ(entries(directory), files.size());
  const auto scaled = mesh::readMesh(files[0], Eigen::Vector3d(2.0, 1.0, 1.0), directory);
  EXPECT_EQ(entries(directory), files.size() + 1);  // another scale, another entry
  EXPECT_EQ(scaled->vertices[0].x(), 2.0 * mesh::readMesh(files[0], scale, {})->vertices[0].x());
}

TEST(MeshCache, AFileThatDoesNotParseIsRewritten) {
  const fs::path directory = freshDirectory("corrupt");
  const fs::path file = kRobots / "panda/meshes/collision/link2.obj";
  const auto direct = mesh::readMesh(file, Eigen::Vector3d::Ones(), {});
  mesh::readMesh(file, Eigen::Vector3d::Ones(), directory);
  ASSERT_EQ(entries(directory), 1u);
  const fs::path entry = fs::directory_iterator(directory)->path();
  const auto good_size = fs::file_size(entry);
  for (const std::string& garbage : {std::string("not a mesh"), std::string(4096, '\0')}) {
    std::ofstream(entry, std::ios::binary | std::ios::trunc) << garbage;
    expectSameMesh(*direct, *mesh::readMesh(file, Eigen::Vector3d::Ones(), directory), file);
    EXPECT_EQ(fs::file_size(entry), good_size);  // rewritten whole
  }
}

TEST(MeshCache, AChangedMeshFileGetsItsOwnEntry) {
  const fs::path directory = freshDirectory("changed");
  const fs::path copy = fs::path(::testing::TempDir()) / "mesh_cache_changed.obj";
  fs::copy_file(kRobots / "panda/meshes/collision/link1.obj", copy, fs::copy_options::overwrite_existing);
  const auto first = mesh::readMesh(copy, Eigen::Vector3d::Ones(), directory);
  fs::copy_file(kRobots / "panda/meshes/collision/finger.obj", copy, fs::copy_options::overwrite_existing);
  const auto second = mesh::readMesh(copy, Eigen::Vector3d::Ones(), directory);
  expectSameMesh(*mesh::readMesh(kRobots / "panda/meshes/collision/finger.obj", Eigen::Vector3d::Ones(), {}),
                 *second, copy);
  EXPECT_NE(first->vertices.size(), second->vertices.size());
  EXPECT_EQ(entries(directory), 2u);
}

TEST(MeshCache, DerivedPointsReadBackAreComputesBitForBitAndKeyedByWhatAndInput) {
  const fs::path directory = freshDirectory("derived");
  const auto mesh = mesh::readMesh(kRobots / "panda/meshes/collision/link3.obj", Eigen::Vector3d::Ones(), {});
  int computed = 0;
  auto every_third = [&computed](const std::vector<Eigen::Vector3d>& input) {
    ++computed;
    std::vector<Eigen::Vector3d> out;
    for (std::size_t i = 0; i < input.size(); i += 3) out.push_back(input[i] / 3.0);  // not exact in binary
    return out;
  };
  const auto direct = every_third(mesh->vertices);
  for (int run = 0; run < 2; ++run)
    EXPECT_EQ(mesh::cachedDerivedPoints("thirds 1", mesh->vertices, every_third, directory), direct);
  EXPECT_EQ(computed, 2);  // once directly, once for the cache; the second run read it back
  mesh::cachedDerivedPoints("thirds 2", mesh->vertices, every_third, directory);
  std::vector<Eigen::Vector3d> moved = mesh->vertices;
  moved[0].x() += 1e-12;
  mesh::cachedDerivedPoints("thirds 1", moved, every_third, directory);
  EXPECT_EQ(computed, 4);  // another derivation, another input: computed again
  std::size_t files = 0;
  for (const auto& entry : fs::directory_iterator(directory)) files += entry.path().extension() == ".points";
  EXPECT_EQ(files, 3u);
}

TEST(MeshCache, ADerivedMeshReadBackIsComputesBitForBitAndNoneIsNotKept) {
  const fs::path directory = freshDirectory("derived_mesh");
  const auto mesh = mesh::readMesh(kRobots / "panda/meshes/collision/link5.obj", Eigen::Vector3d::Ones(), {});
  int computed = 0;
  auto sevenths = [&computed](const std::vector<Eigen::Vector3d>& input) {
    ++computed;
    mesh::TriangleMesh out;
    for (const Eigen::Vector3d& v : input) out.vertices.push_back(v / 7.0);
    for (int i = 0; i + 2 < int(input.size()); i += 3) out.triangles.push_back({i, i + 1, i + 2});
    return std::optional<mesh::TriangleMesh>(out);
  };
  const auto direct = sevenths(mesh->vertices);
  for (int run = 0; run < 2; ++run) {
    const auto cached = mesh::cachedDerivedMesh("sevenths 1", mesh->vertices, sevenths, directory);
    ASSERT_TRUE(cached.has_value());
    expectSameMesh(*direct, *cached, "link5.obj");
  }
  EXPECT_EQ(computed, 2);  // directly, then for the cache; read back the second time
  auto none = [&computed](const std::vector<Eigen::Vector3d>&) {
    ++computed;
    return std::optional<mesh::TriangleMesh>();
  };
  for (int run = 0; run < 2; ++run)
    EXPECT_FALSE(mesh::cachedDerivedMesh("none 1", mesh->vertices, none, directory).has_value());
  EXPECT_EQ(computed, 4);  // nothing to keep: asked again
}

}  // namespace
}  // namespace varplan::test
