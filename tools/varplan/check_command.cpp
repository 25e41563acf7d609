// varplan check: a problem's files validated, start and goal clearance, and optionally a
// result's path re-checked with this problem's (or a --set) backend.
#include <memory>

#include "varplan/cli_support.h"
#include "varplan/command.h"
#include "varplan/guarded.h"
#include "varplan/path_audit.h"
#include "varplan/pipeline/planner.h"

namespace varplan::cli {
namespace {

struct CheckArguments {
  std::string problem;
  std::vector<std::string> sets;
  std::string path;  ///< a result JSON whose path is checked too
};

void printEndpoint(const EndpointReport& end, const CollisionBackend& backend, std::ostream& out) {
  out << end.name << ": ";
  if (!end.within_limits) {
    out << "outside the limits of joint " << end.violated_joint + 1 << '\n';
    return;
  }
  const DistanceResult& d = end.distance;
  out << "clearance " << d.distance;
  if (d.body_a.kind == BodyRef::Kind::RobotLink) out << " (" << backend.describe(d) << ')';
  out << (d.distance > 0.0 ? "" : "  IN COLLISION") << '\n';
}

/** Certified and densely sampled distance along a result's path with this problem's backend. */
int checkPath(const Problem& problem, const Scene& scene, const std::string& file, std::ostream& out) {
  const PathAudit audit = auditPath(problem, scene, readResultPath(file, "--path"));
  out << "path " << file << " (" << audit.points << " points) with " << scene.collision_plugin
      << ": certified least distance " << audit.certified << ", sampled every " << kAuditStep
      << " rad (or m) " << audit.sampled << " (" << audit.closest << "), within limits "
      << (audit.within_limits ? "yes" : "NO") << ", ends at start/goal " << (audit.exact_ends ? "yes" : "NO")
      << '\n';
  out << (audit.free() ? "path free\n" : "PATH NOT FREE\n");
  return audit.free() && audit.exact_ends ? 0 : 1;
}

int runCheck(const CheckArguments& args, std::ostream& out, std::ostream& err) {
  return guarded(err, [&] {
    const PluginRegistry registry = loadRegistry();
    const Problem problem = loadProblem(args.problem, args.sets);
    const ResolvedPlugins resolved = resolvePlugins(problem, registry);
    for (const std::string& warning : resolved.warnings) err << "varplan: warning: " << warning << '\n';
    const Scene scene = buildScene(problem, registry);
    const CheckReport report = checkEndpoints(problem, scene);  // a goal_pose: the start twice
    out << args.problem << ": " << scene.robot->dof() << " joints, " << problem.world.obstacles.size()
        << " obstacles, plugins " << scene.robot_plugin << '/' << scene.collision_plugin << '/'
        << problem.plugins.seed << '/' << problem.plugins.solver << '\n';
    printEndpoint(report.start, *scene.backend, out);
    if (problem.goal_pose) {
      out << "goal: the pose of link " << problem.goal_pose->link << " (inverse kinematics when planning)\n";
    } else {
      printEndpoint(report.goal, *scene.backend, out);
    }
    if (!report.ok()) {
      err << "varplan: error: " << problem.where(report.failedKey()) << ": "
          << report.problemDescription(*scene.backend) << '\n';
      return 2;
    }
    out << "ok\n";
    return args.path.empty() ? 0 : checkPath(problem, scene, args.path, out);
  });
}

}  // namespace

Command addCheckCommand(CLI::App& app) {
  auto args = std::make_shared<CheckArguments>();
  CLI::App* cmd =
      app.add_subcommand("check", "validate a problem and its files; report start/goal clearance");
  cmd->add_option("problem", args->problem, "problem YAML file")->required();
  cmd->add_option("--set", args->sets, "override a problem key: section.key=value")->take_all();
  cmd->add_option("--path", args->path,
                  "also check the path of this result JSON: certified and densely sampled (exit 1 if it "
                  "collides, leaves the limits or misses start/goal)");
  return {cmd, [args](std::ostream& out, std::ostream& err) { return runCheck(*args, out, err); }};
}

}  // namespace varplan::cli
