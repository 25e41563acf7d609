#include "urdf_model.h"
#include "varplan/plugin/plugin_api.h"

VARPLAN_REGISTER_PLUGINS(registrar) {
  registrar.addRobotModel(
      "urdf",
      "URDF robot (urdfdom): revolute, continuous and prismatic joints to the tip link(s), "
      "box/cylinder/sphere/mesh collision geometry, SRDF disabled pairs",
      {{".urdf", ".xml"}, "bullet"}, &varplan::urdf::loadUrdf);
}
