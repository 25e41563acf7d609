// varplan plugins: what the registry found, where, and what each plugin takes.
#include <iomanip>
#include <memory>

#include "varplan/cli_support.h"
#include "varplan/command.h"

namespace varplan::cli {
namespace {

void printParameters(const PluginInfo& info, std::ostream& out) {
  for (const ParameterSpec& spec : info.parameters) {
    out << "    " << spec.name << " = " << toString(spec.default_value)
        << (spec.unit == ParameterUnit::Angle ? " rad" : "");
    const std::string allowed = describeAllowed(spec);
    if (!allowed.empty()) out << " (" << allowed << ")";
    out << ": " << spec.description << '\n';
  }
}

int runPlugins(bool parameters, std::ostream& out) {
  const PluginRegistry registry = loadRegistry();
  out << "searched:";
  for (const auto& directory : registry.searchedDirectories()) out << ' ' << directory.string();
  out << '\n';
  for (const PluginInfo& info : registry.plugins()) {
    out << std::left << std::setw(10) << toString(info.kind) << std::setw(16) << info.name << ' '
        << (info.library.empty() ? "(built in)" : info.library.string()) << "\n    " << info.description
        << '\n';
    if (parameters) printParameters(info, out);
  }
  for (const BrokenPlugin& broken : registry.brokenPlugins()) {
    out << "unusable " << broken.library.string() << ": " << broken.reason << '\n';
  }
  return 0;
}

}  // namespace

Command addPluginsCommand(CLI::App& app) {
  auto parameters = std::make_shared<bool>(false);
  CLI::App* cmd = app.add_subcommand("plugins", "list the registered plugins and where they came from");
  cmd->add_flag("--parameters", *parameters, "also list each plugin's parameters: default, range or choices");
  return {cmd, [parameters](std::ostream& out, std::ostream&) { return runPlugins(*parameters, out); }};
}

}  // namespace varplan::cli
