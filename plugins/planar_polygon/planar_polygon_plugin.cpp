#include "planar_polygon_backend.h"
#include "varplan/plugin/plugin_api.h"

VARPLAN_REGISTER_PLUGINS(registrar) {
  registrar.addCollisionBackend(
      "planar_polygon", "exact planar distances: link rectangles, simple polygons, workspace bounds", {},
      [](const varplan::RobotModel& robot, const varplan::World& world,
         const varplan::CollisionOptions& options) {
        return std::make_unique<varplan::planar_polygon::PlanarPolygonBackend>(robot, world, options);
      });
}
