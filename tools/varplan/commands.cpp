#include "varplan/commands.h"

#include <CLI/CLI.hpp>

#include <fstream>
#include <iomanip>

#include "varplan/guarded.h"
#include "varplan/path_audit.h"
#include "varplan/plugin/errors.h"
#include "varplan/plugin/path_utils.h"
#include "varplan/result_json.h"
#include "varplan/spatial_commands.h"
#include "varplan/svg_writer.h"

namespace varplan::cli {
namespace {

struct PlanArguments {
  std::string problem;
  std::string json;
  std::string svg;
  std::vector<std::string> sets;
  double max_step = 0.0;
  bool quiet = false;
  bool history = false;  ///< add optimized.history: the path after accepted iterations
  bool profile = false;  ///< add the clearance at every point of path and seed_path
};

constexpr std::size_t kMaxHistoryPaths = 25;  // enough to draw the stepwise change

/** Evenly spaced entries of the iteration history, the last one always included. */
std::vector<Path> thinned(const std::vector<Path>& history) {
  if (history.size() <= kMaxHistoryPaths) return history;
  std::vector<Path> out;
  for (std::size_t k = 0; k < kMaxHistoryPaths; ++k) {
    out.push_back(history[(history.size() - 1) * k / (kMaxHistoryPaths - 1)]);
  }
  return out;
}

std::vector<double> clearances(const Problem& problem, const Scene& scene, const Path& path) {
  std::vector<double> out;
  for (const Configuration& q : path) {
    const std::vector<double> values(q.data(), q.data() + q.size());
    out.push_back(scene.backend->distance(toInternal(problem, *scene.robot, values, "path")).distance);
  }
  return out;
}

PluginRegistry loadRegistry() {
  PluginRegistry registry;
  registry.loadFrom(PluginRegistry::defaultSearchPath());
  return registry;
}

void writeFile(const std::string& path, const std::string& text, const std::string& option) {
  std::ofstream file(path);
  if (!file) throw InputError(option + " " + path, "cannot write the file");
  file << text;
}

void emit(const nlohmann::json& document, const std::string& json_path, std::ostream& out) {
  if (json_path.empty()) {
    out << document.dump(2) << '\n';
  } else {
    writeFile(json_path, document.dump(2) + "\n", "--json");
  }
}

int runPlan(const PlanArguments& args, std::ostream& out, std::ostream& err) {
  try {
    const PluginRegistry registry = loadRegistry();
    const Problem problem = loadProblem(args.problem, args.sets);
    PlanOptions options;
    if (!args.quiet)
      options.progress = [&err](const std::string& message) { err << "varplan: " << message << '\n'; };
    std::vector<Path> history;
    if (args.history) options.on_iterate = [&history](int, const Path& path) { history.push_back(path); };
    PlanResult result;
    nlohmann::json document;
    if (problem.multi_start.seeds > 1) {
      if (options.progress)
        options.progress("multi-start: " + std::to_string(problem.multi_start.seeds) + " seeds");
      MultiStartResult runs = planMultiStart(problem, registry, options);
      result = runs.runs.at(runs.best >= 0 ? std::size_t(runs.best) : 0).result;
      if (args.max_step > 0.0) {
        for (StartRun& run : runs.runs) {
          if (!run.result.path.empty()) run.result.path = densifyPath(run.result.path, args.max_step);
        }
        if (!result.path.empty()) result.path = densifyPath(result.path, args.max_step);
      }
      document = multiStartJson(problem, runs);
      if (options.progress) {
        options.progress("multi-start: " + std::to_string(runs.topologies) + " topologies in " +
                         std::to_string(runs.wall_s) + " s on " + std::to_string(runs.threads) + " threads");
      }
    } else {
      result = plan(problem, registry, options);
      if (args.max_step > 0.0 && !result.path.empty()) result.path = densifyPath(result.path, args.max_step);
      document = resultJson(problem, result);
    }
    if ((!args.svg.empty() || args.profile || args.history) && !result.path.empty()) {
      const Scene scene = buildScene(problem, registry);
      if (!args.svg.empty()) writeFile(args.svg, planSvg(problem, scene, result), "--svg");
      if (args.profile) {
        document["path_clearance"] = clearances(problem, scene, result.path);
        document["seed_path_clearance"] = clearances(problem, scene, result.seed_path);
      }
      if (args.history && document["optimized"].is_object()) {
        nlohmann::json paths = nlohmann::json::array();
        for (const Path& path : thinned(history))
          paths.push_back(pathJson(toProblemPath(problem, *scene.robot, path)));
        document["optimized"]["history"] = paths;
      }
    }
    emit(document, args.json, out);
    if (!args.quiet)
      err << "varplan: " << toString(result.status) << (result.message.empty() ? "" : ": " + result.message)
          << '\n';
    return exitCode(result.status);
  } catch (const InputError& error) {
    err << "varplan: error: " << error.what() << '\n';
    try {
      emit(failureJson(args.problem, PlanStatus::InvalidInput, error.what()), args.json, out);
    } catch (const InputError&) {
    }
    return exitCode(PlanStatus::InvalidInput);
  } catch (const std::exception& error) {
    err << "varplan: internal error: " << error.what() << '\n';
    emit(failureJson(args.problem, PlanStatus::InternalError, error.what()), "", out);
    return exitCode(PlanStatus::InternalError);
  }
}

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

int runCheck(const std::string& file, const std::vector<std::string>& sets, const std::string& path_file,
             std::ostream& out, std::ostream& err) {
  return guarded(err, [&] {
    const PluginRegistry registry = loadRegistry();
    const Problem problem = loadProblem(file, sets);
    const ResolvedPlugins resolved = resolvePlugins(problem, registry);
    for (const std::string& warning : resolved.warnings) err << "varplan: warning: " << warning << '\n';
    const Scene scene = buildScene(problem, registry);
    const CheckReport report = checkEndpoints(problem, scene);
    out << file << ": " << scene.robot->dof() << " joints, " << problem.world.obstacles.size()
        << " obstacles, plugins " << scene.robot_plugin << '/' << scene.collision_plugin << '/'
        << problem.plugins.seed << '/' << problem.plugins.solver << '\n';
    printEndpoint(report.start, *scene.backend, out);
    printEndpoint(report.goal, *scene.backend, out);
    if (!report.ok()) {
      err << "varplan: error: " << problem.where(report.failedKey()) << ": "
          << report.problemDescription(*scene.backend) << '\n';
      return 2;
    }
    out << "ok\n";
    if (!path_file.empty()) return checkPath(problem, scene, path_file, out);
    return 0;
  });
}

int runPlugins(std::ostream& out) {
  const PluginRegistry registry = loadRegistry();
  out << "searched:";
  for (const auto& directory : registry.searchedDirectories()) out << ' ' << directory.string();
  out << '\n';
  for (const PluginInfo& info : registry.plugins()) {
    out << std::left << std::setw(10) << toString(info.kind) << std::setw(16) << info.name << ' '
        << (info.library.empty() ? "(built in)" : info.library.string()) << "\n    " << info.description
        << '\n';
    for (const ParameterSpec& spec : info.parameters) {
      out << "    " << spec.name << " = " << toString(spec.default_value)
          << (spec.unit == ParameterUnit::Angle ? " rad" : "") << ": " << spec.description << '\n';
    }
  }
  for (const BrokenPlugin& broken : registry.brokenPlugins()) {
    out << "unusable " << broken.library.string() << ": " << broken.reason << '\n';
  }
  return 0;
}

}  // namespace

int run(int argc, char** argv, std::ostream& out, std::ostream& err) {
  CLI::App app{"varplan: variational path planning for robot arms"};
  app.require_subcommand(1);
  PlanArguments plan_args;
  CLI::App* plan_cmd = app.add_subcommand("plan", "plan a path for a problem file");
  plan_cmd->add_option("problem", plan_args.problem, "problem YAML file")->required();
  plan_cmd->add_option("--json", plan_args.json, "write the result JSON here instead of stdout");
  plan_cmd->add_option("--svg", plan_args.svg, "write an SVG picture of the plan (planar robots)");
  plan_cmd->add_option("--set", plan_args.sets, "override a problem key: section.key=value")->take_all();
  plan_cmd->add_option("--max-step", plan_args.max_step,
                       "densify the path: no joint moves more than this (angle_unit)");
  plan_cmd->add_flag("--quiet", plan_args.quiet, "no progress messages on stderr");
  plan_cmd->add_flag("--history", plan_args.history,
                     "add optimized.history: the path after accepted relaxation iterations (at most 25)");
  plan_cmd->add_flag("--profile", plan_args.profile,
                     "add path_clearance and seed_path_clearance: the distance at every path point");

  std::string check_file;
  std::vector<std::string> check_sets;
  CLI::App* check_cmd =
      app.add_subcommand("check", "validate a problem and its files; report start/goal clearance");
  check_cmd->add_option("problem", check_file, "problem YAML file")->required();
  check_cmd->add_option("--set", check_sets, "override a problem key: section.key=value")->take_all();
  std::string check_path;
  check_cmd->add_option(
      "--path", check_path,
      "also check the path of this result JSON: certified and densely sampled (exit 1 if it "
      "collides, leaves the limits or misses start/goal)");

  CLI::App* plugins_cmd =
      app.add_subcommand("plugins", "list the registered plugins and where they came from");

  ImportArguments import_args;
  CLI::App* import_cmd = app.add_subcommand(
      "import-moveit", "a MoveIt PlanningScene + MotionPlanRequest to PROBLEM.yaml and PROBLEM.world.yaml");
  import_cmd->add_option("scene", import_args.scene, "PlanningScene YAML")->required();
  import_cmd->add_option("request", import_args.request, "MotionPlanRequest YAML")->required();
  import_cmd->add_option("--robot", import_args.robot, "the robot's URDF")->required();
  import_cmd->add_option("--srdf", import_args.srdf, "the robot's SRDF (its disabled pairs are not checked)");
  import_cmd->add_option("-o,--output", import_args.output, "the problem file to write")->required();

  CompareArguments compare_args;
  CLI::App* compare_cmd = app.add_subcommand(
      "compare-backends",
      "distances, witnesses, gradients and plans of several collision backends side by side");
  compare_cmd->add_option("problem", compare_args.problem, "problem YAML file")->required();
  compare_cmd->add_option("--backends", compare_args.backends,
                          "comma-separated backends (default: planar_polygon,fcl,bullet or fcl,bullet)");
  compare_cmd->add_option("--samples", compare_args.samples, "random configurations (default 200)");
  compare_cmd->add_option("--set", compare_args.sets, "override a problem key: section.key=value")
      ->take_all();
  compare_cmd->add_option("--json", compare_args.json, "also write every sample and result as JSON here");
  compare_cmd->add_flag("!--no-plan", compare_args.plan, "skip planning with each backend");

  BenchArguments bench_args;
  CLI::App* bench_cmd = app.add_subcommand(
      "bench",
      "problems x pipelines x seeds; every path audited by one backend; rows and a Markdown summary");
  bench_cmd->add_option("problems", bench_args.problems, "problem YAML files");
  bench_cmd->add_option("--pipelines", bench_args.pipelines,
                        "comma-separated built-in pipelines (see --list)");
  bench_cmd->add_option("--pipeline", bench_args.custom,
                        "a custom pipeline NAME=key=value;key=value (repeatable)");
  bench_cmd->add_option("--seeds", bench_args.seeds, "RNG seeds 1..N per problem and pipeline (default 5)");
  bench_cmd->add_option("--backend", bench_args.backend, "one collision backend for every run and the audit");
  bench_cmd->add_option("--time-limit", bench_args.time_limit, "seed_planner.time_limit (s) for every run");
  bench_cmd->add_option("--set", bench_args.sets, "override a problem key in every run")->take_all();
  bench_cmd->add_option("--rows", bench_args.rows, "write one JSON line per run here");
  bench_cmd->add_option("--summary", bench_args.summary, "also write the Markdown summary here");
  bench_cmd->add_flag("--list", bench_args.list, "list the built-in pipelines");
  bench_cmd->add_flag("--quiet", bench_args.quiet, "no progress on stderr");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    out << app.help();
    return 0;
  } catch (const CLI::ParseError& e) {
    err << "varplan: error: " << e.what() << "\n"
        << "run 'varplan --help' for usage\n";
    return 2;
  }
  if (plan_cmd->parsed()) return runPlan(plan_args, out, err);
  if (check_cmd->parsed()) return runCheck(check_file, check_sets, check_path, out, err);
  if (plugins_cmd->parsed()) return runPlugins(out);
  if (import_cmd->parsed()) return runImportMoveIt(import_args, out, err);
  if (compare_cmd->parsed()) return runCompareBackends(compare_args, out, err);
  if (bench_cmd->parsed()) return runBench(bench_args, out, err);
  return 2;
}

}  // namespace varplan::cli
