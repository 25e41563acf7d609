#include "ompl_planner.h"
#include "varplan/plugin/plugin_api.h"

VARPLAN_REGISTER_PLUGINS(registrar) {
  registrar.addSeedPlanner(
      "ompl",
      "OMPL 1.5 geometric planners (seed_planner.ompl.planner), checks by varplan's backend, "
      "optionally OMPL's PathSimplifier",
      varplan::ompl_seed::omplParameters(),
      [] { return std::make_unique<varplan::ompl_seed::OmplPlanner>(); });
}
