#pragma once
// Validating a plugin's problem-file section against the parameters it declares.
#include <map>
#include <string>

#include "varplan/pipeline/problem.h"
#include "varplan/plugin/plugin_registry.h"

namespace varplan::detail {

/** \brief The plugin's effective parameters: its defaults, overridden by its section
 *  (`<group>.<plugin>` in the problem), every key checked against the plugin's specs. */
ParameterSet pluginParameters(const Problem& problem, const PluginInfo& plugin, const std::string& group,
                              const std::map<std::string, PluginSection>& sections);

/** \brief Sections naming plugins of `kind` that are not registered (for warnings). */
std::vector<std::string> sectionsWithoutPlugin(const PluginRegistry& registry, PluginKind kind,
                                               const std::string& group,
                                               const std::map<std::string, PluginSection>& sections);

}  // namespace varplan::detail
