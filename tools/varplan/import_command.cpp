// varplan import-moveit: a MoveIt PlanningScene + MotionPlanRequest as a varplan problem.
#include <fstream>
#include <memory>

#include "varplan/command.h"
#include "varplan/guarded.h"
#include "varplan/moveit_import.h"
#include "varplan/plugin/errors.h"
#include "varplan/plugin/plugin_registry.h"

namespace varplan::cli {
namespace {

struct ImportArguments {
  std::string scene;
  std::string request;
  std::string robot;
  std::string srdf;
  std::string output;
};

int runImportMoveIt(const ImportArguments& args, std::ostream& out, std::ostream& err) {
  return guarded(err, [&] {
    PluginRegistry registry;
    registry.loadFrom(PluginRegistry::defaultSearchPath());
    RobotSource source;
    source.file = args.robot;
    source.srdf = args.srdf;
    const auto robot = registry.createRobotModel("urdf", source, "--robot " + args.robot);
    MoveItImportRequest request{args.scene, args.request, args.robot, args.srdf, args.output};
    const MoveItImport imported = importMoveIt(request, *robot);
    for (const auto& [path, text] : {std::pair{std::filesystem::path(args.output), imported.problem_yaml},
                                     std::pair{imported.world_file, imported.world_yaml}}) {
      std::ofstream file(path);
      if (!file || !(file << text)) throw InputError("-o " + path.string(), "cannot write the file");
    }
    out << args.output << ": " << robot->dof() << " joints, " << imported.objects << " objects in "
        << imported.world_file.string() << ", " << imported.allowed_pairs << " allowed link pairs\n";
    return 0;
  });
}

}  // namespace

Command addImportMoveItCommand(CLI::App& app) {
  auto args = std::make_shared<ImportArguments>();
  CLI::App* cmd = app.add_subcommand(
      "import-moveit", "a MoveIt PlanningScene + MotionPlanRequest to PROBLEM.yaml and PROBLEM.world.yaml");
  cmd->add_option("scene", args->scene, "PlanningScene YAML")->required();
  cmd->add_option("request", args->request, "MotionPlanRequest YAML")->required();
  cmd->add_option("--robot", args->robot, "the robot's URDF")->required();
  cmd->add_option("--srdf", args->srdf, "the robot's SRDF (its disabled pairs are not checked)");
  cmd->add_option("-o,--output", args->output, "the problem file to write")->required();
  return {cmd, [args](std::ostream& out, std::ostream& err) { return runImportMoveIt(*args, out, err); }};
}

}  // namespace varplan::cli
