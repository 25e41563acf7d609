#include "sbl_planner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "density_grid.h"
#include "varplan/plugin/errors.h"

namespace varplan::sbl {
namespace {

constexpr std::int64_t kDefaultMaxMilestones = 20000;            // n: the contract's example value
constexpr double kMaxMilestoneBytes = 2048.0 * 1024.0 * 1024.0;  // the trees at their budget, at most
// 30 degrees: with 15 the trees of 10-DOF chains rarely came within rho of each other
// (SBL found paths for 5 and 6 of 8 seeds on the bundled 8- and 10-DOF cases, 8 of 8 with 30).
constexpr double kDefaultRho = 30.0 * std::numbers::pi / 180.0;
constexpr int kSampleAttempts = 5;                        // retries with radius rho/k, k = 1..5
constexpr std::int64_t kExpansionsPerMilestone = 10;      // expansions allowed per milestone of the budget
constexpr double kUnboundedHalfRange = std::numbers::pi;  // unbounded joints sampled in [-180, 180] deg
constexpr int kProjectedJoints = 2;
// The density grid projects on two joints: the two that sweep the most (the proximal
// joints of a chain), as in the paper. A grid that never looks at the other joints lets
// the trees crowd along them: a UR5 whose start and goal sit at opposite ends of the
// wrist's range found no seed in 7 of 26 MotionBenchMaker runs (13 problems, 2 seeds).
// So once the trees have 2000 milestones and have not met, the grid changes every 200
// milestones, alternately to a random pair of joints and back: 26 of 26 then, while the
// bundled planar cases, which mostly meet before 2000, keep their seeds (80 of 80 runs).
constexpr std::int64_t kFirstReprojection = 2000;  // milestones before the grid first changes
constexpr std::int64_t kReprojectEvery = 200;      // milestones between two changes of the grid
constexpr std::int64_t kProgressEvery = 4096;      // expansions between two progress reports

struct Milestone {
  Configuration q;
  double distance;  ///< clearance at q, reused by the edge checks
  int tree;         ///< 0: rooted at start, 1: rooted at goal
  int parent = -1;
  bool edge_checked = false;  ///< the edge to the parent is certified free
  std::vector<int> children;
};

/** One SBL search; every random draw comes from one generator seeded by rng_seed. */
class Search {
 public:
  Search(const SeedPlannerRequest& request, SblPlanner::Statistics& statistics)
      : request_(request),
        statistics_(statistics),
        checker_(request.checker),
        robot_(request.checker.robot()),
        rng_(request.rng_seed),
        rho_(request.parameters.getDouble("rho")),
        max_milestones_(request.parameters.getInt("max_milestones")),
        cell_bridges_(request.parameters.getString("connect") == "rho_or_cell"),
        widest_joints_(projectionJoints(robot_)),
        grids_{DensityGrid(widest_joints_, rho_), DensityGrid(widest_joints_, rho_)} {}

  SeedResult run() {
    add(request_.start, checker_.distance(request_.start), 0, -1);
    add(request_.goal, checker_.distance(request_.goal), 1, -1);
    if (maxNorm(request_.start, request_.goal) < rho_ && tryBridge(0, 1)) return found();
    const std::int64_t expansion_budget = kExpansionsPerMilestone * max_milestones_;
    for (std::int64_t expansion = 0;; ++expansion) {
      if (request_.termination.cancelled()) return stopped(SeedStatus::Cancelled, "cancelled");
      if (request_.termination.timedOut()) return stopped(SeedStatus::TimeLimit, "time limit reached");
      if (static_cast<std::int64_t>(nodes_.size()) >= max_milestones_ || expansion >= expansion_budget) {
        return stopped(SeedStatus::MilestoneLimit,
                       "no path within " + std::to_string(nodes_.size()) + " milestones");
      }
      ++statistics_.expansions;
      if (request_.on_progress && expansion % kProgressEvery == 0) request_.on_progress(nodes_.size());
      if (static_cast<std::int64_t>(nodes_.size()) >= next_reprojection_) {
        next_reprojection_ = static_cast<std::int64_t>(nodes_.size()) + kReprojectEvery;
        reproject();
      }
      const int tree = static_cast<int>(expansion % 2);
      const int fresh = expand(tree);
      if (fresh < 0) continue;
      const int other = bridgeCandidate(fresh);
      if (other >= 0 && tryBridge(fresh, other)) return found();
    }
  }

 private:
  static double maxNorm(const Configuration& a, const Configuration& b) {
    return (a - b).cwiseAbs().maxCoeff();
  }

  int add(const Configuration& q, double distance, int tree, int parent) {
    const int index = static_cast<int>(nodes_.size());
    nodes_.push_back({q, distance, tree, parent, false, {}});
    if (parent >= 0) nodes_[parent].children.push_back(index);
    grids_[tree].insert(index, q);
    return index;
  }

  /** Rebuilds both grids on the next projection: a random pair of joints after the
   *  widest-sweeping pair, that pair after a random one. */
  void reproject() {
    const int n = robot_.dof();
    if (n <= kProjectedJoints) return;
    std::vector<int> joints = widest_joints_;
    if (++reprojections_ % 2 == 1) {
      joints.resize(static_cast<std::size_t>(n));
      for (int j = 0; j < n; ++j) joints[j] = j;
      for (int k = 0; k < kProjectedJoints; ++k) {  // a partial Fisher-Yates shuffle
        std::swap(joints[k], joints[k + std::uniform_int_distribution<int>(0, n - 1 - k)(rng_)]);
      }
      joints.resize(kProjectedJoints);
      std::sort(joints.begin(), joints.end());
    }
    for (auto& grid : grids_) grid = DensityGrid(joints, rho_);
    for (std::size_t k = 0; k < nodes_.size(); ++k)
      grids_[nodes_[k].tree].insert(static_cast<int>(k), nodes_[k].q);
  }

  /** A collision-free sample within rho of a density-selected milestone, or -1. */
  int expand(int tree) {
    const int from = grids_[tree].select(rng_);
    const Configuration& centre = nodes_[from].q;
    for (int attempt = 1; attempt <= kSampleAttempts; ++attempt) {
      const double radius = rho_ / attempt;
      Configuration q(centre.size());
      for (int j = 0; j < robot_.dof(); ++j) {
        const JointLimit limit = robot_.jointLimit(j);
        const double lower = std::isfinite(limit.lower) ? limit.lower : -kUnboundedHalfRange;
        const double upper = std::isfinite(limit.upper) ? limit.upper : kUnboundedHalfRange;
        const double lo = std::max(lower, centre[j] - radius), hi = std::min(upper, centre[j] + radius);
        q[j] = lo < hi ? std::uniform_real_distribution<double>(lo, hi)(rng_) : lo;
      }
      const double distance = checker_.distance(q);
      if (distance > 0.0 && robot_.withinLimits(q)) return add(q, distance, tree, from);
    }
    return -1;
  }

  /** The other tree's milestone to bridge a new milestone to, or -1: the nearest if within
   *  rho (the paper's rule), else (connect: rho_or_cell) the nearest of those that share its
   *  density-grid cell.
   *  In many joints two trees rarely come within rho in every joint at once; sharing a cell
   *  of the projection, as OMPL's SBL connects, happens often, and the lazy check refutes a
   *  bad bridge at the cost of a few distance queries (docs/sbl.md). */
  int bridgeCandidate(int fresh) const {
    const Configuration& q = nodes_[fresh].q;
    const auto [nearest_other, gap] = nearest(q, 1 - nodes_[fresh].tree);
    if (gap < rho_) return nearest_other;
    if (!cell_bridges_) return -1;
    int best = -1;
    double best_gap = std::numeric_limits<double>::infinity();
    for (int k : grids_[1 - nodes_[fresh].tree].cellOf(q)) {
      const double candidate_gap = maxNorm(q, nodes_[k].q);
      if (candidate_gap < best_gap) {
        best_gap = candidate_gap;
        best = k;
      }
    }
    return best;
  }

  std::pair<int, double> nearest(const Configuration& q, int tree) const {
    int best = -1;
    double best_gap = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < nodes_.size(); ++k) {
      if (nodes_[k].tree != tree) continue;
      const double gap = maxNorm(q, nodes_[k].q);
      if (gap < best_gap) {
        best_gap = gap;
        best = static_cast<int>(k);
      }
    }
    return {best, best_gap};
  }

  /** Milestones from a node up to its tree's root. */
  std::vector<int> toRoot(int node) const {
    std::vector<int> chain;
    for (int k = node; k >= 0; k = nodes_[k].parent) chain.push_back(k);
    return chain;
  }

  /** An edge of the candidate path: `child` holds the flag of its edge to `parent`,
   *  except the bridge (child = -1), whose flag is bridge_checked_. */
  struct Edge {
    int a, b, child;
  };

  bool edgeChecked(const Edge& e) const {
    return e.child < 0 ? bridge_checked_ : nodes_[e.child].edge_checked;
  }
  void markChecked(const Edge& e) {
    if (e.child < 0) {
      bridge_checked_ = true;
    } else {
      nodes_[e.child].edge_checked = true;
    }
  }

  /** Tests the start-to-goal path through the bridge x-y lazily; true if all of it is certified. */
  bool tryBridge(int x, int y) {
    const int s = nodes_[x].tree == 0 ? x : y;
    const int g = s == x ? y : x;
    bridge_checked_ = false;
    std::vector<Edge> edges;
    const std::vector<int> up_s = toRoot(s), up_g = toRoot(g);
    for (std::size_t k = up_s.size() - 1; k > 0; --k) edges.push_back({up_s[k], up_s[k - 1], up_s[k - 1]});
    edges.push_back({s, g, -1});
    for (std::size_t k = 0; k + 1 < up_g.size(); ++k) edges.push_back({up_g[k], up_g[k + 1], up_g[k]});
    ++statistics_.bridges_tested;
    // Midpoints first, over the whole path: most likely to collide, cheapest to test.
    for (const Edge& e : edges) {
      if (edgeChecked(e)) continue;
      if (checker_.distance(0.5 * (nodes_[e.a].q + nodes_[e.b].q)) <= 0.0) return reject(e, s, g);
    }
    for (const Edge& e : edges) {
      if (edgeChecked(e)) continue;
      // One edge can take long to certify; stop between edges so that the run loop
      // reports the time limit near when it passes.
      if (request_.termination.timedOut() || request_.termination.cancelled()) return false;
      if (!checker_.segmentFree(nodes_[e.a].q, nodes_[e.a].distance, nodes_[e.b].q, nodes_[e.b].distance)) {
        return reject(e, s, g);
      }
      markChecked(e);
    }
    path_ = up_s;
    std::reverse(path_.begin(), path_.end());
    path_.insert(path_.end(), up_g.begin(), up_g.end());
    return true;
  }

  /** Removes a colliding edge; a cut-off subtree goes to the other tree through the bridge. */
  bool reject(const Edge& e, int s, int g) {
    ++statistics_.edges_removed;
    if (e.child < 0) return false;  // the bridge itself: nothing to undo
    const int cut = e.child;
    const int tree = nodes_[cut].tree;
    const int end = tree == 0 ? s : g;     // the bridge end inside the cut subtree
    const int anchor = tree == 0 ? g : s;  // its new parent in the other tree
    auto& siblings = nodes_[nodes_[cut].parent].children;
    siblings.erase(std::find(siblings.begin(), siblings.end(), cut));
    // Reverse the chain cut -> ... -> end so that the subtree hangs from `end`.
    std::vector<int> chain = toRoot(end);  // end, ..., cut, (then the old ancestors)
    chain.resize(static_cast<std::size_t>(std::find(chain.begin(), chain.end(), cut) - chain.begin()) + 1);
    std::vector<bool> flags(chain.size());
    for (std::size_t k = 0; k < chain.size(); ++k) flags[k] = nodes_[chain[k]].edge_checked;
    for (std::size_t k = chain.size() - 1; k > 0; --k) {
      const int lower = chain[k - 1], upper = chain[k];  // upper was lower's parent
      auto& kids = nodes_[upper].children;
      kids.erase(std::find(kids.begin(), kids.end(), lower));
      nodes_[lower].children.push_back(upper);
      nodes_[upper].parent = lower;
      nodes_[upper].edge_checked = flags[k - 1];
    }
    nodes_[end].parent = anchor;
    nodes_[end].edge_checked = bridge_checked_;
    nodes_[anchor].children.push_back(end);
    moveSubtree(end, 1 - tree);
    ++statistics_.subtrees_moved;
    return false;
  }

  void moveSubtree(int root, int tree) {
    std::vector<int> pending{root};
    while (!pending.empty()) {
      const int k = pending.back();
      pending.pop_back();
      grids_[nodes_[k].tree].erase(k, nodes_[k].q);
      nodes_[k].tree = tree;
      grids_[tree].insert(k, nodes_[k].q);
      pending.insert(pending.end(), nodes_[k].children.begin(), nodes_[k].children.end());
    }
  }

  SeedResult found() {
    SeedResult result = stopped(SeedStatus::Found, "");
    for (int k : path_) result.path.push_back(nodes_[k].q);
    result.path.front() = request_.start;
    result.path.back() = request_.goal;
    result.message = std::to_string(result.path.size()) + " milestones on the path, " +
                     std::to_string(statistics_.bridges_tested) + " bridges tested, " +
                     std::to_string(statistics_.edges_removed) + " edges removed";
    return result;
  }

  SeedResult stopped(SeedStatus status, std::string message) const {
    statistics_.milestones = nodes_.size();
    SeedResult result;
    result.status = status;
    result.message = std::move(message);
    result.milestones = nodes_.size();
    result.iterations = statistics_.expansions;
    return result;
  }

  const SeedPlannerRequest& request_;
  SblPlanner::Statistics& statistics_;
  const PathChecker& checker_;
  const RobotModel& robot_;
  std::mt19937_64 rng_;
  double rho_;
  std::int64_t max_milestones_;
  bool cell_bridges_;               ///< also bridge through a shared grid cell (connect: rho_or_cell)
  std::vector<int> widest_joints_;  ///< the paper's projection: the two joints that sweep the most
  DensityGrid grids_[2];
  std::vector<Milestone> nodes_;
  std::vector<int> path_;
  bool bridge_checked_ = false;
  std::int64_t next_reprojection_ = kFirstReprojection;
  int reprojections_ = 0;
};

}  // namespace

std::vector<ParameterSpec> sblParameters() {
  return {ParameterSpec{"max_milestones", kDefaultMaxMilestones,
                        "n: the most milestones both trees may hold together"}
              .atLeast(2)
              .atMost(10000000),
          ParameterSpec{"rho", kDefaultRho, "distance threshold (max norm over joints), in angle_unit",
                        ParameterUnit::Angle}
              .greaterThan(0.0),
          ParameterSpec{"connect", std::string("rho_or_cell"),
                        "bridge to the other tree's nearest milestone if within rho (rho: the paper's "
                        "rule), else also to the nearest sharing the new milestone's grid cell"}
              .oneOf({"rho", "rho_or_cell"})};
}

std::vector<int> projectionJoints(const RobotModel& robot) {
  const Eigen::VectorXd sweep = robot.sweepBounds();
  std::vector<int> joints(static_cast<std::size_t>(robot.dof()));
  for (int j = 0; j < robot.dof(); ++j) joints[j] = j;
  std::stable_sort(joints.begin(), joints.end(), [&sweep](int a, int b) { return sweep[a] > sweep[b]; });
  joints.resize(std::min<std::size_t>(joints.size(), kProjectedJoints));
  std::sort(joints.begin(), joints.end());
  return joints;
}

namespace {

/** The milestones' memory at the budget, estimated (each: its configuration, its node with a
 *  child list, its grid entry) and refused above kMaxMilestoneBytes before the search starts. */
void requireMilestonesFit(const SeedPlannerRequest& request) {
  const double per_milestone = 8.0 * double(request.start.size()) + 160.0;
  const double bytes = per_milestone * double(request.parameters.getInt("max_milestones"));
  if (bytes <= kMaxMilestoneBytes) return;
  throw InputError(request.parameters.where("max_milestones"),
                   "the milestones would need about " + std::to_string(std::llround(bytes / (1 << 20))) +
                       " MiB for " + std::to_string(request.start.size()) + " joints; the limit is " +
                       std::to_string(std::llround(kMaxMilestoneBytes / (1 << 20))) + " MiB");
}

}  // namespace

SeedResult SblPlanner::doPlan(const SeedPlannerRequest& request) {
  requireMilestonesFit(request);
  statistics_ = {};
  return Search(request, statistics_).run();
}

}  // namespace varplan::sbl
