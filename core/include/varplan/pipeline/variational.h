#pragma once
/** \file
 * \brief The variational formulation of Dasgupta, Gupta and Singla (Sections 3 and 4).
 *
 * L = K - P, K = 1/2 q'^T W q' (eq. 5), P(q) = c1 exp(-c2 (d/d0)^2) outside obstacles
 * and c1 inside (eq. 6). Its Euler-Lagrange equation W q'' = -dP/dq (eq. 7) becomes the
 * first-order system z = (q, Y), dz/du = (Y, -W^-1 dP/dq) (eqs. 8-9). The `penalty`
 * formulation is the minimiser of the integral of K + P instead: W q'' = +dP/dq.
 */
#include <limits>
#include <vector>

#include "varplan/pipeline/method.h"

#include "varplan/plugin/boundary_value_problem.h"
#include "varplan/plugin/path_checker.h"

namespace varplan {

/** \brief P(d) and its first two derivatives with respect to d. */
struct PotentialValue {
  double value;
  double first;
  double second;
};

/** \brief Eq. (6): c1 for d <= 0 (in collision, zero derivatives), else c1 exp(-c2 (d/d0)^2). */
PotentialValue paperPotential(double d, double c1, double c2, double d0);

/** \brief A C1 penalty of penetration: 0 beyond the margin m, w (m - d)^2 / (2 m) within
 *  it, and w (m/2 - d) inside obstacles (d < 0), so that it grows linearly with depth and
 *  its slope -w is continuous across the boundary. */
PotentialValue smoothPenalty(double d, double weight, double margin);

struct VariationalSettings {
  double c1 = 1.0e30;
  double c2 = 1.0;
  double d0 = 0.1;
  PotentialKind potential = PotentialKind::Paper;
  double smooth_weight = 1.0;  ///< w of smoothPenalty (set per round by optimizeFromGuess)
  double smooth_margin = 0.1;  ///< m of smoothPenalty
  Eigen::VectorXd weights;     ///< diagonal of W (size dof)
  Formulation formulation = Formulation::Paper;
  HessianKind hessian = HessianKind::FiniteDifferences;
  int mesh_points = 0;  ///< 0: the seed's points
  /** World units: optimizePath() first pushes the points within it outward (0: no push-out). */
  double clearance = 0.0;
  /** The seed's certified least distance when the caller has it (PathSummary::min_distance),
   *  so that optimizePath() need not measure it again; NaN: measured there. */
  double seed_clearance = std::numeric_limits<double>::quiet_NaN();
  /** Iterates must stay certified free above the floor; false lets the smooth penalty start
   *  from a colliding guess (optimizeFromGuess). */
  bool free_iterates = true;
};

/** \brief d at which the repulsion |P'(d)| of eq. (6) is largest: d0 / sqrt(2 c2). Closer to
 *  an obstacle the force fades to zero at contact, where P is flat at its maximum c1. */
double peakForceDistance(double c2, double d0);

/** \brief The BVP of eqs. (8)-(9) with q fixed at both ends (eqs. 17-18); every iterate must
 *  keep the whole continuous path within the limits and collision-free (admissible()). */
class VariationalBvp final : public BoundaryValueProblem {
 public:
  /** \param clearance_floor admissible iterates keep every distance their check samples above
   *  it, and the whole continuous path certified above three quarters of it. */
  VariationalBvp(const PathChecker& checker, VariationalSettings settings, Eigen::VectorXd mesh,
                 double clearance_floor = 0.0);

  int stateSize() const override { return 2 * dof_; }
  const Eigen::VectorXd& mesh() const override { return mesh_; }
  Eigen::VectorXd rhs(const Eigen::VectorXd& z) const override;
  /** The distances (and gradients) the states need and the memo lacks on the worker pool,
   *  then rhs() at each: the same values as rhs() in turn. */
  std::vector<Eigen::VectorXd> rhsAt(const std::vector<Eigen::VectorXd>& states) const override;
  /** \brief [[0, I], [-s W^-1 H, 0]] with H = P''(d) grad d grad d^T + P'(d) hess d, the
   *  Hessian of d by central differences of its analytic gradient (s = +1 paper, -1 penalty). */
  Eigen::MatrixXd rhsJacobian(const Eigen::VectorXd& z) const override;
  std::vector<int> fixedAtStart() const override;
  std::vector<int> fixedAtEnd() const override;
  /** With free_iterates, the whole continuous path within the limits, its samples above the
   *  floor and its certified distance above three quarters of it;
   *  otherwise (a smooth penalty from a colliding guess) any finite path: project() keeps the
   *  limits. */
  bool admissible(const Eigen::MatrixXd& Z) const override;
  /** \brief Clamps every configuration of Z to the joint limits (bounded steps). */
  void project(Eigen::MatrixXd& Z) const override;

  /** \brief P(d(q)) and its derivatives in d, for the selected potential. */
  PotentialValue potential(double d) const;
  /** \brief dP/dq at q. */
  Eigen::VectorXd potentialGradient(const Configuration& q) const;
  /** \brief The mesh solution of a path (Y from central differences over u). */
  Eigen::MatrixXd meshSolution(const Path& path) const;
  Path pathOf(const Eigen::MatrixXd& Z) const;

 private:
  /** The smooth penalty is always minimised (W q'' = +dP/dq): eq. (7)'s sign would pull
   *  paths into obstacles, where it is largest. */
  double sign() const {
    return settings_.formulation == Formulation::Paper && settings_.potential == PotentialKind::Paper ? 1.0
                                                                                                      : -1.0;
  }

  const PathChecker& checker_;
  VariationalSettings settings_;
  Eigen::VectorXd mesh_;
  int dof_;
  Eigen::VectorXd inverse_weights_;
  double clearance_floor_;
  /** q's entry of the memo, or null. */
  const DistanceResult* remembered(const Configuration& q) const;
  void remember(const Configuration& q, const DistanceResult& d) const;
  /** The distance and its gradient at q, from the memo when asked at these very bits lately. */
  DistanceResult distanceWithGradient(const Configuration& q) const;

  /** Where admissible() last refused an iterate: the relaxation's halved steps lie on one
   *  line, so the next check looks there first (only its speed depends on this). */
  mutable std::size_t refused_segment_ = PathVerdict::kNone;
  /** The last mesh-size queries of distanceWithGradient (a ring): the Jacobian at an iterate
   *  asks at the midpoints its residual has just asked at, the same bits. A problem is
   *  relaxed by one thread, as every solver does. */
  struct Remembered {
    Configuration q;
    DistanceResult result;
  };
  mutable std::vector<Remembered> memo_;
  mutable std::size_t memo_next_ = 0;
};

/** \brief What optimizePath() did. */
struct OptimizationOutcome {
  Path path;                    ///< the optimised path (the seed's mesh when nothing was accepted)
  BvpResult solver;             ///< iterations, why it stopped (of the relaxation on P)
  int push_out_iterations = 0;  ///< accepted iterations of the push-out (settings.clearance)
  std::vector<Path> history;    ///< the path after each accepted iteration (if requested)
};

/** \brief Relaxes a collision-free seed path with a BVP solver (Section 4). The seed is
 *  resampled to settings.mesh_points if set; its points spread uniformly over u in [0, 1].
 *
 *  With settings.clearance > 0 the path is first pushed out: the smooth penalty with that
 *  margin, whose force does not fade at contact as eq. (6)'s does, minimised in rounds of
 *  growing weight with every iterate certified free, until the interior mesh points and
 *  segment midpoints keep the clearance or stop moving. A seed that grazes an obstacle then
 *  no longer pins the relaxation to the floor below. Each round first bisects the segments
 *  that dip between their mesh points (closer than half the clearance and than half the
 *  distance at their midpoint; up to half as many points again), so that the penalty acts
 *  there too; the mesh is then no longer uniform.
 *
 *  Iterates must stay within the limits and keep their sampled distances above the floor
 *  min(seed clearance, peakForceDistance()) less the certification tolerance (less a tenth
 *  with a clearance to keep), the continuous path certified above three quarters of it. Below the
 *  peak-force distance the potential stops pushing harder as the path gets closer, and
 *  Newton's method is drawn to spurious stationary paths on obstacle surfaces (where P is
 *  flat at c1); the floor keeps the paper's margin without any problem-specific constant. */
OptimizationOutcome optimizePath(const PathChecker& checker, const Path& seed,
                                 const VariationalSettings& settings, BvpSolver& solver,
                                 const ParameterSet& solver_parameters, BvpOptions options,
                                 bool record_history = false);

/** \brief What optimizeFromGuess() did, round by round. */
struct GuessOutcome {
  OptimizationOutcome last;  ///< the final round (its path, solver result, history)
  int rounds = 0;
  int iterations = 0;      ///< over all rounds
  bool certified = false;  ///< the final path is certified collision-free
  double margin = 0.0;     ///< the smooth penalty's margin used
};

/** \brief Drives a guess that may collide (the straight segment, say) out of the obstacles
 *  with the smooth penalty, by continuation: round r minimises K + w_r P with
 *  w_r = w_0 10^r, from the previous round's path, until the path is certified
 *  collision-free or `rounds` rounds have run. w_0 = L^2 / D (L the guess's length, D the
 *  largest sweep bound) weighs a penetration of one reach like the kinetic term of the
 *  guess. The margin is the larger of d0 and the largest distance a body point can move
 *  between neighbouring mesh points of the guess: a path whose mesh points all clear
 *  it can only collide between them after the path has stretched. */
GuessOutcome optimizeFromGuess(const PathChecker& checker, const Path& guess, VariationalSettings settings,
                               BvpSolver& solver, const ParameterSet& solver_parameters, BvpOptions options,
                               int rounds, bool record_history = false);

}  // namespace varplan
