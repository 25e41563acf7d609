#pragma once
/** \file
 * \brief The relaxation loop shared by BVP solvers: Newton-type steps on the
 *  finite-difference equations, each accepted only if the caller admits the iterate.
 */
#include <functional>
#include <optional>
#include <string>

#include "varplan/kit/solver/finite_difference_equations.h"

namespace varplan {

/** \brief The most memory the Jacobian's band may take; relax() refuses larger problems
 *  (InputError at variational.mesh_points) before allocating. */
inline constexpr double kMaxJacobianBytes = 1024.0 * 1024.0 * 1024.0;

/** \brief What a step function sees: the problem, the unknowns and the equation scaling. */
struct RelaxationState {
  const BoundaryValueProblem& problem;
  const FdeLayout& layout;
  const Eigen::MatrixXd& fixed;          ///< a mesh solution holding the fixed boundary values
  Eigen::VectorXd x;                     ///< current unknowns
  Eigen::VectorXd residual;              ///< E(x)
  Eigen::SparseMatrix<double> jacobian;  ///< dE/dx at x
  Eigen::VectorXd row_scale;             ///< 1 / (largest |entry| of each Jacobian row)
};

/** \brief A proposed new x, or nothing with a reason (the step could not be computed). */
struct ProposedStep {
  std::optional<Eigen::VectorXd> x;
  std::string failure;
  bool numerical_failure = false;  ///< true: the linear algebra failed; false: no progress
};

using StepFunction = std::function<ProposedStep(const RelaxationState&)>;

/** \brief Iterates x <- step(x) from Z0 until the scaled residual and the step are both
 *  below options.tolerance (max norm), or a limit. A proposed iterate that
 *  problem.admissible() refuses is pulled back towards x, halving the step until it is
 *  admitted; a step shorter than kMinStepFraction of the proposal ends with NoProgress.
 *
 *  Equations are scaled by row equilibration of the Jacobian at each iterate (each row
 *  divided by its largest entry), so that the huge forces of c1 = 1e30 near obstacles and
 *  the unit entries elsewhere meet the linear solver and the convergence test on one scale. */
BvpResult relax(const BoundaryValueProblem& problem, const Eigen::MatrixXd& initial,
                const BvpOptions& options, const StepFunction& step);

inline constexpr double kMinStepFraction = 1.0 / 1024.0;

}  // namespace varplan
