#pragma once
// The commands beyond plan/check: import-moveit, compare-backends and bench.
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

struct BenchArguments {
  std::vector<std::string> problems;
  std::string pipelines =
      "sbl+variational,ompl:RRTConnect+simplifyMax,ompl:RRTConnect+variational,straight+smooth";
  std::vector<std::string> custom;  ///< NAME=key=value;key=value
  int seeds = 5;
  std::string backend;      ///< one collision backend for every run and the audit; empty: each problem's
  double time_limit = 0.0;  ///< seed_planner.time_limit for every run; 0: the problems'
  std::vector<std::string> sets;
  std::string rows;
  std::string summary;
  bool list = false;
  bool quiet = false;
};
int runBench(const BenchArguments& args, std::ostream& out, std::ostream& err);

}  // namespace varplan::cli
