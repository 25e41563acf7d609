#pragma once
/** \file
 * \brief What a plugin library registers, written beside it at build time, so that the
 *  registry can pick the libraries a problem needs without loading every one.
 *
 * The manifest of `varplan_plugin_x.so` is `varplan_plugin_x.manifest`, text:
 * \code
 * varplan-plugin-manifest 1
 * abi 4
 * plugin robot urdf
 * robot-files urdf .urdf .xml
 * robot-collision urdf fcl
 * \endcode
 * It is a hint, never the truth: a library is still checked when it loads, and a name
 * no manifest offers makes the registry load every library before it says "unknown".
 */
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "varplan/plugin/plugin_registry.h"

namespace varplan {

struct ManifestEntry {
  PluginKind kind;
  std::string name;
  RobotModelTraits robot_traits;  ///< robot models only
};

struct PluginManifest {
  int abi_version = 0;
  std::vector<ManifestEntry> entries;
};

/** \brief `dir/varplan_plugin_x.so` -> `dir/varplan_plugin_x.manifest`. */
std::filesystem::path manifestPathFor(const std::filesystem::path& library);

/** \brief The manifest's text; throws std::invalid_argument for a name with white space. */
std::string formatManifest(const PluginManifest& manifest);

/** \brief The manifest in the text; nullopt when the text is not one (the library is then
 *  loaded to learn what it holds). */
std::optional<PluginManifest> parseManifest(const std::string& text);

/** \brief The manifest beside the library; nullopt when absent or unreadable. */
std::optional<PluginManifest> readManifestFor(const std::filesystem::path& library);

}  // namespace varplan
