// The mesh cache between runs (mesh_loader.h, readMesh()): a mesh read back is bit-identical to
// assimp's, a cache file that does not parse is rewritten, and a changed mesh file or scale never
// gets another's entry.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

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

}  // namespace
}  // namespace varplan::test
