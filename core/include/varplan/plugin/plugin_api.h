#pragma once
/** \file
 * \brief What a plugin library includes to export its entry points.
 *
 * A plugin library defines exactly one
 * \code
 * VARPLAN_REGISTER_PLUGINS(registrar) { registrar.addSeedPlanner(...); }
 * \endcode
 * which exports varplan_plugin_abi_version() (checked by the loader before
 * anything else is called) and varplan_register_plugins(). Build the library
 * with varplan_add_plugin() so that every other symbol stays hidden.
 */
#include "varplan/plugin/plugin_registry.h"

namespace varplan {
/** \brief Bumped whenever an interface in core changes its layout or virtual table. */
inline constexpr int kPluginAbiVersion = 7;
}  // namespace varplan

#define VARPLAN_PLUGIN_EXPORT extern "C" __attribute__((visibility("default")))

#define VARPLAN_REGISTER_PLUGINS(registrar)                \
  VARPLAN_PLUGIN_EXPORT int varplan_plugin_abi_version() { \
    return ::varplan::kPluginAbiVersion;                   \
  }                                                        \
  VARPLAN_PLUGIN_EXPORT void varplan_register_plugins(::varplan::PluginRegistrar& registrar)
