#include "plugin_catalogue.h"

#include <dlfcn.h>

#include <algorithm>

#include "varplan/plugin/plugin_api.h"

namespace varplan {
namespace fs = std::filesystem;
using detail::PluginCatalogue;

void PluginCatalogue::add(Entry entry) {
  entry.info.library = loading;
  Key key{entry.info.kind, entry.info.name};
  const std::string what = toString(entry.info.kind) + " plugin '" + entry.info.name + "'";
  if (entries.count(key) != 0) {
    broken.push_back(
        {loading, what + " is shadowed by the one from " + entries.at(key).info.library.string()});
    return;
  }
  auto offered = offers.find(key);
  if (offered != offers.end() && offered->second.library != loading) {
    broken.push_back({loading, what + " is shadowed by the one from " + offered->second.library.string()});
    return;
  }
  for (const ParameterSpec& spec : entry.info.parameters) {  // a plugin author's mistake, caught at load
    const std::string wrong = checkAllowed(spec, spec.default_value);
    if (!wrong.empty()) {
      broken.push_back({loading, what + ": the default of " + spec.name + " " + wrong});
      return;
    }
  }
  if (offered != offers.end()) offers.erase(offered);
  entries.emplace(std::move(key), std::move(entry));
}

bool PluginCatalogue::load(const fs::path& library) {
  // Loaded once per process and never closed: objects made by a plugin may live
  // until exit, and their code must stay mapped.
  void* handle = dlopen(library.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const char* why = dlerror();
    broken.push_back({library, std::string("dlopen failed: ") + (why ? why : "unknown error")});
    return false;
  }
  loaded.push_back(library);
  using AbiFunction = int (*)();
  using RegisterFunction = void (*)(PluginRegistrar&);
  auto abi = reinterpret_cast<AbiFunction>(dlsym(handle, "varplan_plugin_abi_version"));
  auto entry = reinterpret_cast<RegisterFunction>(dlsym(handle, "varplan_register_plugins"));
  if (abi == nullptr || entry == nullptr) {
    broken.push_back({library,
                      "not a varplan plugin: it lacks varplan_plugin_abi_version or "
                      "varplan_register_plugins (use VARPLAN_REGISTER_PLUGINS)"});
    return false;
  }
  if (abi() != kPluginAbiVersion) {
    broken.push_back({library, "built for plugin ABI version " + std::to_string(abi()) +
                                   ", this varplan core has version " + std::to_string(kPluginAbiVersion) +
                                   ": rebuild the plugin"});
    return false;
  }
  loading = library;
  CatalogueRegistrar registrar(*this);
  try {
    entry(registrar);
  } catch (const std::exception& error) {
    broken.push_back({library, std::string("its registration threw: ") + error.what()});
    loading.clear();
    return false;
  }
  loading.clear();
  return true;
}

void PluginCatalogue::offer(const fs::path& library, const PluginManifest& manifest) {
  if (manifest.abi_version != kPluginAbiVersion) {
    load(library);  // which says what is wrong with it, if anything
    return;
  }
  for (const ManifestEntry& item : manifest.entries) {
    Key key{item.kind, item.name};
    if (knows(key)) continue;  // shadowed: said when the library loads, if it ever does
    offers.emplace(std::move(key), Offer{library, item.robot_traits});
  }
  unloaded.push_back(library);
}

void PluginCatalogue::loadOffered(fs::path library) {
  const auto it = std::find(unloaded.begin(), unloaded.end(), library);
  if (it == unloaded.end()) return;
  unloaded.erase(it);
  const bool ok = load(library);
  for (auto offer = offers.begin(); offer != offers.end();) {
    if (offer->second.library != library) {
      ++offer;
      continue;
    }
    if (ok) {
      broken.push_back({library, "its manifest offers " + toString(offer->first.first) + " plugin '" +
                                     offer->first.second +
                                     "', which the library does not register: the manifest is stale"});
    }
    offer = offers.erase(offer);
  }
}

void PluginCatalogue::loadAllOffered() {
  while (!unloaded.empty()) loadOffered(unloaded.front());
}

const PluginCatalogue::Entry* PluginCatalogue::lookup(const Key& key) {
  if (auto it = entries.find(key); it != entries.end()) return &it->second;
  if (auto offered = offers.find(key); offered != offers.end()) loadOffered(offered->second.library);
  if (entries.count(key) == 0) loadAllOffered();
  const auto it = entries.find(key);
  return it == entries.end() ? nullptr : &it->second;
}

void CatalogueRegistrar::addRobotModel(const std::string& name, const std::string& description,
                                       RobotModelTraits traits, RobotModelFactory factory) {
  PluginCatalogue::Entry entry{
      {PluginKind::RobotModel, name, description, {}, {}, std::move(traits)}, {}, {}, {}, {}, {}};
  entry.robot = std::move(factory);
  catalogue_.add(std::move(entry));
}

void CatalogueRegistrar::addCollisionBackend(const std::string& name, const std::string& description,
                                             std::vector<ParameterSpec> parameters,
                                             CollisionBackendFactory factory) {
  PluginCatalogue::Entry entry{
      {PluginKind::CollisionBackend, name, description, {}, std::move(parameters), {}}, {}, {}, {}, {}, {}};
  entry.collision = std::move(factory);
  catalogue_.add(std::move(entry));
}

void CatalogueRegistrar::addSeedPlanner(const std::string& name, const std::string& description,
                                        std::vector<ParameterSpec> parameters, SeedPlannerFactory factory) {
  PluginCatalogue::Entry entry{
      {PluginKind::SeedPlanner, name, description, {}, std::move(parameters), {}}, {}, {}, {}, {}, {}};
  entry.seed = std::move(factory);
  catalogue_.add(std::move(entry));
}

void CatalogueRegistrar::addBvpSolver(const std::string& name, const std::string& description,
                                      std::vector<ParameterSpec> parameters, BvpSolverFactory factory) {
  const ParameterSpec time_limit = BvpSolver::timeLimitParameter();
  if (std::none_of(parameters.begin(), parameters.end(),
                   [&time_limit](const ParameterSpec& spec) { return spec.name == time_limit.name; })) {
    parameters.push_back(time_limit);
  }
  PluginCatalogue::Entry entry{
      {PluginKind::BvpSolver, name, description, {}, std::move(parameters), {}}, {}, {}, {}, {}, {}};
  entry.solver = std::move(factory);
  catalogue_.add(std::move(entry));
}

void CatalogueRegistrar::addPathShortener(const std::string& name, const std::string& description,
                                          std::vector<ParameterSpec> parameters,
                                          PathShortenerFactory factory) {
  PluginCatalogue::Entry entry{
      {PluginKind::PathShortener, name, description, {}, std::move(parameters), {}}, {}, {}, {}, {}, {}};
  entry.shortener = std::move(factory);
  catalogue_.add(std::move(entry));
}

}  // namespace varplan
