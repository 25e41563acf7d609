#include "varplan/plugin/parameters.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace varplan {

ParameterSet::ParameterSet(const std::vector<ParameterSpec>& specs, std::string section)
    : section_(std::move(section)) {
  for (const ParameterSpec& spec : specs) {
    set(spec.name, spec.default_value, "default");
    units_[spec.name] = spec.unit;
  }
}

ParameterUnit ParameterSet::unit(const std::string& name) const {
  auto it = units_.find(name);
  return it == units_.end() ? ParameterUnit::None : it->second;
}

void ParameterSet::set(const std::string& name, ParameterValue value, std::string where) {
  values_[name] = std::move(value);
  where_[name] = std::move(where);
}

const ParameterValue& ParameterSet::at(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end()) {
    throw std::out_of_range("parameter '" + name + "' is not declared in section '" + section_ + "'");
  }
  return it->second;
}

double ParameterSet::getDouble(const std::string& name) const {
  const ParameterValue& value = at(name);
  if (const auto* integer = std::get_if<std::int64_t>(&value)) return static_cast<double>(*integer);
  return std::get<double>(value);
}

std::int64_t ParameterSet::getInt(const std::string& name) const {
  return std::get<std::int64_t>(at(name));
}

bool ParameterSet::getBool(const std::string& name) const {
  return std::get<bool>(at(name));
}

const std::string& ParameterSet::getString(const std::string& name) const {
  return std::get<std::string>(at(name));
}

const std::vector<double>& ParameterSet::getVector(const std::string& name) const {
  return std::get<std::vector<double>>(at(name));
}

std::string ParameterSet::where(const std::string& name) const {
  auto it = where_.find(name);
  const std::string key = section_.empty() ? name : section_ + "." + name;
  if (it == where_.end() || it->second == "default") return key;
  return it->second;
}

ParameterSpec& ParameterSpec::atLeast(double value) {
  minimum = value;
  minimum_exclusive = false;
  return *this;
}

ParameterSpec& ParameterSpec::greaterThan(double value) {
  minimum = value;
  minimum_exclusive = true;
  return *this;
}

ParameterSpec& ParameterSpec::atMost(double value) {
  maximum = value;
  return *this;
}

ParameterSpec& ParameterSpec::oneOf(std::vector<std::string> words) {
  choices = std::move(words);
  return *this;
}

std::string describeAllowed(const ParameterSpec& spec) {
  std::ostringstream out;
  out.precision(6);
  if (!spec.choices.empty()) {
    out << "one of:";
    for (std::size_t k = 0; k < spec.choices.size(); ++k) out << (k ? ", " : " ") << spec.choices[k];
  } else if (spec.minimum && spec.maximum) {
    out << "in " << (spec.minimum_exclusive ? "(" : "[") << *spec.minimum << ", " << *spec.maximum << "]";
  } else if (spec.minimum) {
    out << (spec.minimum_exclusive ? "> " : ">= ") << *spec.minimum;
  } else if (spec.maximum) {
    out << "<= " << *spec.maximum;
  }
  return out.str();
}

namespace {

bool numberAllowed(const ParameterSpec& spec, double value) {
  if (spec.minimum && (spec.minimum_exclusive ? !(value > *spec.minimum) : !(value >= *spec.minimum)))
    return false;
  return !(spec.maximum && !(value <= *spec.maximum));
}

}  // namespace

std::string checkAllowed(const ParameterSpec& spec, const ParameterValue& value) {
  bool allowed = true;
  if (const auto* word = std::get_if<std::string>(&value)) {
    allowed = spec.choices.empty() ||
              std::find(spec.choices.begin(), spec.choices.end(), *word) != spec.choices.end();
  } else if (const auto* integer = std::get_if<std::int64_t>(&value)) {
    allowed = numberAllowed(spec, static_cast<double>(*integer));
  } else if (const auto* number = std::get_if<double>(&value)) {
    allowed = numberAllowed(spec, *number);
  } else if (const auto* list = std::get_if<std::vector<double>>(&value)) {
    allowed = std::all_of(list->begin(), list->end(), [&spec](double v) { return numberAllowed(spec, v); });
  }
  if (allowed) return {};
  const bool radians = spec.unit == ParameterUnit::Angle && spec.choices.empty();
  return "must be " + describeAllowed(spec) + (radians ? " rad" : "");
}

std::string toString(const ParameterValue& value) {
  std::ostringstream out;
  out.precision(17);
  if (const auto* b = std::get_if<bool>(&value)) {
    out << (*b ? "true" : "false");
  } else if (const auto* i = std::get_if<std::int64_t>(&value)) {
    out << *i;
  } else if (const auto* d = std::get_if<double>(&value)) {
    out << *d;
  } else if (const auto* s = std::get_if<std::string>(&value)) {
    out << *s;
  } else {
    const auto& v = std::get<std::vector<double>>(value);
    out << '[';
    for (std::size_t k = 0; k < v.size(); ++k) out << (k ? ", " : "") << v[k];
    out << ']';
  }
  return out.str();
}

}  // namespace varplan
