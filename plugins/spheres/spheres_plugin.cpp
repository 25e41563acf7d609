#include "spheres_backend.h"
#include "varplan/plugin/plugin_api.h"

VARPLAN_REGISTER_PLUGINS(registrar) {
  using varplan::ParameterSpec;
  registrar.addCollisionBackend(
      "spheres", "robot links as spheres that contain them (generated, cached), obstacles exact",
      {ParameterSpec{
           "max_overestimate", 0.0,
           "largest distance (world units) by which a link's spheres may reach beyond it; 0: 1 % of "
           "the robot's reach, at most 10 % of each link solid's size"}
           .atLeast(0.0),
       ParameterSpec{"cache", true,
                     "keep generated spheres under $XDG_CACHE_HOME/varplan (else ~/.cache/varplan)"},
       ParameterSpec{"sphere_file", std::string(),
                     "a spherized URDF whose links' spheres replace the generated ones (checked, spheres "
                     "added where they leave a link uncovered); relative to the problem file",
                     varplan::ParameterUnit::File}},
      [](const varplan::RobotModel& robot, const varplan::World& world,
         const varplan::CollisionOptions& options) {
        return std::make_unique<varplan::spheres::SpheresBackend>(robot, world, options);
      });
}
