#include "varplan/plugin/boundary_value_problem.h"

#include <stdexcept>
#include <string>

namespace varplan {

BoundaryValueProblem::~BoundaryValueProblem() = default;

void BoundaryValueProblem::project(Eigen::MatrixXd&) const {}

std::vector<Eigen::VectorXd> BoundaryValueProblem::rhsAt(const std::vector<Eigen::VectorXd>& states) const {
  std::vector<Eigen::VectorXd> out;
  out.reserve(states.size());
  for (const Eigen::VectorXd& z : states) out.push_back(rhs(z));
  return out;
}

bool BoundaryValueProblem::admissible(const Eigen::MatrixXd&) const {
  return true;
}

BvpSolver::~BvpSolver() = default;

BvpResult BvpSolver::solve(const BoundaryValueProblem& problem, const Eigen::MatrixXd& initial,
                           const BvpOptions& options, const ParameterSet& parameters) {
  BvpOptions limited = options;
  const double limit = parameters.has("time_limit") ? parameters.getDouble("time_limit") : 0.0;
  if (limit > 0.0) limited.termination = options.termination.withDeadline(limit);
  BvpResult result = doSolve(problem, initial, limited, parameters);
  if (result.Z.rows() != initial.rows() || result.Z.cols() != initial.cols() || !result.Z.allFinite()) {
    throw std::runtime_error("the BVP solver returned a mesh solution of " + std::to_string(result.Z.rows()) +
                             " x " + std::to_string(result.Z.cols()) + " values, not all finite or not the " +
                             std::to_string(initial.rows()) + " x " + std::to_string(initial.cols()) +
                             " it was given");
  }
  return result;
}

ParameterSpec BvpSolver::timeLimitParameter() {
  return ParameterSpec{"time_limit", 0.0, "seconds for the relaxation; 0: none"}.atLeast(0.0);
}

std::string toString(BvpStop stop) {
  switch (stop) {
    case BvpStop::Converged: return "converged";
    case BvpStop::MaxIterations: return "max_iterations";
    case BvpStop::TimeLimit: return "time_limit";
    case BvpStop::NoProgress: return "no_progress";
    case BvpStop::Cancelled: return "cancelled";
    case BvpStop::NumericalFailure: return "numerical_failure";
  }
  return "unknown";
}

}  // namespace varplan
