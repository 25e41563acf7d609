#pragma once
/** \file
 * \brief OMPL's geometric planners as a varplan seed planner.
 */
#include <string>
#include <vector>

#include "varplan/plugin/seed_planner.h"

namespace varplan::ompl_seed {

/** \brief The names `seed_planner.ompl.planner` accepts. */
std::vector<std::string> plannerNames();

/** \brief The parameters of seed_planner.ompl: planner, simplify, range. */
std::vector<ParameterSpec> omplParameters();

/** \brief Any OMPL geometric planner on the joint box (limits as bounds; unbounded joints
 *  in [-pi, pi]), validity by PathChecker::isValid and motions by its certified
 *  segmentFree, until a solution (or, for the asymptotically optimal planners, until
 *  seed_planner.time_limit) with a path-length objective; then optionally OMPL's
 *  PathSimplifier (`simplify: default` runs simplify() within the remaining time,
 *  `max` runs simplifyMax()). OMPL's seed generator is process-wide: every run restarts it
 *  from rng_seed under a process-wide lock and makes its setup there, so each run is
 *  deterministic for its seed whatever runs before or beside it; RRTConnect then searches
 *  without the lock, side by side with other runs, its later generators reseeded as they
 *  would have been under it (RunSeeds); the other planners hold it to the end. OMPL's statuses map
 *  one to one onto SeedStatus (approximate, time_limit, invalid_start, ...). */
class OmplPlanner final : public SeedPlanner {
 protected:
  SeedResult doPlan(const SeedPlannerRequest& request) override;
};

}  // namespace varplan::ompl_seed
