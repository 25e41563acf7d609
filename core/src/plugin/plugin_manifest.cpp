#include "varplan/plugin/plugin_manifest.h"

#include <array>
#include <cstdint>
#include <sstream>
#include <stdexcept>

#include "varplan/kit/loading/input_file.h"
#include "varplan/plugin/errors.h"

namespace varplan {
namespace {

constexpr const char* kHeader = "varplan-plugin-manifest 1";
constexpr std::uintmax_t kLargestManifest = 1 << 16;  // far above any real plugin list

std::optional<PluginKind> kindNamed(const std::string& word) {
  constexpr std::array kinds{PluginKind::RobotModel, PluginKind::CollisionBackend, PluginKind::SeedPlanner,
                             PluginKind::BvpSolver, PluginKind::PathShortener};
  for (PluginKind kind : kinds) {
    if (toString(kind) == word) return kind;
  }
  return std::nullopt;
}

void requireWord(const std::string& word) {
  if (word.empty() || word.find_first_of(" \t\n\r") != std::string::npos)
    throw std::invalid_argument("a plugin manifest cannot hold the name '" + word + "'");
}

/** Applies one line after the header; false when the line is not manifest text. */
bool applyLine(const std::string& line, PluginManifest& manifest) {
  std::istringstream words(line);
  std::string tag;
  if (!(words >> tag)) return true;  // blank
  if (tag == "abi") return static_cast<bool>(words >> manifest.abi_version);
  std::string first, name;
  if (!(words >> first)) return false;
  if (tag == "plugin") {
    const auto kind = kindNamed(first);
    if (!kind || !(words >> name)) return false;
    manifest.entries.push_back({*kind, name, {}});
    return true;
  }
  // robot-files / robot-collision: the robot model named `first`, listed before.
  ManifestEntry* robot = nullptr;
  for (ManifestEntry& entry : manifest.entries) {
    if (entry.kind == PluginKind::RobotModel && entry.name == first) robot = &entry;
  }
  if (robot == nullptr) return false;
  if (tag == "robot-files") {
    for (std::string extension; words >> extension;) robot->robot_traits.file_extensions.push_back(extension);
    return true;
  }
  return tag == "robot-collision" && static_cast<bool>(words >> robot->robot_traits.default_collision);
}

}  // namespace

std::filesystem::path manifestPathFor(const std::filesystem::path& library) {
  std::filesystem::path manifest = library;
  return manifest.replace_extension(".manifest");
}

std::string formatManifest(const PluginManifest& manifest) {
  std::ostringstream out;
  out << kHeader << "\nabi " << manifest.abi_version << '\n';
  for (const ManifestEntry& entry : manifest.entries) {
    requireWord(entry.name);
    out << "plugin " << toString(entry.kind) << ' ' << entry.name << '\n';
    if (entry.kind != PluginKind::RobotModel) continue;
    out << "robot-files " << entry.name;
    for (const std::string& extension : entry.robot_traits.file_extensions) {
      requireWord(extension);
      out << ' ' << extension;
    }
    out << '\n';
    if (!entry.robot_traits.default_collision.empty()) {
      requireWord(entry.robot_traits.default_collision);
      out << "robot-collision " << entry.name << ' ' << entry.robot_traits.default_collision << '\n';
    }
  }
  return out.str();
}

std::optional<PluginManifest> parseManifest(const std::string& text) {
  std::istringstream lines(text);
  std::string line;
  if (!std::getline(lines, line) || line != kHeader) return std::nullopt;
  PluginManifest manifest;
  while (std::getline(lines, line)) {
    if (!applyLine(line, manifest)) return std::nullopt;
  }
  return manifest;
}

std::optional<PluginManifest> readManifestFor(const std::filesystem::path& library) {
  try {  // absent, unreadable or oversized: no manifest, the library is loaded to learn it
    return parseManifest(detail::readInputText(manifestPathFor(library), kLargestManifest));
  } catch (const InputError&) {
    return std::nullopt;
  }
}

}  // namespace varplan
