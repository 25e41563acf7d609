#pragma once
/** \file
 * \brief A Bullet hull whose support vertex GJK finds by climbing the hull's vertex graph.
 */
#include <BulletCollision/CollisionShapes/btConvexHullShape.h>

#include <vector>

namespace varplan::bullet_backend {

/** \brief btConvexHullShape with two support searches.
 *
 *  GJK's (localGetSupportingVertexWithoutMargin, reached from GJK's non-virtual dispatch
 *  because the shape is registered as CUSTOM_CONVEX_SHAPE_TYPE): on a hull of many vertices,
 *  a climb along the hull's edges from a precomputed extreme vertex near the direction, since a
 *  linear function's only local maxima on a convex polytope's vertex graph are its maxima. A
 *  Panda link's hull has 100 to 250 vertices; the climb reads 7 to 12 of them (means over
 *  random directions, printed by the HullShape tests). GJK then gives
 *  distances between points of the hull, upper bounds whatever the support.
 *
 *  The certified one (scannedSupport): every vertex read, the first of the largest dot
 *  product as Bullet's btVector3::maxDot picks it, bit for bit, two SSE2 lanes at a time.
 *  Lower bounds of a distance (a gap along a direction) use this one only. */
class HullShape final : public btConvexHullShape {
 public:
  explicit HullShape(const std::vector<btVector3>& points);

  btVector3 localGetSupportingVertexWithoutMargin(const btVector3& direction) const override;
  const char* getName() const override { return "varplan::Hull"; }

  /** The farthest vertex along `direction`, every vertex read. */
  btVector3 scannedSupport(const btVector3& direction) const;
  /** The index of the first point with the largest dot product with `direction`. */
  int supportIndex(const btVector3& direction) const;
  /** A vertex of the largest dot product with `direction` (within a millionth of the hull's
   *  size: the graph is Bullet's hull computer's, of quantised points), found by the climb
   *  where the shape has a vertex graph, by supportIndex() where it has none. */
  int climbIndex(const btVector3& direction) const;
  /** How many vertices climbIndex(direction) reads (every one where it scans). */
  int climbReads(const btVector3& direction) const;
  /** Whether GJK's support climbs (a hull of enough vertices whose graph passed its check). */
  bool climbs() const { return !first_neighbor_.empty(); }

 private:
  void buildGraph(const std::vector<btVector3>& points);
  static int cellOf(const btVector3& direction);
  int climb(const btVector3& direction, int* reads) const;
  int graphExtreme(const btVector3& direction) const;
  bool climbAgreesWithScan(double size) const;
  /** In btVector3::dot's order of operations: the same bits as Bullet's scan. */
  double dot(int i, const btVector3& d) const {
    return x_[std::size_t(i)] * d.x() + y_[std::size_t(i)] * d.y() + z_[std::size_t(i)] * d.z();
  }

  std::vector<double> x_, y_, z_;  ///< the points, a coordinate per array
  /** The hull's edges as neighbour lists: vertex i's are neighbors_[first_neighbor_[i] ..
   *  first_neighbor_[i + 1]); empty when GJK scans. */
  std::vector<int> first_neighbor_, neighbors_;
  /** Where the climb starts, by the cell of a cube map the direction passes through: the
   *  graph's extreme vertex along the cell's centre. */
  std::vector<int> start_of_cell_;
};

}  // namespace varplan::bullet_backend
