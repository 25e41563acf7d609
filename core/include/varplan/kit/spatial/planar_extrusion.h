#pragma once
/** \file
 * \brief Planar scenes seen by 3D backends: polygons become prisms, bounds become walls.
 *
 * Every planar body is extruded symmetrically about z = 0 by the same thickness, so
 * the 3D distance between separated bodies equals their planar distance, and a
 * thickness larger than any planar overlap keeps penetration depths planar too.
 */
#include <array>
#include <vector>

#include "varplan/plugin/geometry.h"
#include "varplan/plugin/robot_model.h"

namespace varplan {

/** \brief A convex prism as a vertex list and its closed triangle surface. */
struct ConvexPrism {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> triangles;
};

/** \brief Twice the largest planar body's extent: more than any planar overlap depth. */
double planarExtrusionThickness(const RobotModel& robot, const World& world);

/** \brief Convex pieces of a simple polygon, extruded to prisms in the polygon's frame. */
std::vector<ConvexPrism> extrudePolygon(const Polygon& polygon, double thickness);

/** \brief Four boxes, each `thickness` thick, that fill the outside of the bounds. */
std::vector<Body> planarBoundsWalls(const PlanarBounds& bounds, double thickness);

}  // namespace varplan
