#pragma once
// Every plugin the build produced, loaded once per test process.
#include "varplan/plugin/plugin_registry.h"

namespace varplan::test {

inline const PluginRegistry& installedPlugins() {
  static const PluginRegistry instance = [] {
    PluginRegistry r;
    r.loadFrom(PluginRegistry::defaultSearchPath());
    return r;
  }();
  return instance;
}

}  // namespace varplan::test
