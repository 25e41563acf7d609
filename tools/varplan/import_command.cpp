#include <fstream>

#include "varplan/guarded.h"
#include "varplan/moveit_import.h"
#include "varplan/plugin/errors.h"
#include "varplan/plugin/plugin_registry.h"
#include "varplan/spatial_commands.h"

namespace varplan::cli {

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

}  // namespace varplan::cli
