// varplan_plugin_manifest LIBRARY: writes LIBRARY's manifest beside it (plugin_manifest.h),
// from what the library registers when loaded. The build runs it after linking each plugin.
#include <filesystem>
#include <fstream>
#include <iostream>

#include "varplan/plugin/plugin_api.h"
#include "varplan/plugin/plugin_manifest.h"

namespace {
namespace fs = std::filesystem;

/** Writes through a temporary file and a rename, so a reader never sees half a manifest. */
bool writeAtomically(const fs::path& file, const std::string& text) {
  const fs::path temporary = fs::path(file).concat(".tmp");
  {
    std::ofstream out(temporary);
    if (!(out << text)) return false;
  }
  std::error_code error;
  fs::rename(temporary, file, error);
  return !error;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: varplan_plugin_manifest LIBRARY.so\n";
    return 2;
  }
  const fs::path library = fs::absolute(argv[1]);
  varplan::PluginRegistry registry;
  registry.loadLibrary(library);
  for (const varplan::BrokenPlugin& broken : registry.brokenPlugins()) {
    std::cerr << broken.library.string() << ": " << broken.reason << '\n';
  }
  if (!registry.brokenPlugins().empty()) return 1;
  varplan::PluginManifest manifest{varplan::kPluginAbiVersion, {}};
  for (const varplan::PluginInfo& info : registry.plugins()) {
    manifest.entries.push_back({info.kind, info.name, info.robot_traits});
  }
  const fs::path file = varplan::manifestPathFor(library);
  if (!writeAtomically(file, varplan::formatManifest(manifest))) {
    std::cerr << file.string() << ": cannot write the manifest\n";
    return 1;
  }
  return 0;
}
