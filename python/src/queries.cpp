// The module's queries: each loads what it needs as the CLI does and answers in JSON.
#include "queries.h"

#include <numbers>

#include "varplan/cli_support.h"
#include "varplan/path_audit.h"
#include "varplan/plan_document.h"
#include "varplan/plugin/errors.h"
#include "varplan/result_json.h"
#include "varplan/view_data.h"

namespace varplan::python {
namespace {

nlohmann::json vectorJson(const Eigen::Vector3d& v) {
  return {v.x(), v.y(), v.z()};
}

nlohmann::json endpointJson(const EndpointReport& end, const CollisionBackend& backend) {
  nlohmann::json out{{"within_limits", end.within_limits}, {"clearance", end.distance.distance}};
  if (!end.within_limits) out["violated_joint"] = end.violated_joint;
  if (end.distance.body_a.kind == BodyRef::Kind::RobotLink) out["closest"] = backend.describe(end.distance);
  return out;
}

/** dd/dq per the problem's unit: per degree for revolute joints of a problem in degrees. */
std::vector<double> gradientInProblemUnits(const Problem& problem, const RobotModel& robot,
                                           const Eigen::VectorXd& gradient) {
  std::vector<double> out(gradient.data(), gradient.data() + gradient.size());
  for (int j = 0; j < robot.dof(); ++j) {
    if (problem.angle_unit == AngleUnit::Degrees && robot.jointKind(j) == JointKind::Revolute)
      out[std::size_t(j)] *= std::numbers::pi / 180.0;
  }
  return out;
}

nlohmann::json parameterSpecJson(const ParameterSpec& spec) {
  return {{"name", spec.name},
          {"default", toString(spec.default_value)},
          {"allowed", describeAllowed(spec)},
          {"angle", spec.unit == ParameterUnit::Angle},
          {"description", spec.description}};
}

}  // namespace

std::string planJson(const ProblemSource& source, bool trajectory) {
  const PluginRegistry registry = cli::loadRegistry();
  const Problem problem = loadSource(source);
  PlanOptions options;
  options.trajectory = trajectory;
  return cli::planDocument(problem, registry, options).document.dump(2) + "\n";
}

std::string checkJson(const ProblemSource& source) {
  const PluginRegistry registry = cli::loadRegistry();
  const Problem problem = loadSource(source);
  const ResolvedPlugins resolved = resolvePlugins(problem, registry);
  const Scene scene = buildScene(problem, registry);
  const CheckReport report = checkEndpoints(problem, scene);
  nlohmann::json out{{"dof", scene.robot->dof()},
                     {"obstacles", problem.world.obstacles.size()},
                     {"robot", scene.robot_plugin},
                     {"collision", scene.collision_plugin},
                     {"seed", problem.plugins.seed},
                     {"solver", problem.plugins.solver},
                     {"shortener", problem.plugins.shortener},
                     {"warnings", resolved.warnings},
                     {"ok", report.ok()},
                     {"start", endpointJson(report.start, *scene.backend)}};
  if (!problem.goal_pose) out["goal"] = endpointJson(report.goal, *scene.backend);
  if (!report.ok())
    out["message"] = problem.where(report.failedKey()) + ": " + report.problemDescription(*scene.backend);
  return out.dump(2);
}

std::string distanceJson(const ProblemSource& source, const std::vector<double>& q) {
  const PluginRegistry registry = cli::loadRegistry();
  const Problem problem = loadSource(source);
  const Scene scene = buildScene(problem, registry);
  const DistanceResult d = scene.backend->distance(toInternal(problem, *scene.robot, q, "q"), true);
  nlohmann::json out{{"distance", d.distance},
                     {"closest", scene.backend->describe(d)},
                     {"point_a", vectorJson(d.point_a)},
                     {"point_b", vectorJson(d.point_b)},
                     {"normal", vectorJson(d.normal)},
                     {"gradient", gradientInProblemUnits(problem, *scene.robot, d.gradient)}};
  return out.dump(2);
}

std::string auditJson(const ProblemSource& source, const std::vector<std::vector<double>>& path) {
  const PluginRegistry registry = cli::loadRegistry();
  const Problem problem = loadSource(source);
  const Scene scene = buildScene(problem, registry);
  Path points;
  for (const std::vector<double>& q : path)
    points.push_back(Eigen::Map<const Eigen::VectorXd>(q.data(), Eigen::Index(q.size())));
  const cli::PathAudit audit = cli::auditPath(problem, scene, points);
  nlohmann::json out{{"points", audit.points},
                     {"certified", audit.certified},
                     {"sampled", audit.sampled},
                     {"sample_step", cli::kAuditStep},
                     {"closest", audit.closest},
                     {"within_limits", audit.within_limits},
                     {"exact_ends", audit.exact_ends},
                     {"free", audit.free()},
                     {"collision", scene.collision_plugin}};
  return out.dump(2);
}

void writeView(const ProblemSource& source, const std::string& result, const std::string& output) {
  const PluginRegistry registry = cli::loadRegistry();
  const Problem problem = loadSource(source);
  const Scene scene = buildScene(problem, registry);
  nlohmann::json document;
  try {
    document = nlohmann::json::parse(result);
  } catch (const nlohmann::json::exception& error) {
    throw InputError("result", std::string("not valid JSON: ") + error.what());
  }
  const std::string title = (source.file.empty() ? std::string("varplan.Problem") : source.file) + " (" +
                            document.value("status", std::string("?")) + ")";
  cli::writeFile(output, cli::viewPage(cli::viewData(problem, scene, document), title), "view");
}

std::string pluginsJson() {
  const PluginRegistry registry = cli::loadRegistry();
  nlohmann::json out = nlohmann::json::array();
  for (const PluginInfo& info : registry.plugins()) {
    nlohmann::json parameters = nlohmann::json::array();
    for (const ParameterSpec& spec : info.parameters) parameters.push_back(parameterSpecJson(spec));
    out.push_back({{"kind", toString(info.kind)},
                   {"name", info.name},
                   {"library", info.library.string()},
                   {"description", info.description},
                   {"parameters", parameters}});
  }
  return out.dump(2);
}

}  // namespace varplan::python
