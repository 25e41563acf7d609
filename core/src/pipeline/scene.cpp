// The pipeline's first stages: plugins resolved and validated, the scene built, the ends checked.
#include <sstream>

#include "motion_sections.h"
#include "pipeline_internal.h"
#include "plugin_parameters.h"
#include "varplan/plugin/errors.h"

namespace varplan {
namespace fs = std::filesystem;
using detail::locate;

PluginSelection selectPlugins(const Problem& problem, const PluginRegistry& registry) {
  PluginSelection selected = problem.plugins;
  if (selected.robot.empty()) {
    // A robot given inline is a YAML document: the plugin that reads .yaml robot files.
    const fs::path file = problem.robot.text.empty() ? problem.robot.file : fs::path("inline.yaml");
    selected.robot = registry.robotModelForFile(file, locate(problem, "robot"));
  }
  if (selected.collision.empty()) {
    selected.collision =
        registry.info(PluginKind::RobotModel, selected.robot, locate(problem, "plugins.robot"))
            .robot_traits.default_collision;
  }
  return selected;
}

namespace {

/** One selectable plugin kind: its plugins key, its sections' group and its sections. */
struct Selectable {
  PluginKind kind;
  const std::string& name;  ///< the selected plugin; "none" for an optional stage left out
  const char* group;
  const std::map<std::string, PluginSection>& sections;
  const char* noun;
};

/** The selected plugin's validated parameters (empty for "none"); warns of sections that
 *  configure plugins that are not installed. */
ParameterSet resolveOne(const Problem& problem, const PluginRegistry& registry, const Selectable& s,
                        std::vector<std::string>& warnings) {
  for (const std::string& section : detail::sectionsWithoutPlugin(registry, s.kind, s.group, s.sections)) {
    warnings.push_back(section + " configures a " + s.noun + " that is not installed; ignored");
  }
  if (s.kind != PluginKind::SeedPlanner && s.name == "none") return {};
  const std::string key = "plugins." + toString(s.kind);
  return detail::pluginParameters(problem, registry.info(s.kind, s.name, locate(problem, key)), s.group,
                                  s.sections);
}

}  // namespace

ResolvedPlugins resolvePlugins(const Problem& problem, const PluginRegistry& registry) {
  ResolvedPlugins r;
  const PluginSelection& p = problem.plugins;
  r.seed_parameters = resolveOne(
      problem, registry,
      {PluginKind::SeedPlanner, p.seed, "seed_planner", problem.seed_planner_sections, "seed planner"},
      r.warnings);
  r.solver_parameters = resolveOne(
      problem, registry,
      {PluginKind::BvpSolver, p.solver, "bvp_solver", problem.bvp_solver_sections, "BVP solver"}, r.warnings);
  r.shortener_parameters = resolveOne(problem, registry,
                                      {PluginKind::PathShortener, p.shortener, "path_shortener",
                                       problem.path_shortener_sections, "path shortener"},
                                      r.warnings);
  r.collision_parameters =
      resolveOne(problem, registry,
                 {PluginKind::CollisionBackend, selectPlugins(problem, registry).collision,
                  "collision_backend", problem.collision_backend_sections, "collision backend"},
                 r.warnings);
  return r;
}

Scene buildScene(const Problem& problem, const PluginRegistry& registry) {
  const PluginSelection selected = selectPlugins(problem, registry);
  Scene scene;
  scene.robot_plugin = selected.robot;
  scene.collision_plugin = selected.collision;
  scene.robot = registry.createRobotModel(selected.robot, problem.robot, locate(problem, "plugins.robot"));
  detail::validateMotionOptions(problem, *scene.robot);
  if (scene.robot->dof() > kMaxRobotJoints) {  // for robot plugins that do not check it themselves
    throw InputError(problem.robot.file.string(), "the robot has " + std::to_string(scene.robot->dof()) +
                                                      " moving joints; at most " +
                                                      std::to_string(kMaxRobotJoints) + " are supported");
  }
  CollisionOptions options;
  options.padding = problem.padding;
  std::vector<std::string> ignored;  // resolvePlugins() reports them
  options.parameters = resolveOne(problem, registry,
                                  {PluginKind::CollisionBackend, selected.collision, "collision_backend",
                                   problem.collision_backend_sections, "collision backend"},
                                  ignored);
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
  // A goal_pose has no goal configuration until inverse kinematics finds one (when planning).
  report.goal = problem.goal_pose ? report.start : inspect(problem.goal, "goal");
  if (problem.goal_pose) report.goal.name = "start";
  return report;
}

}  // namespace varplan
