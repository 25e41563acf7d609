#include "varplan/plugin/plugin_registry.h"

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <sstream>

#include "varplan/plugin/errors.h"
#include "varplan/plugin/plugin_api.h"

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

PluginRegistry::PluginRegistry() = default;
PluginRegistry::~PluginRegistry() = default;

std::vector<fs::path> PluginRegistry::defaultSearchPath() {
  std::vector<fs::path> directories;
  if (const char* env = std::getenv("VARPLAN_PLUGIN_PATH")) {
    std::stringstream entries(env);
    for (std::string entry; std::getline(entries, entry, ':');) {
      if (!entry.empty()) directories.emplace_back(entry);
    }
  }
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&PluginRegistry::defaultSearchPath), &info) != 0 &&
      info.dli_fname != nullptr) {
    std::error_code error;
    const fs::path library = fs::weakly_canonical(fs::absolute(fs::path(info.dli_fname)), error);
    directories.push_back(library.parent_path() / "varplan" / "plugins");
  }
  return directories;
}

void PluginRegistry::loadFrom(const std::vector<fs::path>& directories) {
  for (const fs::path& directory : directories) {
    searched_.push_back(directory);
    std::error_code error;
    if (!fs::is_directory(directory, error)) continue;
    std::vector<fs::path> libraries;
    for (const auto& entry : fs::directory_iterator(directory, error)) {
      const std::string file = entry.path().filename().string();
      if (file.rfind("varplan_plugin_", 0) == 0 && entry.path().extension() == ".so") {
        libraries.push_back(entry.path());
      }
    }
    std::sort(libraries.begin(), libraries.end());  // deterministic order
    for (const fs::path& library : libraries) loadLibrary(library);
  }
}

bool PluginRegistry::loadLibrary(const fs::path& library) {
  // Loaded once per process and never closed: objects made by a plugin may live
  // until exit, and their code must stay mapped.
  void* handle = dlopen(library.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const char* why = dlerror();
    broken_.push_back({library, std::string("dlopen failed: ") + (why ? why : "unknown error")});
    return false;
  }
  using AbiFunction = int (*)();
  using RegisterFunction = void (*)(PluginRegistrar&);
  auto abi = reinterpret_cast<AbiFunction>(dlsym(handle, "varplan_plugin_abi_version"));
  auto entry = reinterpret_cast<RegisterFunction>(dlsym(handle, "varplan_register_plugins"));
  if (abi == nullptr || entry == nullptr) {
    broken_.push_back({library,
                       "not a varplan plugin: it lacks varplan_plugin_abi_version or "
                       "varplan_register_plugins (use VARPLAN_REGISTER_PLUGINS)"});
    return false;
  }
  if (abi() != kPluginAbiVersion) {
    broken_.push_back({library, "built for plugin ABI version " + std::to_string(abi()) +
                                    ", this varplan core has version " + std::to_string(kPluginAbiVersion) +
                                    ": rebuild the plugin"});
    return false;
  }
  loading_ = library;
  try {
    entry(*this);
  } catch (const std::exception& error) {
    broken_.push_back({library, std::string("its registration threw: ") + error.what()});
    loading_.clear();
    return false;
  }
  loading_.clear();
  return true;
}

void PluginRegistry::add(Entry entry) {
  entry.info.library = loading_;
  auto key = std::make_pair(entry.info.kind, entry.info.name);
  if (entries_.count(key) != 0) {
    broken_.push_back({loading_, toString(entry.info.kind) + " plugin '" + entry.info.name +
                                     "' is shadowed by the one from " +
                                     entries_.at(key).info.library.string()});
    return;
  }
  for (const ParameterSpec& spec : entry.info.parameters) {  // a plugin author's mistake, caught at load
    const std::string wrong = checkAllowed(spec, spec.default_value);
    if (!wrong.empty()) {
      broken_.push_back({loading_, toString(entry.info.kind) + " plugin '" + entry.info.name +
                                       "': the default of " + spec.name + " " + wrong});
      return;
    }
  }
  entries_.emplace(std::move(key), std::move(entry));
}

void PluginRegistry::addRobotModel(const std::string& name, const std::string& description,
                                   RobotModelTraits traits, RobotModelFactory factory) {
  Entry entry{
      {PluginKind::RobotModel, name, description, {}, {}, std::move(traits)}, std::move(factory), {}, {}, {}};
  add(std::move(entry));
}

std::string PluginRegistry::robotModelForFile(const std::filesystem::path& file,
                                              const std::string& where) const {
  std::string extension = file.extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  std::string readers;
  for (const auto& [key, entry] : entries_) {
    if (key.first != PluginKind::RobotModel) continue;
    const auto& known = entry.info.robot_traits.file_extensions;
    if (std::find(known.begin(), known.end(), extension) != known.end()) return key.second;
    for (const std::string& e : known) readers += (readers.empty() ? "" : ", ") + e + " (" + key.second + ")";
  }
  throw InputError(where, "no robot-model plugin reads '" + extension + "' files (installed: " +
                              (readers.empty() ? "none" : readers) + "); name one in plugins.robot");
}

void PluginRegistry::addCollisionBackend(const std::string& name, const std::string& description,
                                         CollisionBackendFactory factory) {
  Entry entry{{PluginKind::CollisionBackend, name, description, {}, {}, {}}, {}, std::move(factory), {}, {}};
  add(std::move(entry));
}

void PluginRegistry::addSeedPlanner(const std::string& name, const std::string& description,
                                    std::vector<ParameterSpec> parameters, SeedPlannerFactory factory) {
  Entry entry{{PluginKind::SeedPlanner, name, description, {}, std::move(parameters), {}},
              {},
              {},
              std::move(factory),
              {}};
  add(std::move(entry));
}

void PluginRegistry::addBvpSolver(const std::string& name, const std::string& description,
                                  std::vector<ParameterSpec> parameters, BvpSolverFactory factory) {
  const ParameterSpec time_limit = BvpSolver::timeLimitParameter();
  if (std::none_of(parameters.begin(), parameters.end(),
                   [&time_limit](const ParameterSpec& spec) { return spec.name == time_limit.name; })) {
    parameters.push_back(time_limit);
  }
  Entry entry{{PluginKind::BvpSolver, name, description, {}, std::move(parameters), {}},
              {},
              {},
              {},
              std::move(factory)};
  add(std::move(entry));
}

void PluginRegistry::addPathShortener(const std::string& name, const std::string& description,
                                      std::vector<ParameterSpec> parameters, PathShortenerFactory factory) {
  Entry entry{{PluginKind::PathShortener, name, description, {}, std::move(parameters), {}}, {}, {}, {}, {}};
  entry.shortener = std::move(factory);
  add(std::move(entry));
}

bool PluginRegistry::has(PluginKind kind, const std::string& name) const {
  return entries_.count({kind, name}) != 0;
}

const PluginRegistry::Entry& PluginRegistry::find(PluginKind kind, const std::string& name,
                                                  const std::string& where) const {
  auto it = entries_.find({kind, name});
  if (it != entries_.end()) return it->second;
  std::ostringstream message;
  message << "unknown " << toString(kind) << " plugin '" << name << "'; available:";
  bool any = false;
  for (const auto& [key, entry] : entries_) {
    if (key.first != kind) continue;
    message << (any ? ", " : " ") << key.second;
    any = true;
  }
  if (!any) message << " none";
  message << "; searched:";
  if (searched_.empty()) message << " nothing (no plugin directory was searched)";
  for (const fs::path& directory : searched_) message << ' ' << directory.string();
  for (const BrokenPlugin& broken : broken_) {
    message << "; unusable " << broken.library.string() << ": " << broken.reason;
  }
  throw InputError(where, message.str());
}

const PluginInfo& PluginRegistry::info(PluginKind kind, const std::string& name,
                                       const std::string& where) const {
  return find(kind, name, where).info;
}

std::vector<PluginInfo> PluginRegistry::plugins() const {
  std::vector<PluginInfo> out;
  for (const auto& [key, entry] : entries_) out.push_back(entry.info);
  return out;
}

std::unique_ptr<RobotModel> PluginRegistry::createRobotModel(const std::string& name,
                                                             const RobotSource& source,
                                                             const std::string& where) const {
  return find(PluginKind::RobotModel, name, where).robot(source);
}

std::unique_ptr<CollisionBackend> PluginRegistry::createCollisionBackend(const std::string& name,
                                                                         const RobotModel& robot,
                                                                         const World& world,
                                                                         const CollisionOptions& options,
                                                                         const std::string& where) const {
  return find(PluginKind::CollisionBackend, name, where).collision(robot, world, options);
}

std::unique_ptr<SeedPlanner> PluginRegistry::createSeedPlanner(const std::string& name,
                                                               const std::string& where) const {
  return find(PluginKind::SeedPlanner, name, where).seed();
}

std::unique_ptr<BvpSolver> PluginRegistry::createBvpSolver(const std::string& name,
                                                           const std::string& where) const {
  return find(PluginKind::BvpSolver, name, where).solver();
}

std::unique_ptr<PathShortener> PluginRegistry::createPathShortener(const std::string& name,
                                                                   const std::string& where) const {
  return find(PluginKind::PathShortener, name, where).shortener();
}

}  // namespace varplan
