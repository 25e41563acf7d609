// varplan view: a result drawn in 3D, one self-contained HTML page that works offline.
#include <memory>

#include "varplan/cli_support.h"
#include "varplan/command.h"
#include "varplan/guarded.h"
#include "varplan/plugin/errors.h"
#include "varplan/result_json.h"
#include "varplan/view_data.h"

namespace varplan::cli {
namespace {

struct ViewArguments {
  std::string problem;
  std::string result;
  std::string output;
  std::vector<std::string> sets;
};

int runView(const ViewArguments& args, std::ostream& err) {
  return guarded(err, [&] {
    const nlohmann::json result = readResultDocument(args.result, "RESULT");
    const PluginRegistry registry = loadRegistry();
    const Problem problem = loadProblem(args.problem, args.sets);
    const Scene scene = buildScene(problem, registry);
    const std::string title = std::filesystem::path(args.problem).filename().string() + " (" +
                              result.value("status", std::string("?")) + ")";
    nlohmann::json data;
    try {
      data = viewData(problem, scene, result);
    } catch (const InputError& error) {  // what is wrong is in the result: name its file
      throw InputError("RESULT " + args.result, error.message());
    }
    writeFile(args.output, viewPage(data, title), "-o");
    return 0;
  });
}

}  // namespace

Command addViewCommand(CLI::App& app) {
  auto args = std::make_shared<ViewArguments>();
  CLI::App* cmd = app.add_subcommand(
      "view", "write a self-contained HTML page that shows a result in 3D (the arm moving along the path)");
  cmd->add_option("problem", args->problem, "problem YAML file")->required();
  cmd->add_option("result", args->result, "result JSON of `varplan plan`")->required();
  cmd->add_option("-o,--output", args->output, "the HTML file to write")->required();
  cmd->add_option("--set", args->sets, "override a problem key as `plan` did: section.key=value")->take_all();
  return {cmd, [args](std::ostream&, std::ostream& err) { return runView(*args, err); }};
}

}  // namespace varplan::cli
