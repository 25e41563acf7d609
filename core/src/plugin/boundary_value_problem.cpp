#include "varplan/plugin/boundary_value_problem.h"

namespace varplan {

BoundaryValueProblem::~BoundaryValueProblem() = default;

void BoundaryValueProblem::project(Eigen::MatrixXd&) const {}

bool BoundaryValueProblem::admissible(const Eigen::MatrixXd&) const {
  return true;
}

BvpSolver::~BvpSolver() = default;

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
