#include "slab_cache.h"

#include <cmath>

#include "mesh_slabs.h"

namespace varplan::mesh {

TriangleMesh packedPieces(const std::vector<TriangleMesh>& pieces) {
  TriangleMesh packed;
  packed.vertices.emplace_back(double(pieces.size()), 0.0, 0.0);
  for (const TriangleMesh& piece : pieces)
    packed.vertices.emplace_back(double(piece.vertices.size()), double(piece.triangles.size()), 0.0);
  for (const TriangleMesh& piece : pieces) {
    const int offset = int(packed.vertices.size());
    packed.vertices.insert(packed.vertices.end(), piece.vertices.begin(), piece.vertices.end());
    for (const std::array<int, 3>& t : piece.triangles)
      packed.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  }
  return packed;
}

namespace {

bool isCount(double x) {
  return x >= 0.0 && x == std::floor(x);
}

/** The triangles of one piece, its indices made local, or nothing when one leaves the piece. */
std::optional<std::vector<std::array<int, 3>>> localTriangles(const TriangleMesh& packed, std::size_t first,
                                                              std::size_t count, int vertex, int vertices) {
  std::vector<std::array<int, 3>> out;
  for (std::size_t t = first; t < first + count; ++t) {
    std::array<int, 3> local = packed.triangles[t];
    for (int& index : local) {
      index -= vertex;
      if (index < 0 || index >= vertices) return std::nullopt;
    }
    out.push_back(local);
  }
  return out;
}

}  // namespace

std::optional<std::vector<TriangleMesh>> unpackedPieces(const TriangleMesh& packed) {
  const std::vector<Eigen::Vector3d>& v = packed.vertices;
  if (v.empty() || !isCount(v[0].x()) || v[0].x() < 1.0 || v[0].x() >= double(v.size())) return std::nullopt;
  std::vector<TriangleMesh> pieces(std::size_t(v[0].x()));
  std::size_t vertex = 1 + pieces.size(), triangle = 0;
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    const Eigen::Vector3d counts = v[i + 1];
    if (!isCount(counts.x()) || !isCount(counts.y()) || double(vertex) + counts.x() > double(v.size()) ||
        double(triangle) + counts.y() > double(packed.triangles.size()))
      return std::nullopt;
    const auto nv = std::size_t(counts.x()), nt = std::size_t(counts.y());
    auto triangles = localTriangles(packed, triangle, nt, int(vertex), int(nv));
    if (!triangles) return std::nullopt;
    pieces[i].vertices.assign(v.begin() + std::ptrdiff_t(vertex), v.begin() + std::ptrdiff_t(vertex + nv));
    pieces[i].triangles = std::move(*triangles);
    vertex += nv;
    triangle += nt;
  }
  if (vertex != v.size() || triangle != packed.triangles.size()) return std::nullopt;
  return pieces;
}

std::vector<TriangleMesh> cachedPieces(const std::string& what, const TriangleMesh& mesh, bool with_triangles,
                                       const std::function<std::vector<TriangleMesh>()>& compute,
                                       const std::filesystem::path& directory) {
  const std::string key = what + ", triangles " + std::to_string(trianglesHash(mesh));
  const auto packed_mesh = [&compute](const std::vector<Eigen::Vector3d>&) {
    return std::optional(packedPieces(compute()));
  };
  const auto packed_points = [&compute](const std::vector<Eigen::Vector3d>&) {
    return packedPieces(compute()).vertices;
  };
  TriangleMesh packed;
  if (with_triangles)
    packed = cachedDerivedMesh(key, mesh.vertices, packed_mesh, directory).value_or(TriangleMesh{});
  else
    packed.vertices = cachedDerivedPoints(key, mesh.vertices, packed_points, directory);
  if (auto pieces = unpackedPieces(packed)) return *pieces;
  return compute();  // an entry that does not unpack
}

}  // namespace varplan::mesh
