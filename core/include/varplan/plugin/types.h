#pragma once
/** \file
 * \brief Basic types shared by every part of varplan.
 */
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <limits>
#include <vector>

namespace varplan {

/** \brief A configuration: one value per joint, radians (revolute) or metres (prismatic). */
using Configuration = Eigen::VectorXd;

/** \brief A path: configurations joined by straight joint-space segments. */
using Path = std::vector<Configuration>;

/** \brief Kind of a joint, which decides its unit and how it moves geometry. */
enum class JointKind { Revolute, Prismatic };

/** \brief Closed interval of allowed joint values (internal units). */
struct JointLimit {
  double lower;
  double upper;
  /** The joint's speed limit (rad/s or m/s, the URDF's `velocity`); infinity when the robot
   *  file gives none. */
  double velocity = std::numeric_limits<double>::infinity();
};

/** \brief Unit of angles in problem files and reported results. */
enum class AngleUnit { Degrees, Radians };

}  // namespace varplan
