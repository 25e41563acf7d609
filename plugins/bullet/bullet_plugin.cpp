#include "bullet_backend.h"
#include "varplan/plugin/plugin_api.h"

VARPLAN_REGISTER_PLUGINS(registrar) {
  using varplan::bullet_backend::BulletBackend;
  registrar.addCollisionBackend(
      "bullet", "Bullet 3.24 (double): GJK-EPA on primitives and convex hulls (meshes as their hulls)",
      {varplan::ParameterSpec{"coarse_tolerance", BulletBackend::kDefaultCoarseTolerance,
                              "a mesh's hull also gets a coarse hull within this (world units) of it, whose "
                              "cheaper lower bound skips pairs that cannot be the closest; 0: none"}
           .atLeast(0.0)},
      [](const varplan::RobotModel& robot, const varplan::World& world,
         const varplan::CollisionOptions& options) {
        return std::make_unique<BulletBackend>(robot, world, options);
      });
}
