#pragma once
// The commands for spatial work: import-moveit and compare-backends.
#include <ostream>
#include <string>
#include <vector>

namespace varplan::cli {

struct ImportArguments {
  std::string scene;
  std::string request;
  std::string robot;
  std::string srdf;
  std::string output;
};
int runImportMoveIt(const ImportArguments& args, std::ostream& out, std::ostream& err);

struct CompareArguments {
  std::string problem;
  std::string backends;  ///< comma-separated; empty: every backend the robot supports
  std::vector<std::string> sets;
  int samples = 200;
  std::string json;
  bool plan = true;  ///< also plan with each backend and cross-check the paths
};
int runCompareBackends(const CompareArguments& args, std::ostream& out, std::ostream& err);

}  // namespace varplan::cli
