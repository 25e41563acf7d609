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

/** \brief Options of the fcl backend on meshes' triangles (mesh_model: triangles): the exact
 *  reference that the approximating models are checked against. */
inline CollisionOptions fclOnTriangles() {
  CollisionOptions options;
  options.parameters =
      ParameterSet({ParameterSpec{"mesh_model", std::string(), ""}}, "collision_backend.fcl");
  options.parameters.set("mesh_model", std::string("triangles"), "test");
  return options;
}

}  // namespace varplan::test
