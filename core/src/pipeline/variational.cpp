#include "varplan/pipeline/variational.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "mesh_refinement.h"
#include "varplan/kit/parallel/worker_pool.h"
#include "varplan/plugin/path_utils.h"

namespace varplan {
namespace {

constexpr double kHessianStep = 1e-6;  // radians: central differences of the analytic gradient
/** Below this |P'| and |P''| the obstacle term cannot move the solution: skip its Hessian. */
constexpr double kNegligibleForce = 1e-12;

constexpr int kPushOutRounds = 4;           // the penalty weight grows 1000-fold at most
constexpr double kPushOutSatisfied = 0.95;  // of the clearance: close enough to stop pushing
constexpr int kPushOutIterations = 25;      // per round: continuation needs no round converged
/** With a clearance to keep, iterates may come this share closer than the path they start
 *  from: a path resting on its own floor cannot move at all (measured in docs/defaults.md). */
constexpr double kFloorSlack = 0.1;
/** Every distance an iterate's check samples stays above the floor; the continuous path is
 *  proved above this share of it. Proving the floor itself where a path rests just above it
 *  takes fine bisection: on the Panda the check was 77 % of a plan's time (docs/variational.md). */
constexpr double kCertifiedShareOfFloor = 0.75;
/** Mesh points refineNearObstacles may add, as a share of the mesh: bounds the relaxation's cost. */
constexpr double kMostAddedShare = 0.5;

/** Least distance at the interior mesh points and where the relaxation's forces act between
 *  them, the midpoints of the segments (fdeResidual); the ends are fixed, whatever they
 *  clear, and so are their segments' midpoints half a segment from them. */
double forcedClearance(const PathChecker& checker, const Path& path) {
  double least = std::numeric_limits<double>::infinity();
  for (std::size_t k = 1; k + 1 < path.size(); ++k) {
    least = std::min(least, checker.distance(path[k]));
    if (k + 2 < path.size()) least = std::min(least, checker.distance(0.5 * (path[k] + path[k + 1])));
  }
  return least;
}

/** The smooth penalty's first weight: a penetration of one reach weighs like the path's
 *  kinetic energy (L^2 / D, L the path length, D the largest sweep bound). */
double firstPenaltyWeight(const PathChecker& checker, const Path& path) {
  const Eigen::VectorXd sweep = checker.robot().sweepBounds();
  const double length = std::max(pathLength(path), 1e-9);
  const double reach = sweep.size() > 0 ? std::max(sweep.maxCoeff(), 1e-9) : 1.0;
  return length * length / reach;
}

/** Moves the mesh points within the clearance outward (see optimizePath); the path it starts
 *  from is certified above `floor`, every accepted iterate keeps its samples above `floor`
 *  and is certified above kCertifiedShareOfFloor of it (VariationalBvp::admissible). Each
 *  round first bisects the segments that dip between their mesh points
 *  (refineNearObstacles), so that the penalty acts there too. Returns the pushed path and
 *  its mesh. */
detail::MeshedPath pushOut(const PathChecker& checker, const Path& mesh_path, VariationalSettings settings,
                           BvpSolver& solver, const ParameterSet& solver_parameters,
                           const BvpOptions& options, double floor, int& iterations) {
  settings.potential = PotentialKind::Smooth;
  settings.smooth_margin = settings.clearance;
  settings.free_iterates = true;
  const double first_weight = firstPenaltyWeight(checker, mesh_path);
  const auto most_points =
      static_cast<std::size_t>(static_cast<double>(mesh_path.size()) * (1.0 + kMostAddedShare));
  detail::MeshedPath current{mesh_path, uniformParameters(mesh_path.size())};
  BvpOptions round_options = options;
  round_options.max_iterations = std::min(options.max_iterations, kPushOutIterations);
  double certified_least = floor;  // of the path as it stands
  for (int round = 0; round < kPushOutRounds; ++round) {
    current = detail::refineNearObstacles(checker, current, settings.clearance, most_points, certified_least);
    if (forcedClearance(checker, current.points) >= kPushOutSatisfied * settings.clearance) break;
    settings.smooth_weight = first_weight * std::pow(10.0, round);
    const VariationalBvp problem(checker, settings, current.mesh, floor);
    const BvpResult result =
        solver.solve(problem, problem.meshSolution(current.points), round_options, solver_parameters);
    iterations += result.iterations;
    if (result.iterations > 0) {
      current.points = problem.pathOf(result.Z);
      certified_least = kCertifiedShareOfFloor * floor;
    }
    if (result.stopped_by == BvpStop::TimeLimit || result.stopped_by == BvpStop::Cancelled) break;
  }
  return current;
}

/** The relaxation's floor: min(path clearance, peak-force distance) less the certification
 *  tolerance, and with a clearance to keep, less kFloorSlack of it. `clearance`: the path's
 *  certified least distance if known, else NaN. */
double relaxationFloor(const PathChecker& checker, const Path& path, double clearance,
                       const VariationalSettings& settings) {
  const double peak = peakForceDistance(settings.c2, settings.d0);
  if (std::isnan(clearance)) clearance = checker.pathDistance(path, peak).lower_bound;
  const double reference = std::min(clearance, peak);
  const double slack = settings.clearance > 0.0 ? kFloorSlack * reference : 0.0;
  return std::max(0.0, reference - slack - PathChecker::kAbsTolerance);
}

}  // namespace

PotentialValue paperPotential(double d, double c1, double c2, double d0) {
  if (d <= 0.0) return {c1, 0.0, 0.0};
  const double ratio = d / d0;
  const double p = c1 * std::exp(-c2 * ratio * ratio);
  const double slope = -2.0 * c2 * d / (d0 * d0);  // d/dd of the exponent
  return {p, p * slope, p * (slope * slope - 2.0 * c2 / (d0 * d0))};
}

PotentialValue smoothPenalty(double d, double weight, double margin) {
  if (d >= margin) return {0.0, 0.0, 0.0};
  if (d >= 0.0) {
    const double gap = margin - d;
    return {weight * gap * gap / (2.0 * margin), -weight * gap / margin, weight / margin};
  }
  return {weight * (0.5 * margin - d), -weight, 0.0};
}

double peakForceDistance(double c2, double d0) {
  return d0 / std::sqrt(2.0 * c2);
}

VariationalBvp::VariationalBvp(const PathChecker& checker, VariationalSettings settings, Eigen::VectorXd mesh,
                               double clearance_floor)
    : checker_(checker),
      settings_(std::move(settings)),
      mesh_(std::move(mesh)),
      dof_(checker.robot().dof()),
      clearance_floor_(clearance_floor) {
  if (settings_.weights.size() == 0) settings_.weights = Eigen::VectorXd::Ones(dof_);
  if (settings_.weights.size() != dof_ || (settings_.weights.array() <= 0.0).any()) {
    throw std::invalid_argument("VariationalBvp: one positive weight per joint is needed");
  }
  inverse_weights_ = settings_.weights.cwiseInverse();
}

PotentialValue VariationalBvp::potential(double d) const {
  if (settings_.potential == PotentialKind::Smooth) {
    return smoothPenalty(d, settings_.smooth_weight, settings_.smooth_margin);
  }
  return paperPotential(d, settings_.c1, settings_.c2, settings_.d0);
}

const DistanceResult* VariationalBvp::remembered(const Configuration& q) const {
  for (const Remembered& entry : memo_) {
    if (entry.q == q) return &entry.result;
  }
  return nullptr;
}

void VariationalBvp::remember(const Configuration& q, const DistanceResult& d) const {
  if (memo_.size() < static_cast<std::size_t>(mesh_.size())) {
    memo_.push_back({q, d});
  } else if (!memo_.empty()) {
    memo_[memo_next_] = {q, d};
    memo_next_ = (memo_next_ + 1) % memo_.size();
  }
}

DistanceResult VariationalBvp::distanceWithGradient(const Configuration& q) const {
  if (const DistanceResult* known = remembered(q)) return *known;
  DistanceResult d = checker_.backend().distance(q, true);
  remember(q, d);
  return d;
}

std::vector<Eigen::VectorXd> VariationalBvp::rhsAt(const std::vector<Eigen::VectorXd>& states) const {
  std::vector<std::size_t> missing;  // the states whose distance the memo lacks
  for (std::size_t k = 0; k < states.size(); ++k) {
    if (!remembered(states[k].head(dof_))) missing.push_back(k);
  }
  std::vector<DistanceResult> found(missing.size());
  WorkerPool::shared().forEach(missing.size(), [&](std::size_t i) {
    found[i] = checker_.backend().distance(states[missing[i]].head(dof_), true);
  });
  for (std::size_t i = 0; i < missing.size(); ++i) {
    if (!remembered(states[missing[i]].head(dof_))) remember(states[missing[i]].head(dof_), found[i]);
  }
  std::vector<Eigen::VectorXd> out;
  out.reserve(states.size());
  for (const Eigen::VectorXd& z : states) out.push_back(rhs(z));
  return out;
}

Eigen::VectorXd VariationalBvp::potentialGradient(const Configuration& q) const {
  const DistanceResult d = distanceWithGradient(q);
  const PotentialValue p = potential(d.distance);
  return p.first * d.gradient;
}

Eigen::VectorXd VariationalBvp::rhs(const Eigen::VectorXd& z) const {
  Eigen::VectorXd g(2 * dof_);
  g.head(dof_) = z.tail(dof_);
  g.tail(dof_) = -sign() * inverse_weights_.cwiseProduct(potentialGradient(z.head(dof_)));
  return g;
}

Eigen::MatrixXd VariationalBvp::rhsJacobian(const Eigen::VectorXd& z) const {
  Eigen::MatrixXd G = Eigen::MatrixXd::Zero(2 * dof_, 2 * dof_);
  G.topRightCorner(dof_, dof_).setIdentity();
  const Configuration q = z.head(dof_);
  const DistanceResult d = distanceWithGradient(q);
  const PotentialValue p = potential(d.distance);
  if (std::abs(p.first) < kNegligibleForce && std::abs(p.second) < kNegligibleForce) return G;
  Eigen::MatrixXd hessian = p.second * d.gradient * d.gradient.transpose();
  if (p.first != 0.0 && settings_.hessian == HessianKind::FiniteDifferences) {
    Eigen::MatrixXd distance_hessian(dof_, dof_);
    for (int j = 0; j < dof_; ++j) {
      Configuration plus = q, minus = q;
      plus[j] += kHessianStep;
      minus[j] -= kHessianStep;
      distance_hessian.col(j) = (checker_.backend().distance(plus, true).gradient -
                                 checker_.backend().distance(minus, true).gradient) /
                                (2.0 * kHessianStep);
    }
    hessian += p.first * 0.5 * (distance_hessian + distance_hessian.transpose());
  }
  G.bottomLeftCorner(dof_, dof_) = -sign() * inverse_weights_.asDiagonal() * hessian;
  return G;
}

std::vector<int> VariationalBvp::fixedAtStart() const {
  std::vector<int> fixed(static_cast<std::size_t>(dof_));
  for (int j = 0; j < dof_; ++j) fixed[j] = j;  // q(0) = start (eq. 17); Y(0) is free
  return fixed;
}

std::vector<int> VariationalBvp::fixedAtEnd() const {
  return fixedAtStart();
}  // q(1) = goal (eq. 18)

Path VariationalBvp::pathOf(const Eigen::MatrixXd& Z) const {
  Path path;
  path.reserve(static_cast<std::size_t>(Z.cols()));
  for (Eigen::Index k = 0; k < Z.cols(); ++k) path.push_back(Z.col(k).head(dof_));
  return path;
}

bool VariationalBvp::admissible(const Eigen::MatrixXd& Z) const {
  if (!settings_.free_iterates) return Z.allFinite();
  const PathVerdict verdict = checker_.pathKeepsFrom(
      pathOf(Z), clearance_floor_, kCertifiedShareOfFloor * clearance_floor_, refused_segment_);
  if (!verdict.keeps && verdict.refused_segment != PathVerdict::kNone)
    refused_segment_ = verdict.refused_segment;
  return verdict.keeps;
}

void VariationalBvp::project(Eigen::MatrixXd& Z) const {
  for (int j = 0; j < dof_; ++j) {
    const JointLimit limit = checker_.robot().jointLimit(j);
    Z.row(j) = Z.row(j).cwiseMax(limit.lower).cwiseMin(limit.upper);
  }
}

Eigen::MatrixXd VariationalBvp::meshSolution(const Path& path) const {
  const auto m = static_cast<Eigen::Index>(path.size());
  if (m != mesh_.size())
    throw std::invalid_argument("VariationalBvp::meshSolution: path and mesh sizes differ");
  Eigen::MatrixXd Z(2 * dof_, m);
  for (Eigen::Index k = 0; k < m; ++k) {
    const Eigen::Index a = std::max<Eigen::Index>(k - 1, 0), b = std::min<Eigen::Index>(k + 1, m - 1);
    Z.col(k).head(dof_) = path[static_cast<std::size_t>(k)];
    Z.col(k).tail(dof_) =
        (path[static_cast<std::size_t>(b)] - path[static_cast<std::size_t>(a)]) / (mesh_[b] - mesh_[a]);
  }
  return Z;
}

OptimizationOutcome optimizePath(const PathChecker& checker, const Path& seed,
                                 const VariationalSettings& settings, BvpSolver& solver,
                                 const ParameterSet& solver_parameters, BvpOptions options,
                                 bool record_history) {
  Path mesh_path = seed;
  if (settings.mesh_points > 0 && static_cast<std::size_t>(settings.mesh_points) != seed.size()) {
    mesh_path = resamplePath(seed, static_cast<std::size_t>(settings.mesh_points));
  }
  // Resampled onto the seed's own segments, the mesh path is the same curve as the seed.
  double clearance =
      mesh_path.size() >= seed.size() ? settings.seed_clearance : std::numeric_limits<double>::quiet_NaN();
  OptimizationOutcome outcome;
  Eigen::VectorXd mesh = uniformParameters(mesh_path.size());
  if (settings.clearance > 0.0) {
    if (std::isnan(clearance)) clearance = checker.pathDistance(mesh_path).lower_bound;
    const double seed_floor = std::max(0.0, clearance - PathChecker::kAbsTolerance);
    detail::MeshedPath pushed = pushOut(checker, mesh_path, settings, solver, solver_parameters, options,
                                        seed_floor, outcome.push_out_iterations);
    mesh_path = std::move(pushed.points);
    mesh = std::move(pushed.mesh);
    if (outcome.push_out_iterations > 0) clearance = std::numeric_limits<double>::quiet_NaN();
  }
  const VariationalBvp problem(checker, settings, mesh,
                               relaxationFloor(checker, mesh_path, clearance, settings));
  if (record_history) {
    auto user = options.on_iterate;
    options.on_iterate = [&outcome, &problem, user](int iteration, const Eigen::MatrixXd& Z) {
      outcome.history.push_back(problem.pathOf(Z));
      if (user) user(iteration, Z);
    };
  }
  outcome.solver = solver.solve(problem, problem.meshSolution(mesh_path), options, solver_parameters);
  outcome.path = problem.pathOf(outcome.solver.Z);
  return outcome;
}

}  // namespace varplan

namespace varplan {

GuessOutcome optimizeFromGuess(const PathChecker& checker, const Path& guess, VariationalSettings settings,
                               BvpSolver& solver, const ParameterSet& solver_parameters, BvpOptions options,
                               int rounds, bool record_history) {
  Path mesh_path = guess;
  if (settings.mesh_points > 0 && static_cast<std::size_t>(settings.mesh_points) != guess.size()) {
    mesh_path = resamplePath(guess, static_cast<std::size_t>(settings.mesh_points));
  }
  const Eigen::VectorXd sweep = checker.robot().sweepBounds();
  double largest_step = 0.0;
  for (std::size_t k = 0; k + 1 < mesh_path.size(); ++k) {
    largest_step = std::max(largest_step, sweep.dot((mesh_path[k + 1] - mesh_path[k]).cwiseAbs()));
  }
  settings.potential = PotentialKind::Smooth;
  settings.smooth_margin = std::max(settings.d0, largest_step);
  settings.free_iterates = false;
  // Out of a collision the way is found by the distance's curvature, P' hess d: with the
  // Gauss-Newton form alone the six-link straight guess still collided after 8 rounds.
  settings.hessian = HessianKind::FiniteDifferences;
  const double first_weight = firstPenaltyWeight(checker, mesh_path);

  GuessOutcome outcome;
  outcome.margin = settings.smooth_margin;
  const Eigen::VectorXd mesh = uniformParameters(mesh_path.size());
  Path current = mesh_path;
  for (int round = 0; round < rounds; ++round) {
    settings.smooth_weight = first_weight * std::pow(10.0, round);
    const VariationalBvp problem(checker, settings, mesh);
    BvpOptions round_options = options;
    if (record_history) {
      auto user = options.on_iterate;
      round_options.on_iterate = [&outcome, &problem, user](int iteration, const Eigen::MatrixXd& Z) {
        outcome.last.history.push_back(problem.pathOf(Z));
        if (user) user(iteration, Z);
      };
    }
    outcome.last.solver =
        solver.solve(problem, problem.meshSolution(current), round_options, solver_parameters);
    outcome.last.path = problem.pathOf(outcome.last.solver.Z);
    current = outcome.last.path;
    outcome.rounds = round + 1;
    outcome.iterations += outcome.last.solver.iterations;
    outcome.certified = checker.pathFree(current);
    if (outcome.certified) break;
    if (outcome.last.solver.stopped_by == BvpStop::TimeLimit ||
        outcome.last.solver.stopped_by == BvpStop::Cancelled)
      break;
  }
  return outcome;
}

}  // namespace varplan
