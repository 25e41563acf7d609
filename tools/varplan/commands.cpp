#include "varplan/commands.h"

#include "varplan/command.h"

namespace varplan::cli {

int run(int argc, char** argv, std::ostream& out, std::ostream& err) {
  CLI::App app{"varplan: variational path planning for robot arms"};
  app.require_subcommand(1);
  const std::vector<Command> commands{addPlanCommand(app),
                                      addCheckCommand(app),
                                      addPluginsCommand(app),
                                      addImportMoveItCommand(app),
                                      addCompareBackendsCommand(app),
                                      addBenchCommand(app),
                                      addGoalPoseCommand(app),
                                      addViewCommand(app)};
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    out << app.help();
    return 0;
  } catch (const CLI::ParseError& e) {
    err << "varplan: error: " << e.what() << "\n"
        << "run 'varplan --help' for usage\n";
    return 2;
  }
  for (const Command& command : commands) {
    if (command.app->parsed()) return command.body(out, err);
  }
  return 2;
}

}  // namespace varplan::cli
