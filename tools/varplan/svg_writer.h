#pragma once
// An SVG picture of a planar plan: obstacles, end-effector paths, robot poses.
#include <string>

#include "varplan/pipeline/planner.h"

namespace varplan::cli {

/** \brief The workspace, the end-effector paths of the seed and the returned path, and the
 *  robot at a few poses along the returned path. Planar robots only (InputError otherwise). */
std::string planSvg(const Problem& problem, const Scene& scene, const PlanResult& result);

}  // namespace varplan::cli
