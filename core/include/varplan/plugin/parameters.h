#pragma once
/** \file
 * \brief Typed, validated parameters of a plugin, read from its problem-file section.
 */
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace varplan {

using ParameterValue = std::variant<bool, std::int64_t, double, std::string, std::vector<double>>;

/** \brief What a parameter's value measures; Angle values are converted from the
 *  problem's angle_unit to radians before the plugin sees them; a relative File (a string)
 *  is resolved against the problem file's folder, as the robot and world files are. */
enum class ParameterUnit { None, Angle, File };

/** \brief Declaration of one parameter: its name, type (that of the default), meaning, and
 *  the values it allows. The pipeline checks every value against the declaration before the
 *  plugin sees it (and `varplan check` reports a violation with file and line), so plugins
 *  do not check their parameters by hand. Angle ranges are in radians.
 *
 *  \code
 *  ParameterSpec{"rho", 0.5, "distance threshold", ParameterUnit::Angle}.greaterThan(0.0)
 *  ParameterSpec{"simplify", std::string("none"), "..."}.oneOf({"none", "default", "max"})
 *  \endcode */
struct ParameterSpec {
  std::string name;
  ParameterValue default_value;
  std::string description;
  ParameterUnit unit = ParameterUnit::None;
  std::optional<double> minimum{};  ///< numbers, and each entry of a list
  std::optional<double> maximum{};
  bool minimum_exclusive = false;      ///< minimum itself is not allowed
  std::vector<std::string> choices{};  ///< strings: the allowed words; empty: any

  ParameterSpec& atLeast(double value);
  ParameterSpec& greaterThan(double value);
  ParameterSpec& atMost(double value);
  ParameterSpec& oneOf(std::vector<std::string> words);
};

/** \brief What the spec allows, in words ("> 0", "in [2, 1e+06]", "one of: band, dense"); empty
 *  when it allows any value of its type. */
std::string describeAllowed(const ParameterSpec& spec);
/** \brief Empty when the value is allowed, else "must be ..." (the type is the caller's check;
 *  angles are compared in radians). */
std::string checkAllowed(const ParameterSpec& spec, const ParameterValue& value);

/** \brief Effective parameter values of one plugin, with where each came from. */
class ParameterSet {
 public:
  ParameterSet() = default;
  /** \brief All defaults of the given specs, located at `section`. */
  explicit ParameterSet(const std::vector<ParameterSpec>& specs, std::string section = {});

  void set(const std::string& name, ParameterValue value, std::string where);

  bool has(const std::string& name) const { return values_.count(name) != 0; }
  /** \brief The unit its spec declares (None for values set without a spec). */
  ParameterUnit unit(const std::string& name) const;
  double getDouble(const std::string& name) const;
  std::int64_t getInt(const std::string& name) const;
  bool getBool(const std::string& name) const;
  const std::string& getString(const std::string& name) const;
  const std::vector<double>& getVector(const std::string& name) const;

  /** \brief Where a value came from (file:line, --set argument or "default"), for errors. */
  std::string where(const std::string& name) const;
  const std::map<std::string, ParameterValue>& values() const { return values_; }

 private:
  const ParameterValue& at(const std::string& name) const;

  std::string section_;
  std::map<std::string, ParameterValue> values_;
  std::map<std::string, std::string> where_;
  std::map<std::string, ParameterUnit> units_;
};

/** \brief A parameter value as text (for listings and error messages). */
std::string toString(const ParameterValue& value);

}  // namespace varplan
