#pragma once
/** \file
 * \brief Triangle meshes read with assimp, shared by the 3D plugins (not a plugin itself).
 */
#include <array>
#include <filesystem>
#include <memory>
#include <vector>

#include <Eigen/Core>

namespace varplan::mesh {

struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;  ///< scaled, in the mesh file's root frame
  std::vector<std::array<int, 3>> triangles;
};

/** \brief Loads an STL, OBJ, DAE (any format assimp reads), node transforms applied,
 *  every vertex scaled per axis. Cached per file and scale for the process.
 *  Throws std::runtime_error saying why a file cannot be used (missing, unreadable,
 *  no triangles). */
std::shared_ptr<const TriangleMesh> loadMesh(const std::filesystem::path& file,
                                             const Eigen::Vector3d& scale = Eigen::Vector3d::Ones());

}  // namespace varplan::mesh
