#include "plugin_parameters.h"

#include <cmath>
#include <numbers>

#include "varplan/core/errors.h"
#include "varplan/core/yaml_fields.h"

namespace varplan::detail {
namespace {

ParameterValue readValue(const ParameterSpec& spec, const YAML::Node& node, const std::string& where,
                         double angle_scale) {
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
    return node.Scalar();
  }
  std::vector<double> values = toNumbers(node, where);
  for (double& v : values) v *= scale;
  return values;
}

}  // namespace

ParameterSet pluginParameters(const Problem& problem, const PluginInfo& plugin, const std::string& group,
                              const std::map<std::string, YAML::Node>& sections) {
  const std::string section_path = group + "." + plugin.name;
  ParameterSet parameters(plugin.parameters, section_path);
  auto it = sections.find(plugin.name);
  if (it == sections.end()) return parameters;
  const double angle_scale = problem.angle_unit == AngleUnit::Degrees ? std::numbers::pi / 180.0 : 1.0;
  for (auto entry = it->second.begin(); entry != it->second.end(); ++entry) {
    const std::string key = entry->first.Scalar();
    const std::string dotted = section_path + "." + key;
    const ParameterSpec* spec = nullptr;
    for (const ParameterSpec& candidate : plugin.parameters) {
      if (candidate.name == key) spec = &candidate;
    }
    if (spec == nullptr) {
      std::string allowed;
      for (const ParameterSpec& candidate : plugin.parameters) {
        allowed += (allowed.empty() ? "" : ", ") + candidate.name;
      }
      throw InputError(problem.locator.where(dotted, entry->first),
                       "unknown key '" + dotted + "' (" + plugin.name +
                           " takes: " + (allowed.empty() ? "no parameters" : allowed) + ")");
    }
    const std::string where = problem.locator.where(dotted, entry->second);
    try {
      parameters.set(key, readValue(*spec, entry->second, where, angle_scale), where);
    } catch (const InputError& error) {
      throw InputError(error.where(), dotted + ": " + error.message());
    }
  }
  return parameters;
}

std::vector<std::string> sectionsWithoutPlugin(const PluginRegistry& registry, PluginKind kind,
                                               const std::string& group,
                                               const std::map<std::string, YAML::Node>& sections) {
  std::vector<std::string> out;
  for (const auto& [name, node] : sections) {
    if (!registry.has(kind, name)) out.push_back(group + "." + name);
  }
  return out;
}

}  // namespace varplan::detail
