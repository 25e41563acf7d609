#pragma once
/** \file
 * \brief Time-optimal rest-to-rest motion along a blended path under per-joint velocity and
 *  acceleration limits: the phase-plane profile x(s) = (ds/dt)^2 on a fine grid of arc
 *  length, by a forward pass at the greatest and a backward pass at the least path
 *  acceleration (the discrete form of the bang-bang solution that Kunz and Stilman's TOTG and
 *  TOPP-RA compute), then sampled in time.
 */
#include <vector>

#include "varplan/kit/trajectory/blended_path.h"

namespace varplan {

/** \brief Per-joint limits, internal units per second (and per second squared); all > 0. */
struct JointMotionLimits {
  Eigen::VectorXd max_velocity;
  Eigen::VectorXd max_acceleration;
};

/** \brief The motion along the path: arc length against time, piecewise at constant path
 *  acceleration between grid nodes. */
struct TimeProfile {
  std::vector<double> s;             ///< grid nodes (arc length)
  std::vector<double> x;             ///< (ds/dt)^2 at each node
  std::vector<double> t;             ///< time at each node
  std::vector<double> acceleration;  ///< d2s/dt2 on each interval
  std::vector<std::size_t> piece;    ///< the path piece of each interval
  std::vector<double> stop_times;    ///< when the motion rests at an unblended corner
  double duration() const { return t.empty() ? 0.0 : t.back(); }
};

/** \brief Samples of a trajectory; positions etc. in internal units. */
struct Trajectory {
  std::vector<double> times;  ///< from exactly 0, strictly increasing, the last the duration
  Path positions, velocities, accelerations;
  double duration() const { return times.empty() ? 0.0 : times.back(); }
};

/** \brief The fastest profile the limits allow, to the grid's resolution; slowed uniformly
 *  where the grid's discretisation would exceed a limit, so that no limit is exceeded at any
 *  grid node or interval midpoint. */
TimeProfile timeOptimalProfile(const BlendedPath& path, const JointMotionLimits& limits);

/** \brief Samples every `period` seconds, at every stop and at the end. The first sample is
 *  the path's first point, the last its last point, both at rest. No samples when the path
 *  has no length. */
Trajectory sampleTrajectory(const BlendedPath& path, const TimeProfile& profile, double period);

/** \brief The time of the simplest executable motion: along each straight segment of `path`
 *  from rest to rest with a trapezoidal speed profile (the baseline TOTG is compared with). */
double restToRestDuration(const Path& path, const JointMotionLimits& limits);

}  // namespace varplan
