#pragma once
/** \file
 * \brief A Bullet hull whose support search scans its vertices two at a time.
 */
#include <BulletCollision/CollisionShapes/btConvexHullShape.h>

#include <vector>

namespace varplan::bullet_backend {

/** \brief btConvexHullShape with the same support vertex (the first vertex of the largest
 *  dot product, as btVector3::maxDot picks it, bit for bit) found by a scan over
 *  coordinate arrays with independent SSE2 lanes. Bullet's double-precision maxDot is a
 *  scalar loop whose every step waits on the last comparison; GJK spends most of a mesh
 *  distance query there. Registered as CUSTOM_CONVEX_SHAPE_TYPE so that GJK's non-virtual
 *  support dispatch reaches the override. */
class ScannedHullShape final : public btConvexHullShape {
 public:
  explicit ScannedHullShape(const std::vector<btVector3>& points);

  btVector3 localGetSupportingVertexWithoutMargin(const btVector3& direction) const override;
  const char* getName() const override { return "varplan::ScannedHull"; }

  /** The index of the first point with the largest dot product with `direction`. */
  int supportIndex(const btVector3& direction) const;

 private:
  std::vector<double> x_, y_, z_;  ///< the points, a coordinate per array
};

}  // namespace varplan::bullet_backend
