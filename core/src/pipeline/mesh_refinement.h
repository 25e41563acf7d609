#pragma once
// Mesh points added where a segment dips between them; used by optimizePath, not installed.
#include <cstddef>
#include <limits>

#include <Eigen/Core>

#include "varplan/plugin/path_checker.h"

namespace varplan::detail {

/** A path and the parameter u in [0, 1] of each of its points: the relaxation's mesh. */
struct MeshedPath {
  Path points;
  Eigen::VectorXd mesh;
};

/** Bisects, worst first, every segment that dips near an obstacle: its continuous least
 *  distance below half the clearance and below half the distance at its midpoint, and a
 *  body point may move farther than the clearance along it (RobotModel::sweepBounds).
 *  Stops when none is left or the path has `most_points` points. The relaxation's forces
 *  act at segment midpoints only (the box scheme, fdeResidual), so on a mesh coarser than
 *  the clearance a dip between two mesh points (a finger passing a can) would stay where
 *  the shortener left it. The points added lie on the path at their own parameters: the
 *  curve does not change. `certified_least`, a certified lower bound of the path's least
 *  distance, spares the search when no segment can come that close. */
MeshedPath refineNearObstacles(const PathChecker& checker, const MeshedPath& path, double clearance,
                               std::size_t most_points,
                               double certified_least = -std::numeric_limits<double>::infinity());

}  // namespace varplan::detail
