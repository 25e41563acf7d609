#include "planner_session.h"

#include "varplan/cli_support.h"
#include "varplan/plan_document.h"

namespace varplan::python {

PlannerSession::PlannerSession(const ProblemSource& source)
    : registry_(cli::loadRegistry()), problem_(loadSource(source)), scene_(buildScene(problem_, registry_)) {
  resolvePlugins(problem_, registry_);  // an unknown plugin or a bad section fails here, not per query
}

std::string PlannerSession::plan(const std::vector<double>& start, const std::vector<double>& goal,
                                 bool trajectory) const {
  Problem query = problem_;
  query.start = start;
  query.goal = goal;
  query.goal_pose.reset();
  PlanOptions options;
  options.trajectory = trajectory;
  return cli::planDocument(query, registry_, options, 0.0, &scene_).document.dump(2) + "\n";
}

}  // namespace varplan::python
