#pragma once
/** \file
 * \brief The shared hull reduction, with FCL's GJK measuring the kept hull.
 */
#include "hull_reduction.h"

namespace varplan::fcl_backend {

using hull::ReducedHull;

/** \brief hull::reduceHull with FCL's GJK for the point-to-kept-hull distances. */
ReducedHull reduceHull(const std::vector<Eigen::Vector3d>& hull, double tolerance);

}  // namespace varplan::fcl_backend
