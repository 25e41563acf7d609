#pragma once
/** \file
 * \brief Several seeds optimised in parallel, grouped by path topology, the best returned.
 */
#include <cstdint>
#include <string>
#include <vector>

#include "varplan/pipeline/planner.h"

namespace varplan {

/** \brief One run of the pipeline within a multi-start. */
struct StartRun {
  std::string source;          ///< "sbl" (or the problem's seed planner) or "straight_line+smooth"
  std::uint64_t rng_seed = 0;  ///< the seed planner's seed for this run
  PlanResult result;
  bool ran = false;     ///< false: the time budget ended before it started
  int topology = -1;    ///< group of alike paths (successes only), in order of first appearance
  double length = 0.0;  ///< of the returned path, problem units
};

struct MultiStartResult {
  std::vector<StartRun> runs;     ///< in the fixed order of the seeds, whatever the threads did
  int best = -1;                  ///< index into runs; -1 when no run succeeded
  std::vector<int> alternatives;  ///< the best run of each other topology, shortest first
  int topologies = 0;
  int threads = 1;
  double wall_s = 0.0;
  bool budget_exhausted = false;
};

/** \brief Whether two paths are alike: the straight joint-space segment between their
 *  points at equal arc-length fractions (`rungs` of them, ends included) is certified
 *  free for every fraction, so the linear homotopy between them sweeps no obstacle at
 *  those rungs. A sufficient test of one homotopy class, not a necessary one: paths
 *  of one class whose straight blend crosses an obstacle are counted as two. */
bool sameTopology(const PathChecker& checker, const Path& a, const Path& b, int rungs = 64);

/** \brief Runs the pipeline for multi_start.seeds seeds of the seed planner (rng_seed,
 *  rng_seed + 1, ...) and, when the optimiser runs, once more from the straight segment
 *  with the smooth penalty; on multi_start.threads threads (0: every core) within
 *  multi_start.time_budget seconds (0: none). The best is the shortest success, ties to
 *  the earlier run, so the choice never depends on thread timing unless the budget cut
 *  runs short. Throws InputError as plan() does. */
MultiStartResult planMultiStart(const Problem& problem, const PluginRegistry& registry,
                                const PlanOptions& options = {});

}  // namespace varplan
