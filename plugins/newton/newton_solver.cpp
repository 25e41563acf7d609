// A damped Newton relaxation of the finite-difference equations, with Eigen's sparse LU
// on the (banded) Jacobian and an Armijo backtracking line search on the scaled residual:
// the second BVP solver, to compare against KINSOL on the same problems.
#include <Eigen/SparseLU>

#include "varplan/kit/solver/relaxation.h"
#include "varplan/plugin/errors.h"
#include "varplan/plugin/plugin_api.h"

namespace varplan {
namespace {

constexpr double kArmijo = 1e-4;  // sufficient decrease of 1/2 |s F|^2 per unit step
constexpr std::int64_t kDefaultMaxHalvings = 30;

double merit(const RelaxationState& state, const Eigen::VectorXd& x) {
  const Eigen::VectorXd r = fdeResidual(state.problem, state.layout.unpack(x, state.fixed));
  return 0.5 * r.cwiseProduct(state.row_scale).squaredNorm();
}

class NewtonSolver final : public BvpSolver {
 protected:
  BvpResult doSolve(const BoundaryValueProblem& problem, const Eigen::MatrixXd& initial,
                    const BvpOptions& options, const ParameterSet& parameters) override {
    const std::int64_t max_halvings = parameters.getInt("max_halvings");
    return relax(problem, initial, options, [max_halvings](const RelaxationState& state) {
      ProposedStep step;
      const Eigen::SparseMatrix<double> scaled = state.row_scale.asDiagonal() * state.jacobian;
      Eigen::SparseLU<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int>> lu;
      lu.compute(scaled);
      if (lu.info() != Eigen::Success) {
        step.failure = "the Jacobian is singular";
        step.numerical_failure = true;
        return step;
      }
      const Eigen::VectorXd direction = lu.solve(-state.residual.cwiseProduct(state.row_scale));
      const double current = 0.5 * state.residual.cwiseProduct(state.row_scale).squaredNorm();
      double alpha = 1.0;
      for (std::int64_t halving = 0; halving <= max_halvings; ++halving, alpha *= 0.5) {
        const Eigen::VectorXd trial = state.x + alpha * direction;
        if (merit(state, trial) <= (1.0 - 2.0 * kArmijo * alpha) * current) {
          step.x = trial;
          return step;
        }
      }
      step.failure = "the line search found no decrease of the scaled residual";
      return step;
    });
  }
};

}  // namespace
}  // namespace varplan

VARPLAN_REGISTER_PLUGINS(registrar) {
  registrar.addBvpSolver(
      "newton", "damped Newton on the finite-difference equations: Eigen sparse LU, Armijo line search",
      {varplan::ParameterSpec{"max_halvings", varplan::kDefaultMaxHalvings,
                              "line-search step halvings before giving up"}
           .atLeast(0)
           .atMost(60)},
      [] { return std::make_unique<varplan::NewtonSolver>(); });
}
