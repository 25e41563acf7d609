// The phase-plane profile of time-optimal path following: x = (ds/dt)^2 bounded above by the
// velocity and acceleration limit curves, a forward pass at the greatest feasible path
// acceleration, a backward pass at the least; x is linear in s on each grid interval, so the
// path acceleration is constant there and times follow in closed form.
#include "varplan/kit/trajectory/time_parametrization.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace varplan {
namespace {

constexpr int kGridIntervals = 4000;  // over the whole path; each piece gets at least kPieceIntervals
constexpr int kPieceIntervals = 4;
constexpr double kArcStep = 0.01;  // rad: the most an arc's tangent turns over one interval
constexpr double kTiny = 1e-12;
constexpr double kInf = std::numeric_limits<double>::infinity();

/** The feasible path accelerations [lo, hi] at a point moving at x = (ds/dt)^2; lo > hi when
 *  none is. Each joint asks |dq s'' + ddq x| <= a. */
std::pair<double, double> accelerationRange(const PathPoint& p, double x, const JointMotionLimits& limits) {
  double lo = -kInf, hi = kInf;
  for (Eigen::Index i = 0; i < p.dq.size(); ++i) {
    const double a = limits.max_acceleration[i], centripetal = p.ddq[i] * x;
    if (std::abs(p.dq[i]) > kTiny) {
      const double b1 = (-a - centripetal) / p.dq[i], b2 = (a - centripetal) / p.dq[i];
      lo = std::max(lo, std::min(b1, b2));
      hi = std::min(hi, std::max(b1, b2));
    } else if (std::abs(centripetal) > a) {
      return {kInf, -kInf};
    }
  }
  return {lo, hi};
}

/** The greatest x in [0, x_max] where `holds` (true at 0 and false beyond some x), by bisection
 *  to machine precision. */
template <class Predicate>
double greatestWhere(double x_max, Predicate holds) {
  if (holds(x_max)) return x_max;
  double low = 0.0, high = x_max;
  for (int k = 0; k < 60; ++k) {
    const double mid = 0.5 * (low + high);
    (holds(mid) ? low : high) = mid;
  }
  return low;
}

/** The greatest x at which the point can move: the velocity limit, lowered (by bisection)
 *  to where some path acceleration still meets every acceleration limit. */
double limitCurve(const PathPoint& p, const JointMotionLimits& limits) {
  double x_max = kInf;
  for (Eigen::Index i = 0; i < p.dq.size(); ++i) {
    if (std::abs(p.dq[i]) > kTiny) x_max = std::min(x_max, std::pow(limits.max_velocity[i] / p.dq[i], 2));
  }
  return greatestWhere(x_max, [&](double x) {
    const auto [lo, hi] = accelerationRange(p, x, limits);
    return lo <= hi;
  });
}

/** Grid nodes over every piece of positive length, the piece of each interval, and the
 *  limit curve at each node (0 at the ends and at every stop). */
void buildGrid(const BlendedPath& path, const JointMotionLimits& limits, TimeProfile& profile,
               std::vector<double>& x_max) {
  const double spacing = path.length() / kGridIntervals;
  profile.s.push_back(0.0);
  x_max.push_back(0.0);
  for (std::size_t k = 0; k < path.pieces().size(); ++k) {
    const PathPiece& piece = path.pieces()[k];
    if (piece.stop_at_start) x_max.back() = 0.0;
    if (!(piece.length > 0.0)) continue;
    const double turn = piece.arc ? piece.length / piece.radius : 0.0;
    const int n = std::max({kPieceIntervals, static_cast<int>(std::ceil(piece.length / spacing)),
                            static_cast<int>(std::ceil(turn / kArcStep))});
    x_max.back() = std::min(x_max.back(), limitCurve(path.at(k, piece.start), limits));
    for (int j = 1; j <= n; ++j) {
      const double s = piece.start + piece.length * j / n;
      profile.s.push_back(s);
      profile.piece.push_back(k);
      x_max.push_back(limitCurve(path.at(k, s), limits));
    }
  }
  x_max.back() = 0.0;
}

/** The greatest x at node k from which the motion can still reach `reachable_next` at
 *  node k + 1 (TOPP-RA's controllable set): some feasible path acceleration u at (k, x) with
 *  x + 2 h u <= reachable_next. */
double controllable(const PathPoint& p, double h, double x_max, double reachable_next,
                    const JointMotionLimits& limits) {
  return greatestWhere(x_max, [&](double x) {
    const auto [lo, hi] = accelerationRange(p, x, limits);
    return lo <= hi && x + 2.0 * h * lo <= reachable_next;
  });
}

/** Backward: the controllable x at every node; forward: from rest, the greatest feasible path
 *  acceleration that stays controllable. The limits hold at the start of every interval. */
void forwardAndBackward(const BlendedPath& path, const JointMotionLimits& limits,
                        const std::vector<double>& x_max, TimeProfile& profile) {
  const std::size_t n = profile.piece.size();
  std::vector<double> reachable(n + 1, 0.0);
  for (std::size_t k = n; k-- > 0;) {
    const double h = profile.s[k + 1] - profile.s[k];
    reachable[k] =
        controllable(path.at(profile.piece[k], profile.s[k]), h, x_max[k], reachable[k + 1], limits);
  }
  profile.x.assign(n + 1, 0.0);
  profile.acceleration.assign(n, 0.0);
  for (std::size_t k = 0; k < n; ++k) {
    const double h = profile.s[k + 1] - profile.s[k], x = profile.x[k];
    const double hi = accelerationRange(path.at(profile.piece[k], profile.s[k]), x, limits).second;
    const double u = std::min(hi, (reachable[k + 1] - x) / (2.0 * h));
    profile.x[k + 1] = std::max(0.0, x + 2.0 * h * u);
    profile.acceleration[k] = (profile.x[k + 1] - x) / (2.0 * h);
  }
}

/** The largest ratio of |velocity| to its limit and of |acceleration| to its limit at the
 *  ends and midpoint of every interval. */
std::pair<double, double> worstRatios(const BlendedPath& path, const JointMotionLimits& limits,
                                      const TimeProfile& profile) {
  double velocity = 0.0, acceleration = 0.0;
  for (std::size_t k = 0; k < profile.piece.size(); ++k) {
    for (double w : {0.0, 0.5, 1.0}) {
      const double s = (1.0 - w) * profile.s[k] + w * profile.s[k + 1];
      const double x = (1.0 - w) * profile.x[k] + w * profile.x[k + 1];
      const PathPoint p = path.at(profile.piece[k], s);
      const Eigen::ArrayXd v = p.dq.array().abs() * std::sqrt(x) / limits.max_velocity.array();
      const Eigen::ArrayXd a =
          (p.dq * profile.acceleration[k] + p.ddq * x).array().abs() / limits.max_acceleration.array();
      velocity = std::max(velocity, v.maxCoeff());
      acceleration = std::max(acceleration, a.maxCoeff());
    }
  }
  return {velocity, acceleration};
}

}  // namespace

TimeProfile timeOptimalProfile(const BlendedPath& path, const JointMotionLimits& limits) {
  TimeProfile profile;
  if (!(path.length() > 0.0)) {
    profile.s = {0.0};
    profile.x = {0.0};
    profile.t = {0.0};
    return profile;
  }
  std::vector<double> x_max;
  buildGrid(path, limits, profile, x_max);
  forwardAndBackward(path, limits, x_max, profile);
  const std::size_t n = profile.piece.size();
  // Slowing time by lambda divides velocities by lambda and accelerations by lambda^2.
  const auto [velocity, acceleration] = worstRatios(path, limits, profile);
  const double lambda = std::max({1.0, velocity, std::sqrt(acceleration)});
  for (double& x : profile.x) x /= lambda * lambda;
  for (double& a : profile.acceleration) a /= lambda * lambda;
  profile.t.assign(n + 1, 0.0);
  for (std::size_t k = 0; k < n; ++k) {
    const double h = profile.s[k + 1] - profile.s[k];
    profile.t[k + 1] = profile.t[k] + 2.0 * h / (std::sqrt(profile.x[k]) + std::sqrt(profile.x[k + 1]));
    if (profile.x[k + 1] == 0.0 && k + 1 < n) profile.stop_times.push_back(profile.t[k + 1]);
  }
  return profile;
}

}  // namespace varplan
