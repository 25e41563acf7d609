#include "varplan/plugin/seed_planner.h"

#include <optional>
#include <sstream>

namespace varplan {

std::string toString(SeedStatus status) {
  switch (status) {
    case SeedStatus::Found: return "found";
    case SeedStatus::MilestoneLimit: return "milestone_limit";
    case SeedStatus::TimeLimit: return "time_limit";
    case SeedStatus::Cancelled: return "cancelled";
    case SeedStatus::InvalidStart: return "invalid_start";
    case SeedStatus::InvalidGoal: return "invalid_goal";
    case SeedStatus::Infeasible: return "infeasible";
    case SeedStatus::Approximate: return "approximate";
    case SeedStatus::PlannerFailure: return "planner_failure";
  }
  return "unknown";
}

SeedPlanner::~SeedPlanner() = default;

namespace {
std::optional<SeedResult> endpointFailure(const PathChecker& checker, const Configuration& q,
                                          SeedStatus status, const char* name) {
  std::ostringstream message;
  if (!checker.robot().withinLimits(q)) {
    message << name << " configuration is outside the joint limits";
  } else {
    const double d = checker.distance(q);
    if (d > 0.0) return std::nullopt;
    message << name << " configuration is in collision (distance " << d << ")";
  }
  SeedResult result;
  result.status = status;
  result.message = message.str();
  return result;
}
}  // namespace

SeedResult SeedPlanner::plan(const SeedPlannerRequest& request) {
  if (auto failure = endpointFailure(request.checker, request.start, SeedStatus::InvalidStart, "start")) {
    return *failure;
  }
  if (auto failure = endpointFailure(request.checker, request.goal, SeedStatus::InvalidGoal, "goal")) {
    return *failure;
  }
  return doPlan(request);
}

}  // namespace varplan
