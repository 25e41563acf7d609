#pragma once
/** \file
 * \brief The penetration depth of two overlapping convex solids known by their support
 *  maps: GJK to a simplex around the origin, then the expanding polytope (EPA).
 */
#include <Eigen/Core>
#include <functional>
#include <optional>

namespace varplan {

/** \brief A convex solid known by its support map: its farthest point (world frame) along
 *  a direction that need not be a unit vector. */
using SupportMap = std::function<Eigen::Vector3d(const Eigen::Vector3d& direction)>;

/** \brief A convex solid as a core swept by a ball: spheres and capsules are a point and a
 *  segment with their radius, which GJK and EPA treat exactly where the round solid would
 *  take them hundreds of iterations. */
struct ConvexSolid {
  SupportMap core;
  double radius = 0.0;
};

/** \brief Where two convex solids overlap deepest. */
struct Penetration {
  /** The shortest translation of a that separates them, >= 0. */
  double depth = 0.0;
  /** The unit direction that translation moves a along. */
  Eigen::Vector3d normal = Eigen::Vector3d::UnitX();
  /** The witnesses: point_b - point_a = depth * normal. */
  Eigen::Vector3d point_a = Eigen::Vector3d::Zero();
  Eigen::Vector3d point_b = Eigen::Vector3d::Zero();
};

/** \brief The nearest points of two convex solids that are apart. */
struct Separation {
  double distance = 0.0;  ///< > 0
  Eigen::Vector3d point_a = Eigen::Vector3d::Zero(), point_b = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitX();  ///< from b to a, unit
};

/** \brief The separation of convex solids a and b by the same GJK penetration() starts with
 *  (from the x axis, converged to 1e-14 of the squared distance), or nothing where they touch
 *  or overlap. A second opinion for a library GJK that stops short: its distance is an upper
 *  bound, the gap between the supports along its normal a lower one. */
std::optional<Separation> convexSeparation(const ConvexSolid& a, const ConvexSolid& b);

/** \brief The penetration of convex solids a and b, or nothing where GJK finds them apart.
 *  Cores whose difference is flat (two segments in one plane, two points) and holds the
 *  origin have no depth of their own: the radii give it, out of the flat.
 *
 * Every step is a plain loop over arrays in a fixed order, so equal inputs give equal bits:
 * the reason this exists beside FCL's libccd EPA, whose hash sets of pointers make its last
 * digits follow the heap's addresses. Exact for polytopes; on curved solids the depth is
 * within `tolerance` of the true one, or a lower bound of it where `max_iterations` ends
 * the expansion first. */
std::optional<Penetration> penetration(const ConvexSolid& a, const ConvexSolid& b, double tolerance = 1e-10,
                                       int max_iterations = 200);

}  // namespace varplan
