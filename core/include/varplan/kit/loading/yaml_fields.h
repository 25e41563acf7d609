#pragma once
/** \file
 * \brief Reading YAML maps strictly, with every error naming file, line and key.
 */
#include <yaml-cpp/yaml.h>

#include <initializer_list>
#include <string>
#include <vector>

#include <filesystem>
#include <map>

namespace varplan {

/** \brief Names where a value came from: "file:line:column" or the --set argument. */
class SourceLocator {
 public:
  SourceLocator() = default;
  explicit SourceLocator(std::string file) : file_(std::move(file)) {}

  void addOverride(const std::string& dotted_path, const std::string& argument);
  /** \brief Location of the node at dotted_path (an override if it or a parent was set). */
  std::string where(const std::string& dotted_path, const YAML::Node& node) const;
  const std::string& file() const { return file_; }

 private:
  std::string file_;
  std::map<std::string, std::string> overrides_;
};

/** \brief Parses "a.b.c=value" into the path and a YAML value; throws InputError naming it. */
std::pair<std::string, YAML::Node> parseOverride(const std::string& argument);

}  // namespace varplan

namespace varplan::detail {

/** \brief A YAML file parsed (read by readInputText), or an InputError naming the file and
 *  line: a syntax error, a key twice in one map, flow collections nested too deep, too many
 *  nodes through aliases. */
YAML::Node loadYamlFile(const std::filesystem::path& file);
/** \brief The same for YAML text already in memory; `where` names it in errors. */
YAML::Node loadYamlText(const std::string& text, const std::string& where);

/** \brief A YAML map at a dotted path, read strictly. */
class Fields {
 public:
  Fields(const YAML::Node& node, std::string path, const SourceLocator& locator);

  /** \brief Throws unless the node is a map whose keys are all in `keys`. */
  void allowOnly(std::initializer_list<const char*> keys) const;
  void requireMap() const;
  bool has(const std::string& key) const;
  std::vector<std::string> keys() const;
  YAML::Node node(const std::string& key) const { return node_[key]; }
  std::string path(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  std::string where(const std::string& key) const;
  /** \brief Where the key itself (not its value) stands. */
  std::string whereKey(const std::string& key) const;
  std::string whereSelf() const;
  [[noreturn]] void fail(const std::string& key, const std::string& message) const;

  double number(const std::string& key) const;
  double number(const std::string& key, double fallback) const;
  long long integer(const std::string& key, long long fallback) const;
  /** \brief An integer within [least, most] (a documented limit), else InputError naming both. */
  int integerIn(const std::string& key, int fallback, int least, int most) const;
  std::string string(const std::string& key) const;
  std::string string(const std::string& key, const std::string& fallback) const;
  bool boolean(const std::string& key, bool fallback) const;
  std::vector<double> numbers(const std::string& key) const;
  Fields map(const std::string& key) const;

 private:
  YAML::Node node_;
  std::string path_;
  const SourceLocator& locator_;
};

/** \brief A finite number from a scalar node, or an InputError at `where`. */
double toNumber(const YAML::Node& node, const std::string& where);
/** \brief A list of finite numbers. */
std::vector<double> toNumbers(const YAML::Node& node, const std::string& where);

}  // namespace varplan::detail
