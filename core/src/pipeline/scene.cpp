// The pipeline's first stages: plugins resolved and validated, the scene built, the ends checked.
#include <sstream>

#include "pipeline_internal.h"
#include "plugin_parameters.h"
#include "varplan/plugin/errors.h"

namespace varplan {
using detail::locate;

PluginSelection selectPlugins(const Problem& problem, const PluginRegistry& registry) {
  PluginSelection selected = problem.plugins;
  if (selected.robot.empty())
    selected.robot = registry.robotModelForFile(problem.robot.file, locate(problem, "robot"));
  if (selected.collision.empty()) {
    selected.collision =
        registry.info(PluginKind::RobotModel, selected.robot, locate(problem, "plugins.robot"))
            .robot_traits.default_collision;
  }
  return selected;
}

ResolvedPlugins resolvePlugins(const Problem& problem, const PluginRegistry& registry) {
  ResolvedPlugins resolved;
  const PluginInfo& seed =
      registry.info(PluginKind::SeedPlanner, problem.plugins.seed, locate(problem, "plugins.seed"));
  resolved.seed_parameters =
      detail::pluginParameters(problem, seed, "seed_planner", problem.seed_planner_sections);
  if (problem.plugins.solver != "none") {
    const PluginInfo& solver =
        registry.info(PluginKind::BvpSolver, problem.plugins.solver, locate(problem, "plugins.solver"));
    resolved.solver_parameters =
        detail::pluginParameters(problem, solver, "bvp_solver", problem.bvp_solver_sections);
  }
  for (const std::string& section : detail::sectionsWithoutPlugin(
           registry, PluginKind::SeedPlanner, "seed_planner", problem.seed_planner_sections)) {
    resolved.warnings.push_back(section + " configures a seed planner that is not installed; ignored");
  }
  for (const std::string& section : detail::sectionsWithoutPlugin(
           registry, PluginKind::BvpSolver, "bvp_solver", problem.bvp_solver_sections)) {
    resolved.warnings.push_back(section + " configures a BVP solver that is not installed; ignored");
  }
  return resolved;
}

Scene buildScene(const Problem& problem, const PluginRegistry& registry) {
  const PluginSelection selected = selectPlugins(problem, registry);
  Scene scene;
  scene.robot_plugin = selected.robot;
  scene.collision_plugin = selected.collision;
  scene.robot = registry.createRobotModel(selected.robot, problem.robot, locate(problem, "plugins.robot"));
  CollisionOptions options;
  options.padding = problem.padding;
  scene.backend = registry.createCollisionBackend(selected.collision, *scene.robot, problem.world, options,
                                                  locate(problem, "plugins.collision"));
  scene.checker = std::make_unique<PathChecker>(*scene.robot, *scene.backend);
  return scene;
}

bool CheckReport::ok() const {
  return start.within_limits && goal.within_limits && start.distance.distance > 0.0 &&
         goal.distance.distance > 0.0;
}

std::string CheckReport::problemDescription(const CollisionBackend& backend) const {
  std::ostringstream out;
  for (const EndpointReport* end : {&start, &goal}) {
    if (!end->within_limits) {
      out << end->name << " is outside the joint limits (joint " << end->violated_joint + 1 << ")";
      return out.str();
    }
    if (end->distance.distance <= 0.0) {
      out << end->name << " is in collision (distance " << end->distance.distance << ", "
          << backend.describe(end->distance) << ")";
      return out.str();
    }
  }
  return {};
}

std::string CheckReport::failedKey() const {
  for (const EndpointReport* end : {&start, &goal}) {
    if (!end->within_limits || end->distance.distance <= 0.0) return end->name;
  }
  return {};
}

CheckReport checkEndpoints(const Problem& problem, const Scene& scene) {
  CheckReport report;
  auto inspect = [&](const std::vector<double>& values, const std::string& name) {
    EndpointReport end;
    end.name = name;
    const Configuration q = toInternal(problem, *scene.robot, values, name);
    for (int j = 0; j < scene.robot->dof() && end.within_limits; ++j) {
      const JointLimit limit = scene.robot->jointLimit(j);
      if (q[j] < limit.lower || q[j] > limit.upper) {
        end.within_limits = false;
        end.violated_joint = j;
      }
    }
    end.distance = scene.backend->distance(q);
    return end;
  };
  report.start = inspect(problem.start, "start");
  report.goal = inspect(problem.goal, "goal");
  return report;
}

}  // namespace varplan
