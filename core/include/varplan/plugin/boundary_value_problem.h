#pragma once
/** \file
 * \brief Two-point boundary value problems on a mesh, and the solver interface.
 *
 * The system is dz/du = g(z) (autonomous, as eq. (9) of Dasgupta et al.), with
 * some components of z fixed at the first and last mesh points. Solvers relax
 * the finite-difference equations (12) on the mesh; they know nothing of robots.
 */
#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "varplan/plugin/parameters.h"
#include "varplan/plugin/termination.h"

namespace varplan {

/** \brief The first-order system, its Jacobian, boundary conditions, mesh and admissibility. */
class BoundaryValueProblem {
 public:
  virtual ~BoundaryValueProblem();

  /** \brief n: the number of dependent variables z at each mesh point. */
  virtual int stateSize() const = 0;
  /** \brief The mesh u_1 < ... < u_M. */
  virtual const Eigen::VectorXd& mesh() const = 0;
  /** \brief Right-hand side g(z). */
  virtual Eigen::VectorXd rhs(const Eigen::VectorXd& z) const = 0;
  /** \brief rhs() at every state, in order (what fdeResidual asks at the segments' midpoints);
   *  a problem may compute their costly parts together: VariationalBvp queries the distances
   *  on the worker pool. By default rhs() at each in turn. */
  virtual std::vector<Eigen::VectorXd> rhsAt(const std::vector<Eigen::VectorXd>& states) const;
  /** \brief Jacobian dg/dz (n x n). */
  virtual Eigen::MatrixXd rhsJacobian(const Eigen::VectorXd& z) const = 0;
  /** \brief Components of z held at their given values at u_1 (eq. 17) and at u_M (eq. 18). */
  virtual std::vector<int> fixedAtStart() const = 0;
  virtual std::vector<int> fixedAtEnd() const = 0;
  /** \brief Hook through which the caller refuses an iterate Z (n x M); solvers then
   *  shorten the step. The paper keeps every iterate collision-free. */
  virtual bool admissible(const Eigen::MatrixXd& Z) const;
  /** \brief Moves a proposed iterate onto the problem's bounds (joint limits, say) before
   *  admissible() sees it, so that no iterate ever leaves them; by default nothing. */
  virtual void project(Eigen::MatrixXd& Z) const;
};

/** \brief Why a BVP solver stopped. */
enum class BvpStop { Converged, MaxIterations, TimeLimit, NoProgress, Cancelled, NumericalFailure };

/** \brief Stable lower-case name ("converged", "max_iterations", ...), as the contract's stopped_by. */
std::string toString(BvpStop stop);

struct BvpOptions {
  int max_iterations = 100;
  double tolerance = 1e-6;  ///< on the scaled residual and step (max norm)
  Termination termination;
  /** Called after each accepted iterate (iteration count, Z). */
  std::function<void(int, const Eigen::MatrixXd&)> on_iterate;
};

struct BvpResult {
  Eigen::MatrixXd Z;  ///< n x M, the last accepted iterate
  BvpStop stopped_by = BvpStop::NumericalFailure;
  int iterations = 0;
  int refused_steps = 0;  ///< steps shortened because admissible() refused them
  double residual_norm = 0.0;
  std::string message;
};

/** \brief Relaxes the finite-difference equations of a BVP from an initial mesh solution.
 *
 * solve() is the public entry point; it owns what every solver shares (the section's
 * `time_limit`, which the registry declares for every solver) and calls doSolve(), the hook a
 * plugin implements (as SeedPlanner::plan() calls doPlan()). */
class BvpSolver {
 public:
  virtual ~BvpSolver();
  /** \brief Applies `time_limit` (seconds, 0: none) as a deadline on options.termination, then
   *  relaxes with doSolve(). */
  BvpResult solve(const BoundaryValueProblem& problem, const Eigen::MatrixXd& initial,
                  const BvpOptions& options, const ParameterSet& parameters);
  /** \brief The `time_limit` parameter every solver takes; added by the registry to each. */
  static ParameterSpec timeLimitParameter();

 protected:
  virtual BvpResult doSolve(const BoundaryValueProblem& problem, const Eigen::MatrixXd& initial,
                            const BvpOptions& options, const ParameterSet& parameters) = 0;
};

}  // namespace varplan
