#pragma once
/** \file
 * \brief SBL: single-query, bi-directional, lazy-collision-checking PRM.
 *
 * G. Sanchez and J.-C. Latombe, "A single-query bi-directional probabilistic roadmap
 * planner with lazy collision checking", ISRR 2001; the pre-processor of Dasgupta et
 * al., Section 2.
 */
#include <vector>

#include "varplan/plugin/seed_planner.h"

namespace varplan::sbl {

/** \brief Parameters in the problem file's seed_planner.sbl section. */
std::vector<ParameterSpec> sblParameters();

/** \brief Joints whose values index the density grid: the two that move the most
 *  geometry (largest RobotModel::sweepBounds(); for a chain, the proximal joints). */
std::vector<int> projectionJoints(const RobotModel& robot);

/** \brief The SBL seed planner.
 *
 * Two trees grow from start and goal, alternately. A milestone is picked with
 * probability inversely proportional to the density of its grid cell; a new
 * configuration is sampled uniformly within rho (max norm) of it, retrying with
 * radius rho / k on failure, and kept only if collision-free. Its edge is not
 * checked (lazy). When the new milestone lies within rho of the closest milestone of
 * the other tree, the path through that bridge is tested: first the midpoint of every
 * unchecked edge, then each edge certified by the core's continuous check. A colliding
 * edge is removed; if it was inside a tree, the cut-off subtree is re-rooted at the
 * bridge and handed to the other tree, and the search goes on.
 */
class SblPlanner final : public SeedPlanner {
 public:
  /** \brief What the last plan() did, for tests and benchmarks. */
  struct Statistics {
    std::size_t milestones = 0;
    std::size_t expansions = 0;
    std::size_t bridges_tested = 0;  ///< candidate start-to-goal paths tested lazily
    std::size_t edges_removed = 0;   ///< edges found colliding when a candidate was tested
    std::size_t subtrees_moved = 0;  ///< subtrees handed to the other tree after a removal
  };
  const Statistics& lastStatistics() const { return statistics_; }

 protected:
  SeedResult doPlan(const SeedPlannerRequest& request) override;

 private:
  Statistics statistics_;
};

}  // namespace varplan::sbl
