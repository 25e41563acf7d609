#include "varplan/plugin/plugin_registry.h"

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <sstream>

#include "plugin_catalogue.h"
#include "varplan/plugin/errors.h"

namespace varplan {
namespace fs = std::filesystem;

PluginRegistrar::~PluginRegistrar() = default;

std::string toString(PluginKind kind) {
  switch (kind) {
    case PluginKind::RobotModel: return "robot";
    case PluginKind::CollisionBackend: return "collision";
    case PluginKind::SeedPlanner: return "seed";
    case PluginKind::BvpSolver: return "solver";
    case PluginKind::PathShortener: return "shortener";
  }
  return "unknown";
}

PluginRegistry::PluginRegistry() : catalogue_(std::make_unique<detail::PluginCatalogue>()) {}
PluginRegistry::~PluginRegistry() = default;
PluginRegistry::PluginRegistry(PluginRegistry&&) noexcept = default;
PluginRegistry& PluginRegistry::operator=(PluginRegistry&&) noexcept = default;

std::vector<fs::path> PluginRegistry::defaultSearchPath() {
  std::vector<fs::path> directories;
  if (const char* env = std::getenv("VARPLAN_PLUGIN_PATH")) {
    std::stringstream entries(env);
    for (std::string entry; std::getline(entries, entry, ':');) {
      if (!entry.empty()) directories.emplace_back(entry);
    }
  }
  const fs::path core = coreLibraryDirectory();
  if (!core.empty()) directories.push_back(core / "varplan" / "plugins");
  return directories;
}

fs::path PluginRegistry::coreLibraryDirectory() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&PluginRegistry::coreLibraryDirectory), &info) == 0 ||
      info.dli_fname == nullptr)
    return {};
  std::error_code error;
  return fs::weakly_canonical(fs::absolute(fs::path(info.dli_fname)), error).parent_path();
}

namespace {

std::vector<fs::path> pluginLibrariesIn(const fs::path& directory) {
  std::vector<fs::path> libraries;
  std::error_code error;
  if (!fs::is_directory(directory, error)) return libraries;
  for (const auto& entry : fs::directory_iterator(directory, error)) {
    const std::string file = entry.path().filename().string();
    if (file.rfind("varplan_plugin_", 0) == 0 && entry.path().extension() == ".so") {
      libraries.push_back(entry.path());
    }
  }
  std::sort(libraries.begin(), libraries.end());  // deterministic order
  return libraries;
}

}  // namespace

void PluginRegistry::loadFrom(const std::vector<fs::path>& directories) {
  std::lock_guard lock(catalogue_->mutex);
  for (const fs::path& directory : directories) {
    catalogue_->searched.push_back(directory);
    for (const fs::path& library : pluginLibrariesIn(directory)) {
      if (const auto manifest = readManifestFor(library)) {
        catalogue_->offer(library, *manifest);
      } else {
        catalogue_->load(library);
      }
    }
  }
}

bool PluginRegistry::loadLibrary(const fs::path& library) {
  std::lock_guard lock(catalogue_->mutex);
  return catalogue_->load(library);
}

void PluginRegistry::addRobotModel(const std::string& name, const std::string& description,
                                   RobotModelTraits traits, RobotModelFactory factory) {
  std::lock_guard lock(catalogue_->mutex);
  CatalogueRegistrar(*catalogue_).addRobotModel(name, description, std::move(traits), std::move(factory));
}

void PluginRegistry::addCollisionBackend(const std::string& name, const std::string& description,
                                         std::vector<ParameterSpec> parameters,
                                         CollisionBackendFactory factory) {
  std::lock_guard lock(catalogue_->mutex);
  CatalogueRegistrar(*catalogue_)
      .addCollisionBackend(name, description, std::move(parameters), std::move(factory));
}

void PluginRegistry::addSeedPlanner(const std::string& name, const std::string& description,
                                    std::vector<ParameterSpec> parameters, SeedPlannerFactory factory) {
  std::lock_guard lock(catalogue_->mutex);
  CatalogueRegistrar(*catalogue_)
      .addSeedPlanner(name, description, std::move(parameters), std::move(factory));
}

void PluginRegistry::addBvpSolver(const std::string& name, const std::string& description,
                                  std::vector<ParameterSpec> parameters, BvpSolverFactory factory) {
  std::lock_guard lock(catalogue_->mutex);
  CatalogueRegistrar(*catalogue_).addBvpSolver(name, description, std::move(parameters), std::move(factory));
}

void PluginRegistry::addPathShortener(const std::string& name, const std::string& description,
                                      std::vector<ParameterSpec> parameters, PathShortenerFactory factory) {
  std::lock_guard lock(catalogue_->mutex);
  CatalogueRegistrar(*catalogue_)
      .addPathShortener(name, description, std::move(parameters), std::move(factory));
}

namespace {

/** The first robot model (by name) whose traits list the extension, in what is loaded or offered. */
std::string robotReading(const detail::PluginCatalogue& catalogue, const std::string& extension) {
  std::map<std::string, const RobotModelTraits*> robots;
  for (const auto& [key, offer] : catalogue.offers) {
    if (key.first == PluginKind::RobotModel) robots[key.second] = &offer.robot_traits;
  }
  for (const auto& [key, entry] : catalogue.entries) {
    if (key.first == PluginKind::RobotModel) robots[key.second] = &entry.info.robot_traits;
  }
  for (const auto& [name, traits] : robots) {
    const auto& known = traits->file_extensions;
    if (std::find(known.begin(), known.end(), extension) != known.end()) return name;
  }
  return "";
}

}  // namespace

std::string PluginRegistry::robotModelForFile(const fs::path& file, const std::string& where) const {
  std::string extension = file.extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  std::lock_guard lock(catalogue_->mutex);
  std::string reader = robotReading(*catalogue_, extension);
  if (reader.empty()) {
    catalogue_->loadAllOffered();
    reader = robotReading(*catalogue_, extension);
  }
  if (!reader.empty()) return reader;
  std::string readers;
  for (const auto& [key, entry] : catalogue_->entries) {
    if (key.first != PluginKind::RobotModel) continue;
    for (const std::string& e : entry.info.robot_traits.file_extensions)
      readers += (readers.empty() ? "" : ", ") + e + " (" + key.second + ")";
  }
  throw InputError(where, "no robot-model plugin reads '" + extension + "' files (installed: " +
                              (readers.empty() ? "none" : readers) + "); name one in plugins.robot");
}

bool PluginRegistry::has(PluginKind kind, const std::string& name) const {
  std::lock_guard lock(catalogue_->mutex);
  if (catalogue_->knows({kind, name})) return true;
  catalogue_->loadAllOffered();
  return catalogue_->knows({kind, name});
}

namespace {

[[noreturn]] void throwUnknown(const detail::PluginCatalogue& catalogue, PluginKind kind,
                               const std::string& name, const std::string& where) {
  std::ostringstream message;
  message << "unknown " << toString(kind) << " plugin '" << name << "'; available:";
  bool any = false;
  for (const auto& [key, entry] : catalogue.entries) {
    if (key.first != kind) continue;
    message << (any ? ", " : " ") << key.second;
    any = true;
  }
  if (!any) message << " none";
  message << "; searched:";
  if (catalogue.searched.empty()) message << " nothing (no plugin directory was searched)";
  for (const fs::path& directory : catalogue.searched) message << ' ' << directory.string();
  for (const BrokenPlugin& broken : catalogue.broken) {
    message << "; unusable " << broken.library.string() << ": " << broken.reason;
  }
  throw InputError(where, message.str());
}

/** The entry (its library loaded if need be); throws InputError at `where` when unknown. */
const detail::PluginCatalogue::Entry& findEntry(detail::PluginCatalogue& catalogue, PluginKind kind,
                                                const std::string& name, const std::string& where) {
  std::lock_guard lock(catalogue.mutex);
  if (const auto* entry = catalogue.lookup({kind, name})) return *entry;
  throwUnknown(catalogue, kind, name, where);
}

}  // namespace

const PluginInfo& PluginRegistry::info(PluginKind kind, const std::string& name,
                                       const std::string& where) const {
  return findEntry(*catalogue_, kind, name, where).info;
}

std::vector<PluginInfo> PluginRegistry::plugins() const {
  std::lock_guard lock(catalogue_->mutex);
  catalogue_->loadAllOffered();
  std::vector<PluginInfo> out;
  for (const auto& [key, entry] : catalogue_->entries) out.push_back(entry.info);
  return out;
}

std::vector<BrokenPlugin> PluginRegistry::brokenPlugins() const {
  std::lock_guard lock(catalogue_->mutex);
  return catalogue_->broken;
}

std::vector<fs::path> PluginRegistry::searchedDirectories() const {
  std::lock_guard lock(catalogue_->mutex);
  return catalogue_->searched;
}

std::vector<fs::path> PluginRegistry::loadedLibraries() const {
  std::lock_guard lock(catalogue_->mutex);
  return catalogue_->loaded;
}

std::unique_ptr<RobotModel> PluginRegistry::createRobotModel(const std::string& name,
                                                             const RobotSource& source,
                                                             const std::string& where) const {
  return findEntry(*catalogue_, PluginKind::RobotModel, name, where).robot(source);
}

std::unique_ptr<CollisionBackend> PluginRegistry::createCollisionBackend(const std::string& name,
                                                                         const RobotModel& robot,
                                                                         const World& world,
                                                                         const CollisionOptions& options,
                                                                         const std::string& where) const {
  return findEntry(*catalogue_, PluginKind::CollisionBackend, name, where).collision(robot, world, options);
}

std::unique_ptr<SeedPlanner> PluginRegistry::createSeedPlanner(const std::string& name,
                                                               const std::string& where) const {
  return findEntry(*catalogue_, PluginKind::SeedPlanner, name, where).seed();
}

std::unique_ptr<BvpSolver> PluginRegistry::createBvpSolver(const std::string& name,
                                                           const std::string& where) const {
  return findEntry(*catalogue_, PluginKind::BvpSolver, name, where).solver();
}

std::unique_ptr<PathShortener> PluginRegistry::createPathShortener(const std::string& name,
                                                                   const std::string& where) const {
  return findEntry(*catalogue_, PluginKind::PathShortener, name, where).shortener();
}

}  // namespace varplan
