#include "plugin_parameters.h"

#include <cmath>
#include <filesystem>
#include <numbers>

#include "varplan/kit/loading/yaml_fields.h"
#include "varplan/plugin/errors.h"

namespace varplan::detail {
namespace {

ParameterValue readValue(const ParameterSpec& spec, const YAML::Node& node, const std::string& where,
                         double angle_scale, const std::filesystem::path& folder) {
  const double scale = spec.unit == ParameterUnit::Angle ? angle_scale : 1.0;
  if (std::holds_alternative<bool>(spec.default_value)) {
    try {
      return node.as<bool>();
    } catch (const YAML::Exception&) {
      throw InputError(where, "expected true or false");
    }
  }
  if (std::holds_alternative<std::int64_t>(spec.default_value)) {
    const double value = toNumber(node, where);
    if (value != std::floor(value) || std::abs(value) > 9.0e15)
      throw InputError(where, "expected an integer");
    return static_cast<std::int64_t>(value);
  }
  if (std::holds_alternative<double>(spec.default_value)) return toNumber(node, where) * scale;
  if (std::holds_alternative<std::string>(spec.default_value)) {
    if (!node.IsScalar()) throw InputError(where, "expected a string");
    const std::filesystem::path named = node.Scalar();
    if (spec.unit == ParameterUnit::File && !named.empty() && named.is_relative())
      return (folder / named).lexically_normal().string();
    return node.Scalar();
  }
  std::vector<double> values = toNumbers(node, where);
  for (double& v : values) v *= scale;
  return values;
}

std::string allowedKeys(const PluginInfo& plugin) {
  std::string allowed;
  for (const ParameterSpec& candidate : plugin.parameters)
    allowed += (allowed.empty() ? "" : ", ") + candidate.name;
  return allowed.empty() ? "no parameters" : allowed;
}

const ParameterSpec* findSpec(const PluginInfo& plugin, const std::string& key) {
  for (const ParameterSpec& candidate : plugin.parameters) {
    if (candidate.name == key) return &candidate;
  }
  return nullptr;
}

}  // namespace

ParameterSet pluginParameters(const Problem& problem, const PluginInfo& plugin, const std::string& group,
                              const std::map<std::string, PluginSection>& sections) {
  const std::string section_path = group + "." + plugin.name;
  ParameterSet parameters(plugin.parameters, section_path);
  auto it = sections.find(plugin.name);
  if (it == sections.end()) return parameters;
  const double angle_scale = problem.angle_unit == AngleUnit::Degrees ? std::numbers::pi / 180.0 : 1.0;
  for (const auto& [key, raw] : it->second) {
    const std::string dotted = section_path + "." + key;
    const ParameterSpec* spec = findSpec(plugin, key);
    if (spec == nullptr) {
      throw InputError(raw.key_where, "unknown key '" + dotted + "' (" + plugin.name +
                                          " takes: " + allowedKeys(plugin) + ")");
    }
    try {
      ParameterValue value = readValue(*spec, YAML::Load(raw.yaml), raw.where, angle_scale, problem.folder);
      const std::string wrong = checkAllowed(*spec, value);
      if (!wrong.empty()) throw InputError(raw.where, wrong + ", got " + raw.yaml);
      parameters.set(key, std::move(value), raw.where);
    } catch (const InputError& error) {
      throw InputError(error.where(), dotted + ": " + error.message());
    }
  }
  return parameters;
}

std::vector<std::string> sectionsWithoutPlugin(const PluginRegistry& registry, PluginKind kind,
                                               const std::string& group,
                                               const std::map<std::string, PluginSection>& sections) {
  std::vector<std::string> out;
  for (const auto& entry : sections) {
    if (!registry.has(kind, entry.first)) out.push_back(group + "." + entry.first);
  }
  return out;
}

}  // namespace varplan::detail
