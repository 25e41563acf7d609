#include "mesh_loader.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <map>
#include <mutex>
#include <stdexcept>
#include <tuple>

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

std::shared_ptr<const TriangleMesh> read(const std::filesystem::path& file, const Eigen::Vector3d& scale) {
  // InputError (exit 2) for every fault of the file, wherever the mesh is referenced (URDF or world).
  std::error_code error;  // the overload that cannot throw (a name too long, say)
  if (!std::filesystem::exists(file, error)) throw InputError("", "mesh file not found: " + file.string());
  detail::requireRegularFile(file, kMaxMeshFileBytes, "mesh file");  // no directory, FIFO or device
  if (!scale.allFinite() || (scale.array() == 0.0).any())
    throw InputError(file.string(), "the mesh scale must be finite and non-zero");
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
  auto mesh = read(file, scale);
  cache.emplace(key, mesh);
  return mesh;
}

}  // namespace varplan::mesh
