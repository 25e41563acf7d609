#pragma once
/** \file
 * \brief Exact signed distance between convex planar polygons.
 */
#include <span>

#include <Eigen/Core>

namespace varplan::planar_polygon {

using Point = Eigen::Vector2d;

/** \brief Signed distance with witness points; normal is the unit direction in which
 *  moving A (B held) increases the distance, and distance = normal . (point_a - point_b). */
struct ConvexDistance {
  double distance;
  Point point_a;
  Point point_b;
  Point normal;
};

/** \brief Distance between counter-clockwise convex polygons A and B: exact when separated
 *  (closest vertex-edge pair) and minus the exact penetration depth when they overlap
 *  (separating-axis theorem: the least overlap is along an edge normal of A or B). */
ConvexDistance convexDistance(std::span<const Point> a, std::span<const Point> b);

/** \brief Signed distance from convex A to the outside of the box [lo, hi] (A inside: > 0). */
ConvexDistance distanceToBoundsExterior(std::span<const Point> a, const Point& lo, const Point& hi);

/** \brief Closest point to p on segment [s0, s1]. */
Point closestOnSegment(const Point& p, const Point& s0, const Point& s1);

}  // namespace varplan::planar_polygon
