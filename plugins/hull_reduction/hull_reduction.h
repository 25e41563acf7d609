#pragma once
/** \file
 * \brief Fewer vertices for a convex hull, with a stated bound on what they leave out: shared
 *  by the 3D plugins that give meshes coarse hulls (not a plugin itself).
 */
#include <Eigen/Core>
#include <vector>

namespace varplan::hull {

/** \brief Some of a hull's vertices, and how far the whole hull reaches beyond their hull. */
struct ReducedHull {
  std::vector<Eigen::Vector3d> vertices;
  /** An upper bound of the largest distance from a vertex of the whole hull to the hull of
   *  `vertices`: the whole hull lies within this of it (0 when every vertex is kept). */
  double reach = 0.0;
};

/** \brief What the reduction asks of a plugin's convex-distance library: the hull of the kept
 *  vertices, grown one vertex at a time. */
class KeptHull {
 public:
  virtual ~KeptHull() = default;
  virtual void add(const Eigen::Vector3d& vertex) = 0;
  /** An upper bound of the distance from p to the hull of the vertices added so far (GJK's
   *  witnesses lie in the two sets, so their distance is never below the true one); 0 when p
   *  is inside. Called only once at least one vertex was added. */
  virtual double distanceFrom(const Eigen::Vector3d& p) const = 0;
};

/** \brief Keeps the vertices of a convex hull needed so that it lies within `tolerance` of the
 *  hull of those kept (greedily, the farthest vertex first, starting from the extremes along
 *  the axes), at least 4 of them, adding each to `kept` (nothing when it keeps them all). Distances measured
 * to the kept hull, less `reach`, never exceed those to the whole hull; GJK on fewer vertices is that much
 *  faster. `hull` must be the vertices of a convex hull (a point cloud works, only more
 *  slowly). */
ReducedHull reduceHull(const std::vector<Eigen::Vector3d>& hull, double tolerance, KeptHull& kept);

}  // namespace varplan::hull
