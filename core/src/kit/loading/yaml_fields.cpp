#include "varplan/kit/loading/yaml_fields.h"

#include <cmath>
#include <fstream>

#include "varplan/plugin/errors.h"

namespace varplan::detail {

YAML::Node loadYamlFile(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string(), "cannot open file");
  try {
    return YAML::Load(in);
  } catch (const YAML::Exception& error) {
    throw InputError(file.string() + ":" + std::to_string(error.mark.line + 1) + ":" +
                         std::to_string(error.mark.column + 1),
                     "invalid YAML: " + error.msg);
  }
}

Fields::Fields(const YAML::Node& node, std::string path, const SourceLocator& locator)
    : node_(node), path_(std::move(path)), locator_(locator) {}

std::string Fields::where(const std::string& key) const {
  return locator_.where(path(key), node_[key] ? node_[key] : node_);
}

std::string Fields::whereKey(const std::string& key) const {
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    if (it->first.Scalar() == key) return locator_.where(path(key), it->first);
  }
  return whereSelf();
}

std::string Fields::whereSelf() const {
  return locator_.where(path_, node_);
}

void Fields::fail(const std::string& key, const std::string& message) const {
  throw InputError(where(key), path(key) + ": " + message);
}

void Fields::requireMap() const {
  if (!node_.IsMap()) {
    throw InputError(whereSelf(),
                     (path_.empty() ? std::string("the document") : path_) + ": expected a map of keys");
  }
}

void Fields::allowOnly(std::initializer_list<const char*> keys) const {
  requireMap();
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string key = it->first.Scalar();
    bool known = false;
    for (const char* allowed : keys) known = known || key == allowed;
    if (known) continue;
    std::string list;
    for (const char* allowed : keys) list += (list.empty() ? "" : ", ") + std::string(allowed);
    throw InputError(locator_.where(path(key), it->first),
                     "unknown key '" + path(key) + "' (allowed here: " + list + ")");
  }
}

bool Fields::has(const std::string& key) const {
  return node_.IsMap() && node_[key];
}

std::vector<std::string> Fields::keys() const {
  std::vector<std::string> out;
  for (auto it = node_.begin(); it != node_.end(); ++it) out.push_back(it->first.Scalar());
  return out;
}

double toNumber(const YAML::Node& node, const std::string& where) {
  if (!node.IsScalar()) throw InputError(where, "expected a number");
  double value = 0.0;
  try {
    value = node.as<double>();
  } catch (const YAML::Exception&) {
    throw InputError(where, "expected a number, got '" + node.Scalar() + "'");
  }
  if (!std::isfinite(value)) throw InputError(where, "expected a finite number, got '" + node.Scalar() + "'");
  return value;
}

std::vector<double> toNumbers(const YAML::Node& node, const std::string& where) {
  if (!node.IsSequence()) throw InputError(where, "expected a list of numbers");
  std::vector<double> out;
  for (std::size_t i = 0; i < node.size(); ++i) {
    out.push_back(toNumber(node[i], where + " (element " + std::to_string(i + 1) + ")"));
  }
  return out;
}

double Fields::number(const std::string& key) const {
  if (!has(key)) throw InputError(whereSelf(), "missing key '" + path(key) + "'");
  try {
    return toNumber(node_[key], where(key));
  } catch (const InputError& error) {
    throw InputError(error.where(), path(key) + ": " + error.message());
  }
}

double Fields::number(const std::string& key, double fallback) const {
  return has(key) ? number(key) : fallback;
}

long long Fields::integer(const std::string& key, long long fallback) const {
  if (!has(key)) return fallback;
  const double value = number(key);
  if (value != std::floor(value) || std::abs(value) > 9.0e15) fail(key, "expected an integer");
  return static_cast<long long>(value);
}

std::string Fields::string(const std::string& key) const {
  if (!has(key)) throw InputError(whereSelf(), "missing key '" + path(key) + "'");
  const YAML::Node value = node_[key];
  if (!value.IsScalar() || value.Scalar().empty()) fail(key, "expected a non-empty string");
  return value.Scalar();
}

std::string Fields::string(const std::string& key, const std::string& fallback) const {
  return has(key) ? string(key) : fallback;
}

bool Fields::boolean(const std::string& key, bool fallback) const {
  if (!has(key)) return fallback;
  try {
    return node_[key].as<bool>();
  } catch (const YAML::Exception&) {
    fail(key, "expected true or false");
  }
}

std::vector<double> Fields::numbers(const std::string& key) const {
  if (!has(key)) throw InputError(whereSelf(), "missing key '" + path(key) + "'");
  try {
    return toNumbers(node_[key], where(key));
  } catch (const InputError& error) {
    throw InputError(error.where(), path(key) + ": " + error.message());
  }
}

Fields Fields::map(const std::string& key) const {
  Fields sub(node_[key], path(key), locator_);
  sub.requireMap();
  return sub;
}

}  // namespace varplan::detail
