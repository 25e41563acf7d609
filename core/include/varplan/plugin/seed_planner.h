#pragma once
/** \file
 * \brief The seed-planner interface: a feasible path from start to goal.
 */
#include <cstdint>
#include <functional>
#include <string>

#include "varplan/plugin/parameters.h"
#include "varplan/plugin/path_checker.h"
#include "varplan/plugin/termination.h"

namespace varplan {

/** \brief Why a seed planner stopped (after OMPL's PlannerStatus). */
enum class SeedStatus {
  Found,           ///< a path whose every segment is certified free
  MilestoneLimit,  ///< the milestone (or sample) budget ran out
  TimeLimit,
  Cancelled,
  InvalidStart,  ///< start outside the limits or in collision
  InvalidGoal,
  Infeasible,      ///< the planner's method cannot reach the goal (e.g. blocked straight line)
  Approximate,     ///< only a path that ends short of the goal (OMPL's approximate solution)
  PlannerFailure,  ///< the planner itself failed (crashed, aborted, or an unknown state)
};

/** \brief Stable lower-case name of a status ("found", "time_limit", ...). */
std::string toString(SeedStatus status);

/** \brief Everything a seed planner is given. References must outlive plan(). */
struct SeedPlannerRequest {
  const PathChecker& checker;
  Configuration start;
  Configuration goal;
  ParameterSet parameters;  ///< the plugin's own section, validated against its specs
  std::uint64_t rng_seed = 1;
  Termination termination;  ///< the common time limit and a cancel hook
  /** The optimiser can start from a colliding guess (variational.potential: smooth):
   *  planners that build a guess rather than search (straight_line) may then return it. */
  bool accept_colliding_guess = false;
  /** If set, called now and then with the milestones so far (a terminal's progress line). */
  std::function<void(std::size_t milestones)> on_progress{};
};

struct SeedResult {
  SeedStatus status = SeedStatus::Infeasible;
  std::string message;
  Path path;                   ///< from start to goal, exactly; empty unless Found
  std::size_t milestones = 0;  ///< milestones (or samples) generated
  std::size_t iterations = 0;
};

/** \brief A planner that produces the feasible seed path the optimiser starts from. */
class SeedPlanner {
 public:
  virtual ~SeedPlanner();

  /** \brief Checks start and goal, then calls doPlan(). */
  SeedResult plan(const SeedPlannerRequest& request);

 protected:
  virtual SeedResult doPlan(const SeedPlannerRequest& request) = 0;
};

}  // namespace varplan
