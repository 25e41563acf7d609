#include "varplan/bench.h"
#include "varplan/cli_support.h"
#include "varplan/plugin/errors.h"

namespace varplan::cli {

const std::map<std::string, std::vector<std::string>>& builtinPipelines() {
  static const std::map<std::string, std::vector<std::string>> table{
      {"default", {}},  // what `varplan plan` runs on a file that names nothing
      {"paper", {"pipeline=paper"}},
      {"sbl+variational", {"plugins.seed=sbl", "plugins.solver=kinsol", "plugins.shortener=none"}},
      {"sbl+variational:newton", {"plugins.seed=sbl", "plugins.solver=newton", "plugins.shortener=none"}},
      {"sbl+variational:paper",
       {"plugins.seed=sbl", "plugins.solver=kinsol", "variational.formulation=paper",
        "plugins.shortener=none"}},
      {"sbl", {"plugins.seed=sbl", "plugins.solver=none", "plugins.shortener=none"}},
      {"straight+smooth",
       {"plugins.seed=straight_line", "plugins.solver=kinsol", "variational.potential=smooth",
        "plugins.shortener=none", "variational.mesh_points=200"}},
      {"ompl:RRTConnect",
       {"plugins.seed=ompl", "seed_planner.ompl.planner=RRTConnect", "plugins.solver=none",
        "plugins.shortener=none"}},
      {"ompl:RRTConnect+simplifyMax",
       {"plugins.seed=ompl", "seed_planner.ompl.planner=RRTConnect", "seed_planner.ompl.simplify=max",
        "plugins.solver=none", "plugins.shortener=none"}},
      {"ompl:SBL",
       {"plugins.seed=ompl", "seed_planner.ompl.planner=SBL", "plugins.solver=none",
        "plugins.shortener=none"}},
      {"ompl:SBL+simplifyMax",
       {"plugins.seed=ompl", "seed_planner.ompl.planner=SBL", "seed_planner.ompl.simplify=max",
        "plugins.solver=none", "plugins.shortener=none"}},
      {"ompl:RRTConnect+variational",
       {"plugins.seed=ompl", "seed_planner.ompl.planner=RRTConnect", "plugins.solver=kinsol",
        "plugins.shortener=none"}},
      {"sbl+shortcut+variational",
       {"plugins.seed=sbl", "plugins.shortener=shortcut", "plugins.solver=kinsol"}},
      {"ompl:RRTConnect+shortcut",
       {"plugins.seed=ompl", "seed_planner.ompl.planner=RRTConnect", "plugins.shortener=shortcut",
        "plugins.solver=none"}},
      {"ompl:RRTConnect+shortcut+variational",
       {"plugins.seed=ompl", "seed_planner.ompl.planner=RRTConnect", "plugins.shortener=shortcut",
        "plugins.solver=kinsol"}},
      {"ompl:RRTstar",
       {"plugins.seed=ompl", "seed_planner.ompl.planner=RRTstar", "plugins.solver=none",
        "plugins.shortener=none"}},
      {"ompl:BITstar",
       {"plugins.seed=ompl", "seed_planner.ompl.planner=BITstar", "plugins.solver=none",
        "plugins.shortener=none"}},
  };
  return table;
}

std::vector<Pipeline> selectPipelines(const std::string& names, const std::vector<std::string>& custom) {
  std::vector<Pipeline> pipelines;
  for (const std::string& name : split(names, ',')) {
    const auto found = builtinPipelines().find(name);
    if (found == builtinPipelines().end()) {
      throw InputError("--pipelines " + name,
                       "unknown pipeline (varplan bench --list shows them; or use --pipeline NAME=SETS)");
    }
    pipelines.emplace_back(name, found->second);
  }
  for (const std::string& entry : custom) {
    const auto equals = entry.find('=');
    if (equals == std::string::npos || equals == 0) {
      throw InputError("--pipeline " + entry, "expected NAME=key=value;key=value");
    }
    pipelines.emplace_back(entry.substr(0, equals), split(entry.substr(equals + 1), ';'));
  }
  if (pipelines.empty()) throw InputError("--pipelines", "no pipeline selected");
  return pipelines;
}

}  // namespace varplan::cli
