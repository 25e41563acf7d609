#pragma once
// varplan.Planner's state: robot, world and plugins loaded once, then many queries.
#include <string>
#include <vector>

#include "problem_source.h"
#include "varplan/pipeline/planner.h"

namespace varplan::python {

class PlannerSession {
 public:
  /** Loads the problem, its robot, world and plugins, and checks its own start and goal. */
  explicit PlannerSession(const ProblemSource& source);

  /** \brief The result document (as `varplan plan` writes it) for a new start and goal, in the
   *  problem's units. Const and thread-safe: the scene's queries are. */
  std::string plan(const std::vector<double>& start, const std::vector<double>& goal, bool trajectory) const;

  int dof() const { return scene_.robot->dof(); }
  std::vector<std::string> jointNames() const { return scene_.robot->jointNames(); }

 private:
  PluginRegistry registry_;
  Problem problem_;
  Scene scene_;
};

}  // namespace varplan::python
