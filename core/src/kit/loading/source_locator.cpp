#include "varplan/kit/loading/yaml_fields.h"

namespace varplan {

void SourceLocator::addOverride(const std::string& dotted_path, const std::string& argument) {
  overrides_[dotted_path] = "--set " + argument;
}

std::string SourceLocator::where(const std::string& dotted_path, const YAML::Node& node) const {
  // The override of this path, or of the nearest parent that was replaced whole.
  for (std::string prefix = dotted_path;;) {
    auto it = overrides_.find(prefix);
    if (it != overrides_.end()) return it->second;
    const auto dot = prefix.rfind('.');
    if (dot == std::string::npos) break;
    prefix.resize(dot);
  }
  // A key may itself be what a --set added: then no file line describes it.
  for (const auto& [path, argument] : overrides_) {
    if (path.rfind(dotted_path + ".", 0) == 0) return argument;
  }
  const YAML::Mark mark = node.Mark();
  if (mark.line < 0) return file_;
  return file_ + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
}

}  // namespace varplan
