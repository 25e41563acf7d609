#include "fcl_backend.h"
#include "varplan/plugin/plugin_api.h"

VARPLAN_REGISTER_PLUGINS(registrar) {
  using varplan::fcl_backend::FclBackend;
  registrar.addCollisionBackend(
      "fcl",
      "FCL 0.7: primitives, convex prisms, meshes as convex hulls or OBBRSS triangle BVHs; box broad phase",
      {varplan::ParameterSpec{"mesh_model", std::string(FclBackend::kConvexHull),
                              "a mesh as its convex hull (contains it: conservative, fast) or its triangles "
                              "(exact, milliseconds a query on heavy meshes)"}
           .oneOf({FclBackend::kConvexHull, FclBackend::kTriangles}),
       varplan::ParameterSpec{"coarse_tolerance", FclBackend::kDefaultCoarseTolerance,
                              "a mesh's hull also gets a coarse hull within this (world units) of it, whose "
                              "cheaper lower bound skips pairs that cannot be the closest; 0: none"}
           .atLeast(0.0)},
      [](const varplan::RobotModel& robot, const varplan::World& world,
         const varplan::CollisionOptions& options) {
        return std::make_unique<FclBackend>(robot, world, options);
      });
}
