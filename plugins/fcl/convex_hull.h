#pragma once
/** \file
 * \brief The convex hull of a mesh's vertices (qhull), as triangles over the kept vertices.
 */
#include <Eigen/Core>
#include <array>
#include <optional>
#include <vector>

namespace varplan::fcl_backend {

/** \brief A convex polytope: its vertices and triangular faces (indices into them). */
struct ConvexHull {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> triangles;
  /** How far the hull was grown (its vertices moved away from its centre) so that no input
   *  point lies above a face plane despite qhull's roundoff: about 1e-14 of its size, 0 when
   *  no point did. */
  double grown = 0.0;
};

/** \brief The hull of `points`, grown by roundoff where needed so that it holds every one of
 *  them, or nothing where qhull cannot build one (fewer than four points, or all of them in
 *  one plane or line: a flat mesh has no solid hull). */
std::optional<ConvexHull> convexHull(const std::vector<Eigen::Vector3d>& points);

/** \brief The version of the qhull that computes convexHull(), for cache keys. */
const char* qhullVersion();

}  // namespace varplan::fcl_backend
