#pragma once
/** \file
 * \brief Axis-aligned bounding boxes: the broad phase that 3D backends share.
 */
#include <limits>
#include <optional>

#include "varplan/plugin/geometry.h"

namespace varplan {

/** \brief Axis-aligned box [lo, hi]; empty when lo > hi. */
struct Aabb {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = Eigen::Vector3d::Constant(-std::numeric_limits<double>::infinity());

  void extend(const Eigen::Vector3d& point);
  /** \brief Grows the box by margin on every side. */
  Aabb inflated(double margin) const;
  /** \brief The box around this box's eight corners after the rigid motion. */
  Aabb transformed(const Eigen::Isometry3d& pose) const;
  /** \brief Largest distance from the origin of this box's frame to any point in it. */
  double maxNorm() const;
};

/** \brief Euclidean gap between two boxes (0 when they overlap): a lower bound on the
 *  distance between anything inside them. Inline: the pair search asks it of every pair. */
inline double gap(const Aabb& a, const Aabb& b) {
  return (a.lo - b.hi).cwiseMax(b.lo - a.hi).cwiseMax(0.0).norm();
}

/** \brief A lower bound on the Euclidean distance between two oriented boxes, box `a` posed by
 *  `pose_a` and `b` by `pose_b`: the largest gap between their projections onto the fifteen
 *  axes of the separating-axis test (each box's face normals and the cross products of their
 *  edges), 0 when no axis separates them. A projection onto a unit axis never lengthens a
 *  distance, so any axis's gap bounds it from below; pairs of a rotated link and an obstacle
 *  whose world boxes overlap are often still kept apart by it. */
double orientedGap(const Aabb& a, const Eigen::Isometry3d& pose_a, const Aabb& b,
                   const Eigen::Isometry3d& pose_b);

/** \brief Bounds of a primitive in its own frame (not its body pose); planar shapes
 *  extruded by `thickness` along z. Meshes have no bounds without their vertices. */
std::optional<Aabb> primitiveBounds(const Shape& shape, double thickness = 0.0);

}  // namespace varplan
