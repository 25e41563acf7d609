#include "varplan/plugin/path_checker.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <stdexcept>

#include "varplan/kit/parallel/worker_pool.h"

namespace varplan {
namespace {

/** How fast a segment a -> b sweeps, per unit of t: `segment` = sum_j r_j |dq_j| with the
 *  robot's global bounds; `travel` = sum_j |dq_j|. */
struct SegmentRates {
  double segment;
  double travel;
};

/** A piece [t0, t1] of a segment with the distances at its ends and the local sweep rates
 *  there (sum_j rho_j(q) |dq_j|, RobotModel::sweepBoundsAt). */
struct Interval {
  double t0, d0, s0, t1, d1, s1;
  /** rho_j changes along the segment no faster than rates.segment, so over the piece it stays
   *  below (rho_j(t0) + rho_j(t1) + segment h) / 2, and so does the piece's rate, summed. */
  double rate(const SegmentRates& rates) const {
    const double h = t1 - t0;
    return std::min(rates.segment, 0.5 * (s0 + s1 + rates.segment * rates.travel * h));
  }
  double lowerBound(const SegmentRates& rates) const {
    const double bound = 0.5 * (d0 + d1 - rate(rates) * (t1 - t0));
    return std::min(bound, std::min(d0, d1));
  }
};

/** The distance at the middle of `piece` (whose local rate there is `sm`) from which both
 *  halves are certified above `certified` and the sample stays above `sampled`, with a hair
 *  to spare: any larger distance decides the same, so the query need not find it. */
double certifyingDistance(const Interval& piece, double sm, const SegmentRates& rates, double sampled,
                          double certified) {
  const double tm = 0.5 * (piece.t0 + piece.t1);
  const Interval left{piece.t0, piece.d0, piece.s0, tm, 0.0, sm},
      right{tm, 0.0, sm, piece.t1, piece.d1, piece.s1};
  // A half's bound 0.5 (d_end + d_mid - rate h) exceeds `certified` once d_mid exceeds this.
  const double needed = std::max({sampled, 2.0 * certified + left.rate(rates) * (tm - piece.t0) - piece.d0,
                                  2.0 * certified + right.rate(rates) * (piece.t1 - tm) - piece.d1});
  return needed + 1e-9 * (1.0 + std::abs(needed));
}

/** A piece's midpoint as segmentKeeps() reads it: where, the distance it needs (exact below
 *  what would certify both halves, that value above it) and the local sweep rate there. */
struct Midpoint {
  double t = 0.0, distance = 0.0, rate = 0.0;
};

/** Pieces of one bisection level at least this many: their midpoints on the worker pool. */
constexpr std::size_t kPiecesForWorkers = 8;
/** Segments pathKeepsFrom() checks together on the worker pool before it looks for a refusal. */
constexpr std::size_t kSegmentsPerBatch = 8;

template <class RateAt>
Midpoint keptMidpoint(const Interval& piece, const Configuration& a, const Configuration& b,
                      const SegmentRates& rates, double sampled, double certified, const RobotModel& robot,
                      const CollisionBackend& backend, const RateAt& rate_at) {
  Midpoint m;
  m.t = 0.5 * (piece.t0 + piece.t1);
  const std::vector<Eigen::Isometry3d> poses = robot.linkPoses(a + m.t * (b - a));
  m.rate = rate_at(poses);
  // Exact below `enough`; above it, `enough` itself: a lower bound that decides as the
  // exact distance would, both halves certified.
  const double enough = certifyingDistance(piece, m.rate, rates, sampled, certified);
  m.distance = std::min(backend.distanceBelowAt(poses, enough).distance, enough);
  return m;
}

}  // namespace

PathChecker::PathChecker(const RobotModel& robot, const CollisionBackend& backend)
    : robot_(robot), backend_(backend), sweep_bounds_(robot.sweepBounds()) {
  if (sweep_bounds_.size() != robot.dof() || (sweep_bounds_.array() < 0.0).any()) {
    throw std::invalid_argument("PathChecker: the robot model's sweep bounds are invalid");
  }
  const double reach = backend.robotModelReach();
  if (!(reach >= 0.0)) throw std::invalid_argument("PathChecker: the backend's model reach is invalid");
  model_reach_ = Eigen::VectorXd::Zero(robot.dof());
  for (int j = 0; j < robot.dof(); ++j) {
    if (robot.jointKind(j) == JointKind::Revolute) model_reach_[j] = reach;
  }
  sweep_bounds_ += model_reach_;
}

PathChecker PathChecker::withStop(const Termination& stop) const {
  PathChecker limited(*this);
  limited.stop_ = stop;
  return limited;
}

bool PathChecker::outOfTime(std::size_t evaluations) const {
  return evaluations % kEvaluationsPerStopCheck == 0 && stop_.shouldStop();
}

double PathChecker::distance(const Configuration& q) const {
  return backend_.distance(q).distance;
}

bool PathChecker::isValid(const Configuration& q) const {
  return robot_.withinLimits(q) && distance(q) > 0.0;
}

double PathChecker::localRate(const std::vector<Eigen::Isometry3d>& poses,
                              const Eigen::VectorXd& travel) const {
  return (robot_.sweepBoundsAt(poses) + model_reach_).cwiseMin(sweep_bounds_).dot(travel);
}

double PathChecker::localRate(const Configuration& q, const Eigen::VectorXd& travel) const {
  return localRate(robot_.linkPoses(q), travel);
}

double PathChecker::sample(const Configuration& q, const Eigen::VectorXd& travel, double& rate) const {
  const std::vector<Eigen::Isometry3d> poses = robot_.linkPoses(q);  // once for both
  rate = localRate(poses, travel);
  return backend_.distanceAt(poses).distance;
}

bool PathChecker::segmentFree(const Configuration& a, const Configuration& b) const {
  if (stop_.shouldStop()) return false;  // not even the ends' distances once time is out
  return segmentFree(a, distance(a), b, distance(b));
}

bool PathChecker::segmentFree(const Configuration& a, double da, const Configuration& b, double db,
                              double clearance) const {
  return segmentKeeps(a, da, b, db, clearance, clearance);
}

bool PathChecker::segmentKeeps(const Configuration& a, double da, const Configuration& b, double db,
                               double sampled, double certified) const {
  if (!(certified <= sampled)) throw std::invalid_argument("PathChecker::segmentKeeps: certified > sampled");
  if (da <= sampled || db <= sampled || stop_.shouldStop()) return false;
  const Eigen::VectorXd travel = (b - a).cwiseAbs();
  const SegmentRates rates{sweep_bounds_.dot(travel), travel.sum()};
  // Level by level: every midpoint of one level before the next (bisection order); a wide
  // level's midpoints on the worker pool. The verdict is the one the pieces in order give.
  std::vector<Interval> level{{0.0, da, localRate(a, travel), 1.0, db, localRate(b, travel)}}, open;
  std::size_t evaluations = 0;
  while (!level.empty()) {
    open.clear();
    for (const Interval& piece : level) {
      if (piece.lowerBound(rates) > certified) continue;
      // A piece that sweeps less than the certification tolerance and is still unresolved
      // comes within that tolerance of the certified clearance: refuse it rather than refine
      // without end (a grazing segment otherwise costs sweep / distance evaluations).
      if (piece.rate(rates) * (piece.t1 - piece.t0) < kAbsTolerance) return false;
      if (++evaluations > kMaxEvaluationsPerSegment) return false;  // not certifiable: refuse
      if (outOfTime(evaluations)) return false;
      open.push_back(piece);
    }
    std::vector<Midpoint> mids(open.size());
    auto evaluate = [&](std::size_t i) {
      mids[i] =
          keptMidpoint(open[i], a, b, rates, sampled, certified, robot_, backend_,
                       [&](const std::vector<Eigen::Isometry3d>& poses) { return localRate(poses, travel); });
    };
    bool refused = false;
    if (open.size() >= kPiecesForWorkers) {  // the whole level: what is queried never depends on the threads
      WorkerPool::shared().forEach(open.size(), evaluate);
      for (const Midpoint& m : mids) refused = refused || m.distance <= sampled;
    } else {
      for (std::size_t i = 0; i < open.size() && !refused; ++i) {
        evaluate(i);
        refused = mids[i].distance <= sampled;
      }
    }
    if (refused) return false;
    level.clear();
    for (std::size_t i = 0; i < open.size(); ++i) {
      const Interval& piece = open[i];
      level.push_back({piece.t0, piece.d0, piece.s0, mids[i].t, mids[i].distance, mids[i].rate});
      level.push_back({mids[i].t, mids[i].distance, mids[i].rate, piece.t1, piece.d1, piece.s1});
    }
  }
  return true;
}

ContinuousDistance PathChecker::segmentDistance(const Configuration& a, const Configuration& b) const {
  return segmentDistance(a, distance(a), b, distance(b), std::numeric_limits<double>::infinity());
}

ContinuousDistance PathChecker::segmentDistance(const Configuration& a, double da, const Configuration& b,
                                                double db, double known_upper) const {
  const Eigen::VectorXd travel = (b - a).cwiseAbs();
  const SegmentRates rates{sweep_bounds_.dot(travel), travel.sum()};
  ContinuousDistance result;
  result.evaluations = 2;
  result.upper_bound = std::min(da, db);
  result.argmin = da <= db ? a : b;
  if (result.upper_bound <= 0.0) {
    result.lower_bound = result.upper_bound;
    return result;
  }
  // Best first: always refine the piece whose lower bound is least (branch and bound).
  auto looser = [&rates](const Interval& x, const Interval& y) {
    return x.lowerBound(rates) > y.lowerBound(rates);
  };
  std::priority_queue<Interval, std::vector<Interval>, decltype(looser)> pending(looser);
  pending.push({0.0, da, localRate(a, travel), 1.0, db, localRate(b, travel)});
  while (true) {
    const Interval piece = pending.top();
    const double bound = piece.lowerBound(rates);
    // Refining only matters below the least distance known anywhere (on this segment or,
    // for a path, elsewhere on it): stop within tolerance of that.
    const double target = std::min(result.upper_bound, known_upper);
    const double tolerance = std::max(kAbsTolerance, kRelTolerance * std::abs(target));
    // Done when the bound is within tolerance and, for a free segment, positive: a free
    // segment is never reported with a negative clearance.
    const bool settled = bound >= target - tolerance && bound > 0.0;
    if (settled || result.evaluations >= kMaxEvaluationsPerSegment || outOfTime(result.evaluations)) {
      result.lower_bound = std::min(bound, result.upper_bound);
      return result;
    }
    pending.pop();
    const double tm = 0.5 * (piece.t0 + piece.t1);
    const Configuration qm = a + tm * (b - a);
    double sm = 0.0;
    const double dm = sample(qm, travel, sm);
    ++result.evaluations;
    if (dm < result.upper_bound) {
      result.upper_bound = dm;
      result.argmin = qm;
    }
    if (dm <= 0.0) {
      result.lower_bound = dm;
      return result;
    }
    pending.push({piece.t0, piece.d0, piece.s0, tm, dm, sm});
    pending.push({tm, dm, sm, piece.t1, piece.d1, piece.s1});
  }
}

ContinuousDistance PathChecker::pathDistance(const Path& path) const {
  return pathDistance(path, std::numeric_limits<double>::infinity());
}

std::vector<double> PathChecker::pointDistances(const Path& path, std::vector<double> known) const {
  known.resize(path.size(), std::numeric_limits<double>::quiet_NaN());
  WorkerPool::shared().forEach(path.size(), [&](std::size_t k) {
    if (std::isnan(known[k])) known[k] = distance(path[k]);
  });
  return known;
}

ContinuousDistance PathChecker::pathDistance(const Path& path, double enough) const {
  if (path.empty()) throw std::invalid_argument("PathChecker::pathDistance: empty path");
  ContinuousDistance best;
  if (path.size() == 1) {
    best.lower_bound = best.upper_bound = distance(path.front());
    best.argmin = path.front();
    best.evaluations = 1;
    return best;
  }
  best.lower_bound = best.upper_bound = std::numeric_limits<double>::infinity();
  // Every vertex first: the least of them bounds how far any segment needs refining. The
  // segments then refine independently (on the worker pool), each to within tolerance of that
  // bound or of its own least distance: the answer is the same whatever the threads.
  const std::vector<double> distances = pointDistances(path, {});
  const double known_upper = std::min(enough, *std::min_element(distances.begin(), distances.end()));
  std::vector<ContinuousDistance> pieces(path.size() - 1);
  // Every segment, even past a collision: what a plan queries never depends on the threads.
  WorkerPool::shared().forEach(pieces.size(), [&](std::size_t k) {
    pieces[k] = segmentDistance(path[k], distances[k], path[k + 1], distances[k + 1], known_upper);
  });
  std::size_t evaluations = path.size();
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    evaluations += pieces[k].evaluations - 2;
    if (pieces[k].lower_bound < best.lower_bound) {
      best = std::move(pieces[k]);
      best.segment = k;
    }
    if (best.collides()) break;
  }
  best.evaluations = evaluations;
  return best;
}

bool PathChecker::pathFree(const Path& path, double clearance) const {
  return pathKeeps(path, clearance, clearance);
}

bool PathChecker::pathKeeps(const Path& path, double sampled, double certified) const {
  return pathKeepsFrom(path, sampled, certified, PathVerdict::kNone).keeps;
}

PathVerdict PathChecker::pathKeepsFrom(const Path& path, double sampled, double certified,
                                       std::size_t first) const {
  if (path.empty()) return {};
  for (const Configuration& q : path) {
    if (!robot_.withinLimits(q)) return {};
  }
  // A refusing point names a segment it ends; a single point has none.
  auto segmentEnding = [&](std::size_t k) {
    return path.size() >= 2 ? std::min(k, path.size() - 2) : PathVerdict::kNone;
  };
  const bool look_first = first != PathVerdict::kNone && first + 1 < path.size();
  std::vector<double> ends(path.size(), std::numeric_limits<double>::quiet_NaN());
  if (look_first) {
    ends[first] = distance(path[first]);
    ends[first + 1] = distance(path[first + 1]);
    if (!segmentKeeps(path[first], ends[first], path[first + 1], ends[first + 1], sampled, certified))
      return {false, first};
  }
  const std::vector<double> distances = pointDistances(path, std::move(ends));  // before any bisection
  for (std::size_t k = 0; k < path.size(); ++k) {
    if (distances[k] <= sampled) return {false, segmentEnding(k)};
  }
  // The segments on the worker pool, kSegmentsPerBatch at a time, stopping after a batch that
  // refuses: the verdict names the first refusing segment, as in order, and what is queried
  // never depends on the threads.
  const std::size_t segments = path.size() - 1;
  for (std::size_t begin = 0; begin < segments; begin += kSegmentsPerBatch) {
    const std::size_t count = std::min(kSegmentsPerBatch, segments - begin);
    std::vector<char> kept(count, 1);
    WorkerPool::shared().forEach(count, [&](std::size_t i) {
      const std::size_t k = begin + i;
      if (look_first && k == first) return;
      kept[i] = segmentKeeps(path[k], distances[k], path[k + 1], distances[k + 1], sampled, certified);
    });
    for (std::size_t i = 0; i < count; ++i) {
      if (!kept[i]) return {false, begin + i};
    }
  }
  return {true, PathVerdict::kNone};
}

}  // namespace varplan
