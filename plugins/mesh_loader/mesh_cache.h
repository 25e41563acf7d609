#pragma once
/** \file
 * \brief Meshes kept on disk between runs (mesh_loader.h, readMesh()): keys and the file format.
 */
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

#include "mesh_loader.h"

namespace varplan::mesh::detail {

/** \brief A cache entry's file name (16 hex digits) and an independent check kept inside it. */
struct MeshKey {
  std::string name;
  std::uint64_t check;
};

/** \brief The key of a mesh file's bytes read at `scale` by the reader of `reader_version`. */
MeshKey meshKey(const std::string& bytes, const Eigen::Vector3d& scale, std::uint64_t reader_version);

/** \brief The mesh in `file` if it parses, carries `check` and holds at most the given counts,
 *  with every index in range and every vertex finite; else null. A mesh has a triangle; a
 *  point set (`points`) has a point and no triangle. */
std::shared_ptr<TriangleMesh> readCachedMesh(const std::filesystem::path& file, std::uint64_t check,
                                             std::size_t max_vertices, std::size_t max_triangles,
                                             bool points = false);

/** \brief Writes the mesh to `file` atomically (a temporary name, then a rename); a failure
 *  leaves no file. */
void writeCachedMesh(const std::filesystem::path& file, std::uint64_t check, const TriangleMesh& mesh);

}  // namespace varplan::mesh::detail
