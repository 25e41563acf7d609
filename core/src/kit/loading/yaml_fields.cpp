#include "varplan/kit/loading/yaml_fields.h"

#include <algorithm>
#include <cmath>

#include "varplan/kit/loading/input_file.h"

#include "varplan/plugin/errors.h"

namespace varplan::detail {

namespace {

constexpr int kMaxFlowNesting = 100;            // [ and { inside each other; a problem needs about 5
constexpr std::size_t kMaxYamlNodes = 1000000;  // visits, aliases followed: no "billion laughs"

std::string at(const std::string& where, const YAML::Mark& mark) {
  return where + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
}

/** Refuses flow collections nested deeper than kMaxFlowNesting before yaml-cpp, which
 *  recurses on them, can run out of stack. Brackets in quotes and comments count too: a
 *  scan that tried to skip them could be fooled into missing real ones. */
void checkFlowNesting(const std::string& text, const std::string& where) {
  int depth = 0, line = 1;
  for (const char c : text) {
    if (c == '\n') ++line;
    if (c == '[' || c == '{') ++depth;
    if (c == ']' || c == '}') depth = std::max(0, depth - 1);
    if (depth > kMaxFlowNesting) {
      throw InputError(where + ":" + std::to_string(line),
                       "YAML nested more than " + std::to_string(kMaxFlowNesting) + " levels deep");
    }
  }
}

/** Refuses a key that appears twice in one map, at any depth, naming both lines, and a key
 *  that is not a non-empty name (null, a list, a map). */
void checkUniqueKeys(const YAML::Node& node, const std::string& where, std::size_t& visits) {
  if (++visits > kMaxYamlNodes) {
    throw InputError(where, "more than " + std::to_string(kMaxYamlNodes) +
                                " YAML nodes (counting each use of an alias): refused");
  }
  if (node.IsSequence()) {
    for (const YAML::Node& item : node) checkUniqueKeys(item, where, visits);
  }
  if (!node.IsMap()) return;
  std::map<std::string, YAML::Mark> seen;
  for (auto it = node.begin(); it != node.end(); ++it) {
    if (!it->first.IsScalar() || it->first.Scalar().empty()) {  // the readers look keys up by name
      throw InputError(at(where, it->first.Mark()),
                       "a key must be a non-empty name, got '" + YAML::Dump(it->first) + "'");
    }
    const std::string key = it->first.Scalar();
    const auto [first, inserted] = seen.emplace(key, it->first.Mark());
    if (!inserted) {
      throw InputError(at(where, it->first.Mark()), "duplicate key '" + key + "' (first at line " +
                                                        std::to_string(first->second.line + 1) +
                                                        "): a key may appear only once");
    }
    checkUniqueKeys(it->second, where, visits);
  }
}

}  // namespace

YAML::Node loadYamlText(const std::string& text, const std::string& where) {
  checkFlowNesting(text, where);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& error) {
    throw InputError(at(where, error.mark), "invalid YAML: " + error.msg);
  }
  std::size_t visits = 0;
  checkUniqueKeys(root, where, visits);
  return root;
}

YAML::Node loadYamlFile(const std::filesystem::path& file) {
  return loadYamlText(readInputText(file), file.string());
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

int Fields::integerIn(const std::string& key, int fallback, int least, int most) const {
  const long long value = integer(key, fallback);
  if (value < least || value > most) {
    fail(key, "must be from " + std::to_string(least) + " to " + std::to_string(most) + ", got " +
                  std::to_string(value));
  }
  return static_cast<int>(value);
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
