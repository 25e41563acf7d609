#pragma once
/** \file
 * \brief A mesh's convex pieces (its slab hulls) kept between runs in one packed format.
 */
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "mesh_loader.h"

namespace varplan::mesh {

/** \brief Convex pieces as one mesh, the form the mesh cache keeps: a vertex (piece count, 0,
 *  0), a vertex (vertex count, triangle count, 0) a piece, then the pieces' vertices and
 *  triangles in turn, the triangles' indices into the whole vertex list. A piece may have no
 *  triangles (a backend that keeps only a hull's vertices). */
TriangleMesh packedPieces(const std::vector<TriangleMesh>& pieces);

/** \brief The pieces of a packed mesh, or nothing when it is not one: at least one piece,
 *  whole counts that use every vertex and triangle, each triangle within its own piece. */
std::optional<std::vector<TriangleMesh>> unpackedPieces(const TriangleMesh& packed);

/** \brief The pieces compute() cuts `mesh` into, kept under meshCacheDirectory() between
 *  runs. `what` names the derivation, its version and its library's; the key hashes it, the
 *  mesh's vertices and its triangles (a cut depends on both). `with_triangles` says whether
 *  the pieces carry triangles. An entry that does not unpack is computed again. */
std::vector<TriangleMesh> cachedPieces(const std::string& what, const TriangleMesh& mesh, bool with_triangles,
                                       const std::function<std::vector<TriangleMesh>()>& compute,
                                       const std::filesystem::path& directory = meshCacheDirectory());

}  // namespace varplan::mesh
