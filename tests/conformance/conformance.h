#pragma once
// What the conformance suites share: the installed plugins of a kind, random configurations
// within the limits, and problems loaded through the pipeline.
#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include "support/installed_plugins.h"
#include "varplan/pipeline/planner.h"

namespace varplan::test {

/** The names of every installed plugin of a kind: each suite runs for all of them. */
inline std::vector<std::string> pluginsOfKind(PluginKind kind) {
  std::vector<std::string> names;
  for (const PluginInfo& info : installedPlugins().plugins()) {
    if (info.kind == kind) names.push_back(info.name);
  }
  return names;
}

/** A repository file by its path from the source root. */
inline std::string sourceFile(const std::string& relative) {
  return std::string(VARPLAN_SOURCE_DIR) + "/" + relative;
}

/** A uniform random configuration within the limits ([-pi, pi] where a joint has none). */
inline Configuration randomConfiguration(const RobotModel& robot, std::mt19937& rng) {
  Configuration q(robot.dof());
  for (int j = 0; j < robot.dof(); ++j) {
    const JointLimit limit = robot.jointLimit(j);
    const double lo = std::isfinite(limit.lower) ? limit.lower : -M_PI;
    const double hi = std::isfinite(limit.upper) ? limit.upper : M_PI;
    q[j] = std::uniform_real_distribution<double>(lo, hi)(rng);
  }
  return q;
}

/** The test's name for a plugin parameter: gtest allows letters, digits and underscores. */
inline std::string paramName(const ::testing::TestParamInfo<std::string>& info) {
  return info.param;
}

}  // namespace varplan::test
