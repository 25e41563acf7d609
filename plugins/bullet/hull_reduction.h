#pragma once
/** \file
 * \brief Fewer vertices for a convex hull, with a stated bound on what they leave out.
 */
#include <Eigen/Core>
#include <vector>

namespace varplan::bullet_backend {

/** \brief Some of a hull's vertices, and how far the whole hull reaches beyond their hull. */
struct ReducedHull {
  std::vector<Eigen::Vector3d> vertices;
  /** An upper bound of the largest distance from a vertex of the whole hull to the hull of
   *  `vertices`: the whole hull lies within this of it (0 when every vertex is kept). */
  double reach = 0.0;
};

/** \brief Keeps the vertices of a convex hull needed so that it lies within `tolerance` of the
 *  hull of those kept (greedily, the farthest vertex first, starting from the extremes along
 *  the axes), at least 4 of them. Distances measured to the kept hull, less `reach`, never
 *  exceed those to the whole hull; GJK on fewer vertices is that much faster. `hull` must be
 *  the vertices of a convex hull (a point cloud works, only more slowly). */
ReducedHull reduceHull(const std::vector<Eigen::Vector3d>& hull, double tolerance);

}  // namespace varplan::bullet_backend
