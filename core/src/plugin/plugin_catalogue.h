#pragma once
// The registry's state: what is loaded, what manifests offer, what broke. Not thread-safe
// by itself: PluginRegistry holds `mutex` around every use.
#include <filesystem>
#include <map>
#include <mutex>
#include <utility>
#include <vector>

#include "varplan/plugin/plugin_manifest.h"
#include "varplan/plugin/plugin_registry.h"

namespace varplan {

namespace detail {
struct PluginCatalogue {
  using Key = std::pair<PluginKind, std::string>;
  struct Entry {
    PluginInfo info;
    RobotModelFactory robot;
    CollisionBackendFactory collision;
    SeedPlannerFactory seed;
    BvpSolverFactory solver;
    PathShortenerFactory shortener;
  };
  /** A plugin a library's manifest names, before the library is loaded. */
  struct Offer {
    std::filesystem::path library;
    RobotModelTraits robot_traits;
  };

  std::mutex mutex;
  std::map<Key, Entry> entries;  // never erased from: references to entries stay valid
  std::map<Key, Offer> offers;
  std::vector<std::filesystem::path> unloaded;  // libraries known by their manifest only
  std::vector<std::filesystem::path> loaded;
  std::vector<BrokenPlugin> broken;
  std::vector<std::filesystem::path> searched;
  std::filesystem::path loading;  // library whose entry point is running

  void add(Entry entry);
  bool load(const std::filesystem::path& library);
  /** Records the manifest's plugins as offered by the library, or loads it now when the
   *  manifest was written for another plugin ABI. */
  void offer(const std::filesystem::path& library, const PluginManifest& manifest);
  void loadOffered(std::filesystem::path library);  // by value: callers pass paths it erases
  void loadAllOffered();
  /** The entry, loading the library that offers it, or every library when none does. */
  const Entry* lookup(const Key& key);
  bool knows(const Key& key) const { return entries.count(key) != 0 || offers.count(key) != 0; }
};
}  // namespace detail

/** Registers into a catalogue whose mutex the caller holds. */
class CatalogueRegistrar : public PluginRegistrar {
 public:
  explicit CatalogueRegistrar(detail::PluginCatalogue& catalogue) : catalogue_(catalogue) {}
  void addRobotModel(const std::string& name, const std::string& description, RobotModelTraits traits,
                     RobotModelFactory factory) override;
  void addCollisionBackend(const std::string& name, const std::string& description,
                           std::vector<ParameterSpec> parameters, CollisionBackendFactory factory) override;
  void addSeedPlanner(const std::string& name, const std::string& description,
                      std::vector<ParameterSpec> parameters, SeedPlannerFactory factory) override;
  void addBvpSolver(const std::string& name, const std::string& description,
                    std::vector<ParameterSpec> parameters, BvpSolverFactory factory) override;
  void addPathShortener(const std::string& name, const std::string& description,
                        std::vector<ParameterSpec> parameters, PathShortenerFactory factory) override;

 private:
  detail::PluginCatalogue& catalogue_;
};

}  // namespace varplan
