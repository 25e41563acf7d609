#include "varplan/plugin/parameters.h"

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
