#include "planar_chain_model.h"
#include "varplan/core/plugin_api.h"

VARPLAN_REGISTER_PLUGINS(registrar) {
  registrar.addRobotModel("planar_chain",
                          "planar chain of rectangular links with revolute joints (contract robot file)",
                          &varplan::planar_chain::loadPlanarChain);
}
