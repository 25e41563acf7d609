#pragma once
// One subcommand of the varplan CLI, in a file of its own: it declares its options on the
// app and returns what runs when it is the one parsed.
#include <CLI/CLI.hpp>

#include <functional>
#include <ostream>

namespace varplan::cli {

using CommandBody = std::function<int(std::ostream& out, std::ostream& err)>;

struct Command {
  CLI::App* app = nullptr;
  CommandBody body;
};

Command addPlanCommand(CLI::App& app);
Command addCheckCommand(CLI::App& app);
Command addPluginsCommand(CLI::App& app);
Command addImportMoveItCommand(CLI::App& app);
Command addCompareBackendsCommand(CLI::App& app);
Command addBenchCommand(CLI::App& app);
Command addGoalPoseCommand(CLI::App& app);
Command addViewCommand(CLI::App& app);

}  // namespace varplan::cli
