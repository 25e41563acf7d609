#include "varplan/pipeline/planner.h"

namespace varplan {

std::string toString(PlanStatus status) {
  switch (status) {
    case PlanStatus::Success: return "success";
    case PlanStatus::NoSeed: return "no_seed";
    case PlanStatus::NoGoal: return "no_goal";
    case PlanStatus::OptimizerFailed: return "optimizer_failed";
    case PlanStatus::InvalidInput: return "invalid_input";
    case PlanStatus::InternalError: return "internal_error";
  }
  return "internal_error";
}

int exitCode(PlanStatus status) {
  switch (status) {
    case PlanStatus::Success: return 0;
    case PlanStatus::NoSeed:
    case PlanStatus::NoGoal:
    case PlanStatus::OptimizerFailed: return 1;
    case PlanStatus::InvalidInput: return 2;
    case PlanStatus::InternalError: return 3;
  }
  return 3;
}

bool isImprovement(const PathSummary& candidate, const PathSummary& reference) {
  return candidate.path_length < reference.path_length || candidate.min_distance > reference.min_distance;
}

}  // namespace varplan
