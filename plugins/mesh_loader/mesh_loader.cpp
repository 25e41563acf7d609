#include "mesh_loader.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/version.h>

#include <assimp/Importer.hpp>
#include <cstdlib>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <tuple>
#include <utility>

#include "cache_file.h"
#include "mesh_cache.h"
#include "varplan/kit/loading/input_file.h"
#include "varplan/plugin/errors.h"

namespace varplan::mesh {
namespace {

// Far above any robot's collision mesh (the bundled robots' largest is 2.2 MB, 44,000 triangles),
// and small enough that reading one stays within a few hundred MB.
constexpr std::uintmax_t kMaxMeshFileBytes = std::uintmax_t{128} << 20;
constexpr std::size_t kMaxMeshVertices = 4'000'000;
constexpr std::size_t kMaxMeshTriangles = 4'000'000;

/** Refuses a mesh that grows past the limits: a scene graph can instance one mesh many times. */
void requireWithinLimits(const TriangleMesh& mesh, std::size_t more_vertices, std::size_t more_triangles) {
  if (mesh.vertices.size() + more_vertices > kMaxMeshVertices ||
      mesh.triangles.size() + more_triangles > kMaxMeshTriangles) {
    throw InputError("", "the mesh has more than " + std::to_string(kMaxMeshVertices) + " vertices or " +
                             std::to_string(kMaxMeshTriangles) + " triangles");
  }
}

void collect(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent,
             const Eigen::Vector3d& scale, TriangleMesh& out) {
  const aiMatrix4x4 transform = parent * node.mTransformation;
  for (unsigned m = 0; m < node.mNumMeshes; ++m) {
    if (node.mMeshes[m] >= scene.mNumMeshes)
      throw InputError("", "a node names a mesh the file does not hold");
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[m]];
    requireWithinLimits(out, mesh.mNumVertices, mesh.mNumFaces);
    const int offset = static_cast<int>(out.vertices.size());
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D p = transform * mesh.mVertices[v];
      out.vertices.emplace_back(scale.x() * p.x, scale.y() * p.y, scale.z() * p.z);
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines carry no surface
      for (unsigned i = 0; i < 3; ++i) {
        if (face.mIndices[i] >= mesh.mNumVertices)
          throw InputError("", "a face names a vertex the mesh lacks");
      }
      out.triangles.push_back(
          {offset + int(face.mIndices[0]), offset + int(face.mIndices[1]), offset + int(face.mIndices[2])});
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c) collect(scene, *node.mChildren[c], transform, scale, out);
}

/** Refuses what assimp should never be asked to read (InputError, exit 2, for every fault of
 *  the file, wherever the mesh is referenced: URDF or world). */
void requireReadable(const std::filesystem::path& file, const Eigen::Vector3d& scale) {
  std::error_code error;  // the overload that cannot throw (a name too long, say)
  if (!std::filesystem::exists(file, error)) throw InputError("", "mesh file not found: " + file.string());
  varplan::detail::requireRegularFile(file, kMaxMeshFileBytes, "mesh file");  // no directory, FIFO or device
  if (!scale.allFinite() || (scale.array() == 0.0).any())
    throw InputError(file.string(), "the mesh scale must be finite and non-zero");
}

std::shared_ptr<TriangleMesh> readWithAssimp(const std::filesystem::path& file,
                                             const Eigen::Vector3d& scale) {
  Assimp::Importer importer;
  const aiScene* scene =
      importer.ReadFile(file.string(), aiProcess_Triangulate | aiProcess_JoinIdenticalVertices);
  if (scene == nullptr || scene->mRootNode == nullptr) {
    throw InputError(file.string(), std::string("cannot read the mesh: ") + importer.GetErrorString());
  }
  auto mesh = std::make_shared<TriangleMesh>();
  try {
    collect(*scene, *scene->mRootNode, aiMatrix4x4(), scale, *mesh);
  } catch (const InputError& error) {
    throw InputError(file.string(), error.message());
  }
  if (mesh->triangles.empty()) throw InputError(file.string(), "the mesh has no triangles");
  for (const Eigen::Vector3d& v : mesh->vertices) {
    if (!v.allFinite()) throw InputError(file.string(), "the mesh has a vertex that is not a finite number");
  }
  return mesh;
}

/** The file's bytes, or empty when it cannot be read (assimp then says why). */
std::string bytesOf(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return in ? bytes.str() : std::string();
}

std::uint64_t assimpVersion() {
  return (std::uint64_t(aiGetVersionMajor()) << 40) | (std::uint64_t(aiGetVersionMinor()) << 20) |
         std::uint64_t(aiGetVersionRevision());
}

}  // namespace

std::shared_ptr<const TriangleMesh> loadMesh(const std::filesystem::path& file,
                                             const Eigen::Vector3d& scale) {
  using Key = std::tuple<std::string, double, double, double>;
  static std::mutex mutex;
  static std::map<Key, std::shared_ptr<const TriangleMesh>> cache;
  const Key key{std::filesystem::absolute(file).lexically_normal().string(), scale.x(), scale.y(), scale.z()};
  std::lock_guard lock(mutex);
  auto found = cache.find(key);
  if (found != cache.end()) return found->second;
  auto mesh = readMesh(file, scale, meshCacheDirectory());
  cache.emplace(key, mesh);
  return mesh;
}

std::filesystem::path meshCacheDirectory() {
  const std::filesystem::path root = varplanCacheRoot();
  return root.empty() ? root : root / "meshes";
}

std::shared_ptr<const TriangleMesh> readMesh(const std::filesystem::path& file, const Eigen::Vector3d& scale,
                                             const std::filesystem::path& directory) {
  requireReadable(file, scale);
  const std::string bytes = directory.empty() ? std::string() : bytesOf(file);
  if (bytes.empty()) return readWithAssimp(file, scale);
  const detail::MeshKey key = detail::meshKey(bytes, scale, assimpVersion());
  const std::filesystem::path cached = directory / (key.name + ".mesh");
  if (auto mesh = detail::readCachedMesh(cached, key.check, kMaxMeshVertices, kMaxMeshTriangles)) return mesh;
  auto mesh = readWithAssimp(file, scale);
  detail::writeCachedMesh(cached, key.check, *mesh);
  return mesh;
}

namespace {

/** The cache file of a derivation from `input`, and the check kept inside it. */
std::pair<std::filesystem::path, std::uint64_t> derivedEntry(const std::string& what,
                                                             const std::vector<Eigen::Vector3d>& input,
                                                             const std::filesystem::path& directory,
                                                             const char* extension) {
  std::string bytes = what + '\0';
  bytes.append(reinterpret_cast<const char*>(input.data()), input.size() * sizeof(Eigen::Vector3d));
  const detail::MeshKey key = detail::meshKey(bytes, Eigen::Vector3d::Ones(), 0);
  return {directory / (key.name + extension), key.check};
}

}  // namespace

std::vector<Eigen::Vector3d> cachedDerivedPoints(
    const std::string& what, const std::vector<Eigen::Vector3d>& input,
    const std::function<std::vector<Eigen::Vector3d>(const std::vector<Eigen::Vector3d>&)>& compute,
    const std::filesystem::path& directory) {
  if (directory.empty() || input.empty()) return compute(input);
  const auto [file, check] = derivedEntry(what, input, directory, ".points");
  if (auto set = detail::readCachedMesh(file, check, kMaxMeshVertices, 0, true)) return set->vertices;
  TriangleMesh set;
  set.vertices = compute(input);
  if (!set.vertices.empty()) detail::writeCachedMesh(file, check, set);
  return set.vertices;
}

std::optional<TriangleMesh> cachedDerivedMesh(
    const std::string& what, const std::vector<Eigen::Vector3d>& input,
    const std::function<std::optional<TriangleMesh>(const std::vector<Eigen::Vector3d>&)>& compute,
    const std::filesystem::path& directory) {
  if (directory.empty() || input.empty()) return compute(input);
  const auto [file, check] = derivedEntry(what, input, directory, ".derived");
  if (auto mesh = detail::readCachedMesh(file, check, kMaxMeshVertices, kMaxMeshTriangles)) return *mesh;
  std::optional<TriangleMesh> mesh = compute(input);
  if (mesh && !mesh->triangles.empty()) detail::writeCachedMesh(file, check, *mesh);
  return mesh;
}

}  // namespace varplan::mesh
