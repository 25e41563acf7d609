#include "fcl_backend.h"
#include "varplan/plugin/plugin_api.h"

VARPLAN_REGISTER_PLUGINS(registrar) {
  registrar.addCollisionBackend(
      "fcl", "FCL 0.7: primitives, convex prisms and OBBRSS meshes; box broad phase; depth for convex pairs",
      {},
      [](const varplan::RobotModel& robot, const varplan::World& world,
         const varplan::CollisionOptions& options) {
        return std::make_unique<varplan::fcl_backend::FclBackend>(robot, world, options);
      });
}
