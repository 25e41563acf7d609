#pragma once
/** \file
 * \brief Planar polygon helpers shared by loaders and backends.
 */
#include <array>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace varplan::planar {

using Point = Eigen::Vector2d;
using Triangle = std::array<Point, 3>;

/** \brief The signed area (positive for counter-clockwise vertices). */
double signedArea(const std::vector<Point>& polygon);

/** \brief Why the vertices do not form a simple polygon of positive area, or nothing. */
std::optional<std::string> simplePolygonDefect(const std::vector<Point>& polygon);

/** \brief Whether closed segments [a, b] and [c, d] share a point. */
bool segmentsIntersect(const Point& a, const Point& b, const Point& c, const Point& d);

/** \brief Ear-clipping triangulation of a simple polygon (either orientation);
 *  the triangles are counter-clockwise and exactly cover the polygon. */
std::vector<Triangle> triangulate(const std::vector<Point>& polygon);

/** \brief Merges adjacent triangles while the union stays convex (Hertel-Mehlhorn),
 *  giving fewer, larger convex pieces (counter-clockwise). */
std::vector<std::vector<Point>> convexDecomposition(const std::vector<Point>& polygon);

bool isConvex(const std::vector<Point>& polygon);

}  // namespace varplan::planar
