#include "sbl_planner.h"
#include "varplan/plugin/plugin_api.h"

VARPLAN_REGISTER_PLUGINS(registrar) {
  registrar.addSeedPlanner(
      "sbl", "SBL: single-query, bi-directional, lazy-collision-checking PRM (Sanchez and Latombe)",
      varplan::sbl::sblParameters(), [] { return std::make_unique<varplan::sbl::SblPlanner>(); });
}
