#pragma once
/** \file
 * \brief Triangle meshes read with assimp, shared by the 3D plugins (not a plugin itself).
 */
#include <array>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace varplan::mesh {

struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;  ///< scaled, in the mesh file's root frame
  std::vector<std::array<int, 3>> triangles;
};

/** \brief Loads an STL, OBJ, DAE (any format assimp reads), node transforms applied,
 *  every vertex scaled per axis. Cached per file and scale for the process, and between
 *  processes under meshCacheDirectory() (readMesh()).
 *  Throws std::runtime_error saying why a file cannot be used (missing, unreadable,
 *  no triangles). */
std::shared_ptr<const TriangleMesh> loadMesh(const std::filesystem::path& file,
                                             const Eigen::Vector3d& scale = Eigen::Vector3d::Ones());

/** \brief $XDG_CACHE_HOME/varplan/meshes, else ~/.cache/varplan/meshes; empty when neither
 *  variable is set. */
std::filesystem::path meshCacheDirectory();

/** \brief The mesh of loadMesh(), without the process's cache, through the cache in `directory`
 *  (empty: none). Each plugin and each run would otherwise read it with assimp again, which
 *  costs more than the rest of loading a robot (a UR5 gripper mesh of 40,000 triangles; every
 *  OBJ file, for which assimp allocates and clears 16 MB). The key hashes the file's bytes, the
 *  scale and assimp's version; a mesh read back is bit-identical to assimp's; a cache file that
 *  does not parse is rewritten; files are written under a temporary name and renamed into
 *  place, so runs in parallel never read a partial file; failing to write leaves it uncached. */
std::shared_ptr<const TriangleMesh> readMesh(const std::filesystem::path& file, const Eigen::Vector3d& scale,
                                             const std::filesystem::path& directory);

/** \brief Points a backend derives from a mesh's vertices (its hull's vertices, say), kept
 *  under meshCacheDirectory() between runs as readMesh() keeps meshes: `compute(input)` when
 *  not cached. `what` names the derivation and its version (and the library's that computes
 *  it); the key hashes it and the input's bytes. The result is compute()'s bit for bit. */
std::vector<Eigen::Vector3d> cachedDerivedPoints(
    const std::string& what, const std::vector<Eigen::Vector3d>& input,
    const std::function<std::vector<Eigen::Vector3d>(const std::vector<Eigen::Vector3d>&)>& compute,
    const std::filesystem::path& directory = meshCacheDirectory());

/** \brief The same for a mesh derived from the points (a hull's vertices and faces); a
 *  computation that gives none is not kept. */
std::optional<TriangleMesh> cachedDerivedMesh(
    const std::string& what, const std::vector<Eigen::Vector3d>& input,
    const std::function<std::optional<TriangleMesh>(const std::vector<Eigen::Vector3d>&)>& compute,
    const std::filesystem::path& directory = meshCacheDirectory());

}  // namespace varplan::mesh
