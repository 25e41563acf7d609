#pragma once
/** \file
 * \brief Path measures and resampling.
 */
#include <cstddef>

#include "varplan/plugin/types.h"

namespace varplan {

/** \brief Sum of the Euclidean norms of consecutive differences (the paper's path length). */
double pathLength(const Path& path);

/** \brief Arc length from the first vertex to each vertex (0 first, pathLength last). */
std::vector<double> cumulativeLengths(const Path& path);

/** \brief A point of a polyline: the segment it lies on (the index of its first vertex) and
 *  its configuration. */
struct PathPoint {
  std::size_t segment = 0;
  Configuration q;
};
/** \brief The point at arc length s (clamped to the path), given cumulativeLengths(path); a
 *  point at a vertex belongs to the segment that ends there. Needs two or more vertices. */
PathPoint pointAtLength(const Path& path, const std::vector<double>& cumulative, double s);

/** \brief The paper's parametrisation (Section 2): M points spread uniformly over [0, 1]. */
Eigen::VectorXd uniformParameters(std::size_t points);

/** \brief Resamples to `points` configurations along the polyline.
 *
 * With points >= path.size() every original vertex is kept and each segment is
 * split evenly, extra points going to the longest segments first, so the
 * geometric path is unchanged. With fewer points the path is resampled at
 * equal arc length, which cuts corners: the caller must check it again.
 */
Path resamplePath(const Path& path, std::size_t points);

/** \brief Inserts points so that no joint moves more than max_step between neighbours. */
Path densifyPath(const Path& path, double max_step);

/** \brief Straight joint-space segment from a to b as `points` evenly spaced configurations. */
Path straightPath(const Configuration& a, const Configuration& b, std::size_t points);

}  // namespace varplan
