#include "varplan/plugin/seed_planner.h"

#include <algorithm>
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
/** A found path must run from exactly the start to exactly the goal through finite points of
 *  the robot's size; otherwise the planner is faulty and the result says so (planner_failure). */
void checkFoundPath(const SeedPlannerRequest& request, SeedResult& result) {
  const auto dof = request.start.size();
  const bool shaped = result.path.size() >= 2 &&
                      std::all_of(result.path.begin(), result.path.end(),
                                  [dof](const Configuration& q) { return q.size() == dof && q.allFinite(); });
  std::string fault;
  if (!shaped)
    fault = "a path of fewer than 2 points, or with points of the wrong size or not finite";
  else if (result.path.front() != request.start)
    fault = "a path that does not start at the start";
  else if (result.path.back() != request.goal)
    fault = "a path that does not end at the goal";
  if (fault.empty()) return;
  result.status = SeedStatus::PlannerFailure;
  result.message = "the planner returned " + fault + " (a fault of the plugin)";
  result.path.clear();
}

}  // namespace

SeedResult SeedPlanner::plan(const SeedPlannerRequest& request) {
  if (auto failure = endpointFailure(request.checker, request.start, SeedStatus::InvalidStart, "start")) {
    return *failure;
  }
  if (auto failure = endpointFailure(request.checker, request.goal, SeedStatus::InvalidGoal, "goal")) {
    return *failure;
  }
  SeedResult result = doPlan(request);
  if (result.status == SeedStatus::Found) checkFoundPath(request, result);
  return result;
}

}  // namespace varplan
