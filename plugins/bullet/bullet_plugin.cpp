#include "bullet_backend.h"
#include "varplan/plugin/plugin_api.h"

VARPLAN_REGISTER_PLUGINS(registrar) {
  registrar.addCollisionBackend(
      "bullet", "Bullet 3.24 (double): GJK-EPA on primitives and convex hulls (meshes as their hulls)", {},
      [](const varplan::RobotModel& robot, const varplan::World& world,
         const varplan::CollisionOptions& options) {
        return std::make_unique<varplan::bullet_backend::BulletBackend>(robot, world, options);
      });
}
