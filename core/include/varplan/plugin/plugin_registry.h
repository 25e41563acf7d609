#pragma once
/** \file
 * \brief Plugins by kind and name, loaded from shared libraries at run time.
 */
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "varplan/plugin/boundary_value_problem.h"
#include "varplan/plugin/collision_backend.h"
#include "varplan/plugin/parameters.h"
#include "varplan/plugin/path_shortener.h"
#include "varplan/plugin/robot_model.h"
#include "varplan/plugin/seed_planner.h"

namespace varplan {

using RobotModelFactory = std::function<std::unique_ptr<RobotModel>(const RobotSource&)>;
using CollisionBackendFactory = std::function<std::unique_ptr<CollisionBackend>(
    const RobotModel&, const World&, const CollisionOptions&)>;
using SeedPlannerFactory = std::function<std::unique_ptr<SeedPlanner>()>;
using BvpSolverFactory = std::function<std::unique_ptr<BvpSolver>()>;
using PathShortenerFactory = std::function<std::unique_ptr<PathShortener>()>;

/** \brief What a robot-model plugin reads, and the collision backend that suits it, so that
 *  a problem naming no plugins gets them from its robot file alone. */
struct RobotModelTraits {
  std::vector<std::string> file_extensions;  ///< robot files it reads, e.g. ".urdf" (lower case)
  std::string default_collision;             ///< the collision backend used when none is named
};

enum class PluginKind { RobotModel, CollisionBackend, SeedPlanner, BvpSolver, PathShortener };
/** \brief "robot", "collision", "seed", "solver" or "shortener": the keys of the problem's plugins section.
 */
std::string toString(PluginKind kind);

struct PluginInfo {
  PluginKind kind;
  std::string name;
  std::string description;
  std::filesystem::path library;  ///< the file it came from; empty when registered in code
  std::vector<ParameterSpec> parameters;
  RobotModelTraits robot_traits;  ///< robot models only
};

/** \brief A plugin library that could not be used, and why. */
struct BrokenPlugin {
  std::filesystem::path library;
  std::string reason;
};

/** \brief What a plugin library's entry point registers its factories with. */
class PluginRegistrar {
 public:
  virtual ~PluginRegistrar();
  virtual void addRobotModel(const std::string& name, const std::string& description, RobotModelTraits traits,
                             RobotModelFactory factory) = 0;
  virtual void addCollisionBackend(const std::string& name, const std::string& description,
                                   std::vector<ParameterSpec> parameters,
                                   CollisionBackendFactory factory) = 0;
  virtual void addSeedPlanner(const std::string& name, const std::string& description,
                              std::vector<ParameterSpec> parameters, SeedPlannerFactory factory) = 0;
  virtual void addBvpSolver(const std::string& name, const std::string& description,
                            std::vector<ParameterSpec> parameters, BvpSolverFactory factory) = 0;
  virtual void addPathShortener(const std::string& name, const std::string& description,
                                std::vector<ParameterSpec> parameters, PathShortenerFactory factory) = 0;
};

namespace detail {
struct PluginCatalogue;  // the registry's state, defined in core's sources
}

/** \brief The catalogue of plugins: factories by kind and name.
 *
 * Libraries are loaded once per process and never unloaded, so the loader
 * outlives every object a plugin created (class_loader's lesson). A library with
 * a manifest beside it (plugin_manifest.h) is loaded only when one of its plugins
 * is first asked for; one without is loaded when found. The first plugin found
 * under a name wins; later ones are recorded as shadowed. Lookups may load a
 * library, so they are serialised: a registry can be shared between threads.
 */
class PluginRegistry : public PluginRegistrar {
 public:
  PluginRegistry();
  ~PluginRegistry() override;
  PluginRegistry(PluginRegistry&&) noexcept;
  PluginRegistry& operator=(PluginRegistry&&) noexcept;

  /** \brief The directories searched by default: each entry of VARPLAN_PLUGIN_PATH
   *  (colon-separated), then lib/varplan/plugins beside the core library. */
  static std::vector<std::filesystem::path> defaultSearchPath();
  /** \brief The folder of the core library itself (empty if it cannot be found): the root
   *  from which the plugins, the CLI and the viewer's files are found, in the build tree and
   *  the install prefix alike. */
  static std::filesystem::path coreLibraryDirectory();

  /** \brief Finds every varplan_plugin_*.so in the directories, in order: those with a
   *  manifest are noted for later, the others loaded now. */
  void loadFrom(const std::vector<std::filesystem::path>& directories);
  /** \brief Loads one library now; a failure is recorded in brokenPlugins() and returned false. */
  bool loadLibrary(const std::filesystem::path& library);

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

  /** \brief Throw InputError(where, ...) naming the plugin, where the registry looked
   *  and what exists, when no plugin of that kind has that name. */
  std::unique_ptr<RobotModel> createRobotModel(const std::string& name, const RobotSource& source,
                                               const std::string& where = "plugins.robot") const;
  std::unique_ptr<CollisionBackend> createCollisionBackend(
      const std::string& name, const RobotModel& robot, const World& world, const CollisionOptions& options,
      const std::string& where = "plugins.collision") const;
  std::unique_ptr<SeedPlanner> createSeedPlanner(const std::string& name,
                                                 const std::string& where = "plugins.seed") const;
  std::unique_ptr<BvpSolver> createBvpSolver(const std::string& name,
                                             const std::string& where = "plugins.solver") const;
  std::unique_ptr<PathShortener> createPathShortener(const std::string& name,
                                                     const std::string& where = "plugins.shortener") const;

  /** \brief Whether a plugin of that kind and name exists (a manifest's word suffices). */
  bool has(PluginKind kind, const std::string& name) const;
  /** \brief The robot-model plugin that reads files with this file's extension (the first by
   *  name); throws InputError at `where` when none does. */
  std::string robotModelForFile(const std::filesystem::path& file, const std::string& where) const;
  /** \brief Description of a registered plugin; throws InputError when unknown. */
  const PluginInfo& info(PluginKind kind, const std::string& name, const std::string& where) const;
  /** \brief Every plugin, with its description: loads every library. */
  std::vector<PluginInfo> plugins() const;
  std::vector<BrokenPlugin> brokenPlugins() const;
  std::vector<std::filesystem::path> searchedDirectories() const;
  /** \brief The libraries loaded so far, in the order they were loaded. */
  std::vector<std::filesystem::path> loadedLibraries() const;

 private:
  std::unique_ptr<detail::PluginCatalogue> catalogue_;  // behind a pointer: const lookups load libraries
};

}  // namespace varplan
