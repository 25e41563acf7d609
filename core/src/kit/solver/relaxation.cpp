#include "varplan/kit/solver/relaxation.h"

#include <cmath>
#include <limits>
#include <optional>
#include <string>

#include "varplan/plugin/errors.h"

namespace varplan {
namespace {

Eigen::VectorXd rowScale(const Eigen::SparseMatrix<double>& jacobian) {
  Eigen::VectorXd largest = Eigen::VectorXd::Zero(jacobian.rows());
  for (int column = 0; column < jacobian.outerSize(); ++column) {
    for (Eigen::SparseMatrix<double>::InnerIterator it(jacobian, column); it; ++it) {
      largest[it.row()] = std::max(largest[it.row()], std::abs(it.value()));
    }
  }
  for (Eigen::Index i = 0; i < largest.size(); ++i) largest[i] = largest[i] > 0.0 ? 1.0 / largest[i] : 1.0;
  return largest;
}

/** A reason to stop before the next step, or nothing. */
std::optional<BvpStop> stopBeforeStep(const BvpResult& result, double last_step, int iteration,
                                      const BvpOptions& options) {
  if (result.residual_norm < options.tolerance && last_step < options.tolerance) return BvpStop::Converged;
  if (iteration >= options.max_iterations) return BvpStop::MaxIterations;
  if (options.termination.cancelled()) return BvpStop::Cancelled;
  if (options.termination.timedOut()) return BvpStop::TimeLimit;
  return std::nullopt;
}

/** The proposed step, halved until the problem admits the iterate (every iterate
 *  collision-free, as the paper keeps them); nothing when even a tiny fraction is refused. */
std::optional<Eigen::MatrixXd> admissibleStep(const BoundaryValueProblem& problem, const FdeLayout& layout,
                                              const Eigen::MatrixXd& initial, const Eigen::VectorXd& x,
                                              const Eigen::VectorXd& proposed, BvpResult& result) {
  const Eigen::VectorXd direction = proposed - x;
  auto propose = [&](double f) {
    // The full step is the proposal itself, bit for bit: the problem may have evaluated it
    // already (a solver's line search ends there), and a problem that remembers what it
    // computed at which bits then computes nothing twice.
    Eigen::MatrixXd Z = layout.unpack(f == 1.0 ? proposed : Eigen::VectorXd(x + f * direction), initial);
    problem.project(Z);  // bounded steps: never outside the problem's bounds
    return Z;
  };
  double fraction = 1.0;
  Eigen::MatrixXd candidate = propose(1.0);
  while (!problem.admissible(candidate)) {
    ++result.refused_steps;
    fraction *= 0.5;
    if (fraction < kMinStepFraction) return std::nullopt;
    candidate = propose(fraction);
  }
  return candidate;
}

/** The band of the Jacobian (what a direct solver stores at least, and the band LU exactly)
 *  must fit in kMaxJacobianBytes: checked before anything of that size is allocated. */
void requireJacobianFits(const FdeLayout& layout) {
  const double bytes = 8.0 * double(layout.unknowns()) *
                       (2.0 * double(layout.lowerBandwidth()) + double(layout.upperBandwidth()) + 1.0);
  if (bytes <= kMaxJacobianBytes) return;
  throw InputError("variational.mesh_points",
                   "the relaxation's Jacobian would need " + std::to_string(std::llround(bytes / (1 << 20))) +
                       " MiB (" + std::to_string(layout.unknowns()) + " unknowns, bandwidth " +
                       std::to_string(layout.lowerBandwidth()) + "); the limit is " +
                       std::to_string(std::llround(kMaxJacobianBytes / (1 << 20))) +
                       " MiB: use fewer mesh points or a robot with fewer joints");
}

}  // namespace

BvpResult relax(const BoundaryValueProblem& problem, const Eigen::MatrixXd& initial,
                const BvpOptions& options, const StepFunction& step) {
  const FdeLayout layout(problem);
  requireJacobianFits(layout);
  BvpResult result;
  result.Z = initial;
  if (!problem.admissible(initial)) {
    result.stopped_by = BvpStop::NumericalFailure;
    result.message = "the initial mesh solution is not admissible";
    return result;
  }
  RelaxationState state{problem, layout, initial, layout.pack(initial), {}, {}, {}};
  double last_step = std::numeric_limits<double>::infinity();
  for (int iteration = 0;; ++iteration) {
    const Eigen::MatrixXd Z = layout.unpack(state.x, initial);
    state.residual = fdeResidual(problem, Z);
    state.jacobian = fdeJacobian(problem, layout, Z);
    state.row_scale = rowScale(state.jacobian);
    result.residual_norm = state.residual.cwiseProduct(state.row_scale).cwiseAbs().maxCoeff();
    if (auto stop = stopBeforeStep(result, last_step, iteration, options)) {
      result.stopped_by = *stop;
      return result;
    }
    const ProposedStep proposal = step(state);
    if (!proposal.x && !proposal.numerical_failure && result.residual_norm < options.tolerance) {
      result.stopped_by =
          BvpStop::Converged;  // the residual test holds and no step is left: so does the step test
      return result;
    }
    if (!proposal.x || !proposal.x->allFinite()) {
      result.stopped_by = proposal.numerical_failure ? BvpStop::NumericalFailure : BvpStop::NoProgress;
      result.message = proposal.failure.empty() ? "the step could not be computed" : proposal.failure;
      return result;
    }
    const std::optional<Eigen::MatrixXd> candidate =
        admissibleStep(problem, layout, initial, state.x, *proposal.x, result);
    if (!candidate) {
      result.stopped_by = BvpStop::NoProgress;
      result.message =
          "stopped: every shortened step was refused (it would come closer to an obstacle than the "
          "relaxation allows)";
      return result;
    }
    const Eigen::VectorXd next = layout.pack(*candidate);
    last_step = (next - state.x).cwiseAbs().maxCoeff();
    state.x = next;
    result.Z = *candidate;
    result.iterations = iteration + 1;
    if (options.on_iterate) options.on_iterate(result.iterations, result.Z);
  }
}

}  // namespace varplan
