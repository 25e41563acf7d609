#pragma once
/** \file
 * \brief Exact signed distances from a point to the obstacle solids the spheres backend keeps.
 */
#include <memory>
#include <variant>

#include "triangle_geometry.h"
#include "varplan/kit/spatial/part_backend.h"

namespace varplan::spheres {

/** \brief Nearest point of a solid to a query point, in the solid's frame. */
struct PointDistance {
  double distance;          ///< signed: < 0 inside (where depth_known)
  Eigen::Vector3d point;    ///< on the solid's surface
  Eigen::Vector3d normal;   ///< unit; moving the query point along it increases the distance
  bool depth_known = true;  ///< false for meshes, which are surfaces: 0 reported for overlap
};

/** \brief A convex polytope by its face planes (outward normals), with its surface triangles
 *  for points outside. */
struct Polytope {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> triangles;
  std::vector<Eigen::Vector3d> normals;
  std::vector<double> offsets;  ///< plane i: normals[i] . x = offsets[i]
};
Polytope makePolytope(const ConvexPrism& prism);

/** \brief An obstacle solid as the spheres backend stores it: primitives as they are, convex
 *  prisms as polytopes, meshes as triangle trees. */
using ObstacleSolid =
    std::variant<Box, Sphere, Cylinder, Capsule, Polytope, std::shared_ptr<const TriangleTree>>;

/** \brief Signed distance from p (in the solid's frame) to the solid. */
PointDistance pointDistance(const ObstacleSolid& solid, const Eigen::Vector3d& p);

}  // namespace varplan::spheres
