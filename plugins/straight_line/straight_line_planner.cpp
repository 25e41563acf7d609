// The straight joint-space segment from start to goal, resampled: the paper's
// suggested initial guess for later work, and a baseline for tests.
#include "varplan/plugin/errors.h"
#include "varplan/plugin/path_utils.h"
#include "varplan/plugin/plugin_api.h"

namespace varplan {
namespace {

constexpr std::int64_t kDefaultPoints = 25;

class StraightLinePlanner final : public SeedPlanner {
 protected:
  SeedResult doPlan(const SeedPlannerRequest& request) override {
    const std::int64_t points = request.parameters.getInt("points");
    SeedResult result;
    result.milestones = 2;
    const ContinuousDistance clearance = request.checker.segmentDistance(request.start, request.goal);
    if (!(clearance.lower_bound > 0.0) && !clearance.collides() && !request.accept_colliding_guess &&
        request.termination.shouldStop()) {
      result.status = SeedStatus::TimeLimit;  // the check was cut short: neither free nor blocked
      result.message = "the time limit ended the straight segment's check";
      return result;
    }
    if (clearance.collides() && !request.accept_colliding_guess) {
      result.status = SeedStatus::Infeasible;
      result.message = "the straight segment from start to goal collides (distance " +
                       std::to_string(clearance.upper_bound) + ")";
      return result;
    }
    result.status = SeedStatus::Found;
    if (clearance.collides()) result.message = "a colliding guess, for the smooth penalty to push out";
    result.path = straightPath(request.start, request.goal, static_cast<std::size_t>(points));
    return result;
  }
};

}  // namespace
}  // namespace varplan

VARPLAN_REGISTER_PLUGINS(registrar) {
  registrar.addSeedPlanner(
      "straight_line",
      "the straight joint-space segment from start to goal: if it is collision-free, or "
      "as a guess for the smooth penalty",
      {varplan::ParameterSpec{"points", varplan::kDefaultPoints, "number of evenly spaced path points"}
           .atLeast(2)
           .atMost(100000)},
      [] { return std::make_unique<varplan::StraightLinePlanner>(); });
}
