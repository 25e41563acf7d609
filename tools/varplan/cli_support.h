#pragma once
// Helpers the CLI's commands share.
#include <string>
#include <vector>

#include "varplan/plugin/plugin_registry.h"

namespace varplan::cli {

/** Every plugin on the default search path. */
PluginRegistry loadRegistry();
/** Writes text to a file; InputError naming the option when it cannot. */
void writeFile(const std::string& path, const std::string& text, const std::string& option);
/** The non-empty parts of text between separators. */
std::vector<std::string> split(const std::string& text, char by);

}  // namespace varplan::cli
