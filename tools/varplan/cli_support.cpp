#include "varplan/cli_support.h"

#include <fstream>
#include <sstream>

#include "varplan/plugin/errors.h"

namespace varplan::cli {

PluginRegistry loadRegistry() {
  PluginRegistry registry;
  registry.loadFrom(PluginRegistry::defaultSearchPath());
  return registry;
}

void writeFile(const std::string& path, const std::string& text, const std::string& option) {
  std::ofstream file(path);
  if (!file || !(file << text)) throw InputError(option + " " + path, "cannot write the file");
}

std::vector<std::string> split(const std::string& text, char by) {
  std::vector<std::string> parts;
  std::stringstream stream(text);
  for (std::string part; std::getline(stream, part, by);) {
    if (!part.empty()) parts.push_back(part);
  }
  return parts;
}

}  // namespace varplan::cli
