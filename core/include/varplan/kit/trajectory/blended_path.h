#pragma once
/** \file
 * \brief A joint-space polyline with its corners blended by circular arcs (Kunz and Stilman,
 *  "Time-optimal trajectory generation for path following with bounded acceleration and
 *  velocity", RSS 2012): a path parametrised by arc length whose tangent is continuous
 *  wherever a corner could be blended.
 */
#include <vector>

#include "varplan/plugin/types.h"

namespace varplan {

/** \brief One piece of a blended path: a straight segment or a circular arc. */
struct PathPiece {
  bool arc = false;
  double start = 0.0;   ///< arc length at which the piece begins
  double length = 0.0;  ///< its arc length
  /** Straight: origin is the first point, x the unit direction. Arc: origin is the centre,
   *  x the unit vector from the centre to the first point, y the unit tangent there. */
  Eigen::VectorXd origin, x, y;
  double radius = 0.0;
  /** True when the tangent jumps where this piece begins (an unblended corner): the motion
   *  must stop there. */
  bool stop_at_start = false;
};

/** \brief Position and its first two derivatives in arc length at one point of a path. */
struct PathPoint {
  Eigen::VectorXd q, dq, ddq;
};

class BlendedPath {
 public:
  /** \brief Blends every corner of `points` so that the arc stays within `max_deviation`
   *  (joint-space norm, internal units) of the corner and uses at most half of each
   *  neighbouring segment; 0 blends nothing (the path stops at every corner). Consecutive
   *  repeated points are dropped. */
  BlendedPath(const Path& points, double max_deviation);

  double length() const { return length_; }
  const std::vector<PathPiece>& pieces() const { return pieces_; }
  /** \brief The point at arc length s of piece `piece` (s is clamped to the piece). */
  PathPoint at(std::size_t piece, double s) const;

 private:
  void addStraight(const Eigen::VectorXd& from, const Eigen::VectorXd& to, bool stop_at_start);
  std::vector<PathPiece> pieces_;
  double length_ = 0.0;
};

}  // namespace varplan
