#include "shortcut_shortener.h"

#include <algorithm>
#include <random>

#include "varplan/plugin/path_utils.h"

namespace varplan::shortcut {
namespace {

constexpr std::int64_t kDefaultMaxFailures = 0;  // 0: derived from the path (see shortcutParameters)
constexpr double kCertifiedShare = 0.9;          // of the clearance a new segment keeps, proved
constexpr double kMinGain = 1e-3;                // a shortcut must save this share of the path's length

/** The path with each vertex's clearance, so that tests of new segments reuse them. */
struct Vertices {
  Path q;
  std::vector<double> d;
};

class Shortcutter {
 public:
  Shortcutter(const ShortenerRequest& request, ShortenerResult& result)
      : request_(request),
        checker_(request.checker),
        result_(result),
        rng_(request.rng_seed),
        floor_(request.parameters.getDouble("min_clearance_ratio") *
               request.checker.robot().sweepBounds().maxCoeff()) {
    for (const Configuration& q : request.path) {
      path_.q.push_back(q);
      path_.d.push_back(checker_.distance(q));
    }
  }

  Path run() {
    reduceVertices();
    randomShortcuts();
    reduceVertices();
    return path_.q;
  }

 private:
  /** Whether a segment from vertex-like points a to b may replace what lies between them. */
  bool acceptable(const Configuration& a, double da, const Configuration& b, double db, std::size_t first,
                  std::size_t last) {
    ++result_.tried;
    double replaced = std::min(da, db);
    for (std::size_t k = first; k <= last && k < path_.d.size(); ++k)
      replaced = std::min(replaced, path_.d[k]);
    // Never below the floor: a shortcut that grazes an obstacle is unsafe, and certifying it
    // costs ever finer bisection (an SBL seed shortened to contact took 30 s on six links).
    const double keep = std::max(std::min(request_.clearance, replaced), floor_);
    // Proving a segment that keeps `keep` by a hair costs sweep / hair evaluations: every
    // sample keeps it, the proof asks for a share of it (never below the floor).
    return checker_.segmentKeeps(a, da, b, db, keep, std::max(kCertifiedShare * keep, floor_));
  }

  /** From each vertex, the farthest later vertex it reaches in a straight certified segment. */
  void reduceVertices() {
    Vertices out{{path_.q.front()}, {path_.d.front()}};
    for (std::size_t i = 0; i + 1 < path_.q.size() && !request_.termination.shouldStop();) {
      std::size_t j = path_.q.size() - 1;
      while (j > i + 1 && !acceptable(path_.q[i], path_.d[i], path_.q[j], path_.d[j], i + 1, j - 1)) --j;
      if (j > i + 1) ++result_.accepted;
      out.q.push_back(path_.q[j]);
      out.d.push_back(path_.d[j]);
      i = j;
    }
    if (out.q.back() == path_.q.back()) path_ = std::move(out);  // a stop midway keeps the old path
  }

  /** One random shortcut between two points along the path; true if it was taken. */
  bool tryOne() {
    const std::vector<double> cumulative = cumulativeLengths(path_.q);
    std::uniform_real_distribution<double> pick(0.0, cumulative.back());
    double s1 = pick(rng_), s2 = pick(rng_);
    if (s1 > s2) std::swap(s1, s2);
    const PathPoint a = pointAtLength(path_.q, cumulative, s1), b = pointAtLength(path_.q, cumulative, s2);
    if (a.segment == b.segment) return false;  // inside one straight segment: nothing to gain
    // Worth a certified check only if it saves a noticeable share of the path.
    const double along = s2 - s1, straight = (b.q - a.q).norm();
    if (along - straight < kMinGain * cumulative.back()) return false;
    const double da = checker_.distance(a.q), db = checker_.distance(b.q);
    if (!(da > 0.0 && db > 0.0) || !acceptable(a.q, da, b.q, db, a.segment + 1, b.segment)) return false;
    Vertices out;
    for (std::size_t k = 0; k <= a.segment; ++k) out.q.push_back(path_.q[k]), out.d.push_back(path_.d[k]);
    out.q.push_back(a.q), out.d.push_back(da);
    out.q.push_back(b.q), out.d.push_back(db);
    for (std::size_t k = b.segment + 1; k < path_.q.size(); ++k)
      out.q.push_back(path_.q[k]), out.d.push_back(path_.d[k]);
    path_ = std::move(out);
    ++result_.accepted;
    return true;
  }

  void randomShortcuts() {
    const std::int64_t asked = request_.parameters.getInt("max_failures");
    const std::size_t limit =
        asked > 0 ? std::size_t(asked) : std::max<std::size_t>(100, 10 * path_.q.size());
    for (std::size_t failures = 0;
         failures < limit && path_.q.size() > 2 && !request_.termination.shouldStop();) {
      failures = tryOne() ? 0 : failures + 1;
    }
  }

  const ShortenerRequest& request_;
  const PathChecker& checker_;
  ShortenerResult& result_;
  std::mt19937_64 rng_;
  double floor_;  ///< the least clearance any new segment keeps (world units)
  Vertices path_;
};

}  // namespace

std::vector<ParameterSpec> shortcutParameters() {
  return {
      ParameterSpec{"max_failures", kDefaultMaxFailures,
                    "random shortcuts that may fail in a row before it stops; 0: max(100, 10 x path points)"}
          .atLeast(0)
          .atMost(100000000),
      ParameterSpec{"min_clearance_ratio", 1e-3,
                    "every new segment keeps at least this times the robot's reach (its largest sweep bound) "
                    "from obstacles, whatever the requested clearance"}
          .atLeast(0.0)
          .atMost(1.0),
      ParameterSpec{"time_limit", 5.0,
                    "seconds for the whole stage (a safety net: the failure budget ends it)"}
          .greaterThan(0.0)
          .atMost(86400.0)};
}

ShortenerResult ShortcutShortener::doShorten(const ShortenerRequest& request) {
  ShortenerResult result;
  const Termination termination =
      request.termination.withDeadline(request.parameters.getDouble("time_limit"));
  const PathChecker checker = request.checker.withStop(termination);
  const ShortenerRequest limited{checker,          request.path, request.parameters,
                                 request.rng_seed, termination,  request.clearance};
  result.path = Shortcutter(limited, result).run();
  return result;
}

}  // namespace varplan::shortcut
