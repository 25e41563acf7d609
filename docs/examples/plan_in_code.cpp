// Planning without any file: the world, the robot and the problem are built in code,
// and the plugins are still chosen by name from the registry.
#include <iostream>

#include "varplan/pipeline/planner.h"

int main() {
  varplan::PluginRegistry registry;
  registry.loadFrom(varplan::PluginRegistry::defaultSearchPath());

  varplan::Problem problem;
  // A planar chain described inline (the robot-file format, no file needed).
  problem.robot.file = "in-code robot";
  problem.robot.text = "planar_chain: {link_lengths: [6, 4], link_width: 2}";
  // One square obstacle and the workspace bounds.
  problem.world.obstacles.push_back(
      {"block", varplan::Polygon{{{6, 6}, {9, 6}, {9, 9}, {6, 9}}}, Eigen::Isometry3d::Identity()});
  problem.world.bounds = varplan::PlanarBounds{{-15, -15}, {15, 15}};
  problem.start = {-60, 10};  // degrees, as problem.angle_unit says
  problem.goal = {-10, 30};
  problem.plugins = {"planar_chain", "planar_polygon", "straight_line", "none"};

  const varplan::PlanResult result = varplan::plan(problem, registry);
  std::cout << varplan::toString(result.status) << ": " << result.path.size() << " points, length "
            << result.seed->path_length << " deg, clearance " << result.seed->min_distance << '\n';
  return varplan::exitCode(result.status);
}
