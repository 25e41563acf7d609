#pragma once
// varplan bench's parts: the named pipelines, one run in a child process, the summary.
#include <nlohmann/json.hpp>

#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "varplan/pipeline/planner.h"

namespace varplan::cli {

/** A pipeline: a name and the --set overrides it puts on top of the problem file. */
using Pipeline = std::pair<std::string, std::vector<std::string>>;

/** The built-in pipelines by name. */
const std::map<std::string, std::vector<std::string>>& builtinPipelines();
/** Built-in names (comma-separated) and custom NAME=key=value;key=value pipelines, in order;
 *  InputError for an unknown name or a malformed custom one. */
std::vector<Pipeline> selectPipelines(const std::string& names, const std::vector<std::string>& custom);

/** One run: a problem with a pipeline and an RNG seed. */
struct BenchRun {
  std::string file;
  std::string problem;  ///< the file's stem, as rows name it
  Pipeline pipeline;
  std::vector<std::string> sets;  ///< every --set of the run: bench's, the pipeline's, the seed's
  int seed = 1;
  double timeout_s = 600.0;  ///< wall seconds before the child is killed and the row says "timeout"
  bool trajectory = false;   ///< `plan --trajectory`: rows get motion_time_s
};

/** The backend that audits every path of one problem, whoever produced it. */
struct Auditor {
  Problem problem;
  Scene scene;
};

/** Runs `varplan plan` in a child process and returns its row: exit code, wall time, peak
 *  memory, the result's stage figures, and the audit of its path ("collides" when the audit
 *  refuses a path its planner called a success). A child killed by a signal gives the status
 *  "signal N (NAME)"; one still running after run.timeout_s is killed: "timeout". */
nlohmann::json runInChild(const BenchRun& run, const std::filesystem::path& self,
                          const std::filesystem::path& scratch, const Auditor& auditor);

/** The Markdown table of rows: one line per problem and pipeline, medians and quartiles. */
std::string benchSummary(const std::vector<nlohmann::json>& rows, const std::vector<std::string>& problems,
                         const std::vector<Pipeline>& pipelines);

}  // namespace varplan::cli
