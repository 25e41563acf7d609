// varplan plan: the pipeline on one problem, the result JSON of the contract.
#include <algorithm>
#include <cmath>
#include <memory>

#include "varplan/cli_support.h"
#include "varplan/command.h"
#include "varplan/plan_document.h"
#include "varplan/plugin/errors.h"
#include "varplan/progress_line.h"
#include "varplan/result_json.h"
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
  bool history = false;     ///< add optimized.history: the path after accepted iterations
  bool profile = false;     ///< add the clearance at every point of path and seed_path
  bool trajectory = false;  ///< add trajectory: the path timed under the joints' limits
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

void emit(const nlohmann::json& document, const std::string& json_path, std::ostream& out) {
  if (json_path.empty()) {
    out << document.dump(2) << '\n';
  } else {
    writeFile(json_path, document.dump(2) + "\n", "--json");
  }
}

/** --svg, --profile and --history: what needs the scene again. */
void addDiagnostics(const PlanArguments& args, const Problem& problem, const PluginRegistry& registry,
                    const PlanResult& result, const std::vector<Path>& history, nlohmann::json& document) {
  if ((args.svg.empty() && !args.profile && !args.history) || result.path.empty()) return;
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

int planAndReport(const PlanArguments& args, std::ostream& out, std::ostream& err) {
  const PluginRegistry registry = loadRegistry();
  const Problem problem = loadProblem(args.problem, args.sets);
  PlanOptions options;
  options.trajectory = args.trajectory;
  ProgressLine line(err, !args.quiet);
  if (!args.quiet) options.progress = [&line](const std::string& text) { line.message("varplan: " + text); };
  if (line.active()) options.status = [&line](const std::string& text) { line.show("varplan: " + text); };
  std::vector<Path> history;
  if (args.history) options.on_iterate = [&history](int, const Path& path) { history.push_back(path); };
  PlannedDocument planned = planDocument(problem, registry, options, args.max_step);
  const PlanResult& result = planned.result;
  addDiagnostics(args, problem, registry, result, history, planned.document);
  emit(planned.document, args.json, out);
  if (!args.quiet)
    line.message("varplan: " + toString(result.status) +
                 (result.message.empty() ? "" : ": " + result.message));
  return exitCode(result.status);
}

/** Like guarded(), and the failure is also written as the contract's result JSON. */
int runPlan(const PlanArguments& args, std::ostream& out, std::ostream& err) {
  try {
    return planAndReport(args, out, err);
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

}  // namespace

Command addPlanCommand(CLI::App& app) {
  auto args = std::make_shared<PlanArguments>();
  CLI::App* cmd = app.add_subcommand("plan", "plan a path for a problem file");
  cmd->add_option("problem", args->problem, "problem YAML file")->required();
  cmd->add_option("--json", args->json, "write the result JSON here instead of stdout");
  cmd->add_option("--svg", args->svg, "write an SVG picture of the plan (planar robots)");
  cmd->add_option("--set", args->sets, "override a problem key: section.key=value")->take_all();
  cmd->add_option("--max-step", args->max_step,
                  "densify the path: no joint moves more than this (angle_unit)");
  cmd->add_flag("--quiet", args->quiet, "no progress messages on stderr");
  cmd->add_flag("--history", args->history,
                "add optimized.history: the path after accepted relaxation iterations (at most 25)");
  cmd->add_flag(
      "--trajectory", args->trajectory,
      "add trajectory: the path timed under the velocity and acceleration limits (section trajectory)");
  cmd->add_flag("--profile", args->profile,
                "add path_clearance and seed_path_clearance: the distance at every path point");
  return {cmd, [args](std::ostream& out, std::ostream& err) { return runPlan(*args, out, err); }};
}

}  // namespace varplan::cli
