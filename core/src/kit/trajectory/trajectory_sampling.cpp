// A time profile sampled at a fixed period, and the per-segment rest-to-rest baseline.
#include <algorithm>
#include <cmath>

#include "varplan/kit/trajectory/time_parametrization.h"

namespace varplan {
namespace {

constexpr double kSameTime = 1e-9;  // s: sample times closer than this are one

/** The sample times: every period, every stop, the end; strictly increasing. */
std::vector<double> sampleTimes(const TimeProfile& profile, double period) {
  const double duration = profile.duration();
  std::vector<double> times;
  for (std::size_t j = 0; static_cast<double>(j) * period < duration; ++j)
    times.push_back(static_cast<double>(j) * period);
  times.insert(times.end(), profile.stop_times.begin(), profile.stop_times.end());
  times.push_back(duration);
  std::sort(times.begin(), times.end());
  std::vector<double> out;
  for (double t : times) {
    if (out.empty() || t > out.back() + kSameTime) {
      out.push_back(t);
    } else if (t == duration || std::binary_search(profile.stop_times.begin(), profile.stop_times.end(), t)) {
      out.back() = t;  // the end and the stops keep their exact times
    }
  }
  return out;
}

}  // namespace

Trajectory sampleTrajectory(const BlendedPath& path, const TimeProfile& profile, double period) {
  Trajectory out;
  if (profile.piece.empty()) return out;  // a path of one point: the caller's single sample
  const Configuration first = path.at(0, 0.0).q;
  for (double t : sampleTimes(profile, period)) {
    const std::size_t k = std::min<std::size_t>(
        profile.piece.size() - 1,
        static_cast<std::size_t>(std::upper_bound(profile.t.begin(), profile.t.end(), t) -
                                 profile.t.begin()) -
            1);
    const double tau = std::clamp(t - profile.t[k], 0.0, profile.t[k + 1] - profile.t[k]);
    const double speed0 = std::sqrt(profile.x[k]), acceleration = profile.acceleration[k];
    const double s = std::clamp(profile.s[k] + speed0 * tau + 0.5 * acceleration * tau * tau, profile.s[k],
                                profile.s[k + 1]);
    const double speed = std::max(0.0, speed0 + acceleration * tau);
    const PathPoint p = path.at(profile.piece[k], s);
    out.times.push_back(t);
    out.positions.push_back(p.q);
    out.velocities.push_back(p.dq * speed);
    out.accelerations.push_back(p.dq * acceleration + p.ddq * speed * speed);
  }
  out.positions.front() = first;
  out.velocities.front().setZero();
  out.velocities.back().setZero();
  return out;
}

double restToRestDuration(const Path& path, const JointMotionLimits& limits) {
  double total = 0.0;
  for (std::size_t k = 1; k < path.size(); ++k) {
    const Eigen::ArrayXd step = (path[k] - path[k - 1]).array().abs();
    const double length = step.matrix().norm();
    if (!(length > 0.0)) continue;
    // Along the segment the joints move in proportion: the slowest joint sets both limits.
    const Eigen::ArrayXd share = step / length;
    const double v = (limits.max_velocity.array() / share).minCoeff();
    const double a = (limits.max_acceleration.array() / share).minCoeff();
    total += length >= v * v / a ? length / v + v / a : 2.0 * std::sqrt(length / a);
  }
  return total;
}

}  // namespace varplan
