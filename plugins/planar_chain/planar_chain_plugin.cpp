#include "planar_chain_model.h"
#include "varplan/plugin/plugin_api.h"

VARPLAN_REGISTER_PLUGINS(registrar) {
  registrar.addRobotModel("planar_chain",
                          "planar chain of rectangular links with revolute joints (contract robot file)",
                          {{".yaml", ".yml"}, "planar_polygon"}, &varplan::planar_chain::loadPlanarChain);
}
