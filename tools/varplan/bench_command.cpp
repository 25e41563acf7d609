// varplan bench: problems x named pipelines x seeds, each run in its own process, every
// returned path audited by one backend; JSON rows and a Markdown summary.
#include <unistd.h>
#include <chrono>

#include <algorithm>
#include <fstream>
#include <map>
#include <memory>

#include "varplan/bench.h"
#include "varplan/cli_support.h"
#include "varplan/command.h"
#include "varplan/guarded.h"
#include "varplan/plugin/errors.h"
#include "varplan/progress_line.h"

namespace varplan::cli {
namespace {

namespace fs = std::filesystem;

const char* const kDefaultPipelines = "default,paper,ompl:RRTConnect+simplifyMax,straight+smooth";

struct BenchArguments {
  std::vector<std::string> problems;
  /** The built-in pipelines; unset (empty) with no --pipeline: kDefaultPipelines. */
  std::string pipelines;
  std::vector<std::string> custom;  ///< NAME=key=value;key=value
  int seeds = 5;
  std::string backend;         ///< one collision backend for every run and the audit; empty: each problem's
  std::string audit_backend;   ///< the backend that audits every path; empty: the runs' own
  double time_limit = 0.0;     ///< seed_planner.time_limit for every run; 0: the problems'
  double run_timeout = 600.0;  ///< wall seconds before a run is killed ("timeout")
  std::vector<std::string> sets;
  std::string rows;
  std::string summary;
  bool list = false;
  bool quiet = false;
  bool trajectory = false;         ///< every run times its path (rows: motion_time_s)
  std::string shard;               ///< "K/N": only the runs of shard K of N (docs/scale-out.md)
  std::vector<std::string> merge;  ///< rows files merged into one summary instead of running
  bool count = false;              ///< print the number of runs and run nothing
};

int listPipelines(std::ostream& out) {
  for (const auto& [name, sets] : builtinPipelines()) {
    out << name << ':';
    for (const std::string& s : sets) out << ' ' << s;
    out << '\n';
  }
  return 0;
}

/** The overrides every run of the bench shares: --set, --backend, --time-limit. */
std::vector<std::string> sharedSets(const BenchArguments& args) {
  std::vector<std::string> sets = args.sets;
  if (!args.backend.empty()) sets.push_back("plugins.collision=" + args.backend);
  if (args.time_limit > 0.0) sets.push_back("seed_planner.time_limit=" + std::to_string(args.time_limit));
  return sets;
}

/** "bench: 12/40 done, 3 min 20 s left": the runs so far and the time the rest should take. */
std::string benchProgress(std::size_t done, std::size_t total,
                          std::chrono::steady_clock::time_point started) {
  std::string text = "bench: " + std::to_string(done) + "/" + std::to_string(total) + " done";
  if (done == 0) return text;
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return text + ", " + shortDuration(elapsed / double(done) * double(total - done)) + " left";
}

/** `--shard K/N`: the runs whose index (problem-major, then pipeline, then seed, from 0) is
 *  K - 1 modulo N. */
struct Shard {
  std::size_t index = 0;
  std::size_t count = 1;
  bool has(std::size_t run) const { return run % count == index; }
};

Shard parseShard(const std::string& text) {
  const std::string where = "--shard " + text;
  if (text.empty()) return {};
  const auto slash = text.find('/');
  std::size_t k = 0, n = 0, used_k = 0, used_n = 0;
  try {
    k = std::stoul(text.substr(0, slash), &used_k);
    n = slash == std::string::npos ? 0 : std::stoul(text.substr(slash + 1), &used_n);
  } catch (const std::exception&) {
    throw InputError(where, "expected K/N with 1 <= K <= N");
  }
  if (slash == std::string::npos || used_k != slash || used_n != text.size() - slash - 1 || k < 1 || k > n ||
      n > 1000000)
    throw InputError(where, "expected K/N with 1 <= K <= N <= 1000000");
  return {k - 1, n};
}

/** What every run of one bench shares, and the rows so far. */
struct BenchSession {
  const BenchArguments& args;
  std::vector<Pipeline> pipelines;
  Shard shard;
  PluginRegistry registry = loadRegistry();
  fs::path self = fs::read_symlink("/proc/self/exe");
  fs::path scratch = fs::temp_directory_path() / ("varplan-bench-" + std::to_string(getpid()));
  std::string host{};
  std::ofstream rows_file{};
  std::vector<nlohmann::json> rows{};
  std::size_t total = 0;  ///< runs in this shard
  std::chrono::steady_clock::time_point started = std::chrono::steady_clock::now();
};

std::string hostName() {
  char name[256] = {};
  return gethostname(name, sizeof name - 1) == 0 ? std::string(name) : std::string();
}

/** Every run of one problem that the shard holds; the problem's auditor is built only then. */
void benchProblem(BenchSession& s, std::size_t p, ProgressLine& line) {
  const std::string& file = s.args.problems[p];
  const std::size_t per_problem = s.pipelines.size() * std::size_t(s.args.seeds);
  bool any = false;
  for (std::size_t k = 0; k < per_problem && !any; ++k) any = s.shard.has(p * per_problem + k);
  if (!any) return;
  const std::vector<std::string> shared = sharedSets(s.args);
  std::vector<std::string> audit_sets = shared;
  if (!s.args.audit_backend.empty()) audit_sets.push_back("plugins.collision=" + s.args.audit_backend);
  const Problem audit_problem = loadProblem(file, audit_sets);
  const Auditor auditor{audit_problem, buildScene(audit_problem, s.registry)};
  const std::string name = fs::path(file).stem().string();
  for (std::size_t q = 0; q < s.pipelines.size(); ++q) {
    for (int seed = 1; seed <= s.args.seeds; ++seed) {
      const std::size_t index = p * per_problem + q * std::size_t(s.args.seeds) + std::size_t(seed - 1);
      if (!s.shard.has(index)) continue;
      const Pipeline& pipeline = s.pipelines[q];
      BenchRun run{file, name, pipeline, shared, seed, s.args.run_timeout, s.args.trajectory};
      run.sets.insert(run.sets.end(), pipeline.second.begin(), pipeline.second.end());
      run.sets.push_back("seed_planner.rng_seed=" + std::to_string(seed));
      const std::string label = name + " " + pipeline.first + " seed " + std::to_string(seed);
      line.show(benchProgress(s.rows.size(), s.total, s.started) + ": " + label);
      nlohmann::json row = runInChild(run, s.self, s.scratch, auditor);
      row["run"] = index;
      row["host"] = s.host;
      if (s.rows_file) s.rows_file << row.dump() << '\n' << std::flush;
      if (!s.args.quiet) line.message("bench: " + label + ": " + row["status"].get<std::string>());
      s.rows.push_back(std::move(row));
    }
  }
}

std::vector<std::string> problemNames(const std::vector<std::string>& files) {
  std::vector<std::string> names;
  for (const std::string& file : files) names.push_back(fs::path(file).stem().string());
  return names;
}

void writeSummary(const BenchArguments& args, const std::string& summary, std::ostream& out) {
  if (!args.summary.empty()) writeFile(args.summary, summary, "--summary");
  out << summary;
}

/** `--merge`: rows of several shards (or runs) as one bench's: in run order, each run once. */
int mergeRows(const BenchArguments& args, std::ostream& out) {
  std::map<std::size_t, nlohmann::json> by_run;
  for (const std::string& file : args.merge) {
    std::ifstream in(file);
    if (!in) throw InputError("--merge " + file, "cannot read the file");
    int line_number = 0;
    for (std::string line; std::getline(in, line);) {
      ++line_number;
      if (line.empty()) continue;
      const std::string where = file + ":" + std::to_string(line_number);
      nlohmann::json row = nlohmann::json::parse(line, nullptr, false);
      if (row.is_discarded() || !row.is_object() || !row.contains("run") ||
          !row["run"].is_number_unsigned() || !row.contains("problem") || !row.contains("pipeline"))
        throw InputError(where, "not a row of varplan bench (JSON with run, problem, pipeline)");
      const std::size_t run = row["run"].get<std::size_t>();
      if (!by_run.emplace(run, std::move(row)).second)
        throw InputError(where, "run " + std::to_string(run) + " appears twice in the merged rows");
    }
  }
  std::vector<nlohmann::json> rows{};
  std::vector<std::string> names;
  std::vector<Pipeline> pipelines;
  for (auto& [run, row] : by_run) {
    const std::string name = row["problem"].get<std::string>(), pipeline = row["pipeline"].get<std::string>();
    if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
    if (std::none_of(pipelines.begin(), pipelines.end(),
                     [&](const Pipeline& p) { return p.first == pipeline; }))
      pipelines.push_back({pipeline, {}});
    rows.push_back(std::move(row));
  }
  if (!args.rows.empty()) {
    std::string text;
    for (const nlohmann::json& row : rows) text += row.dump() + "\n";
    writeFile(args.rows, text, "--rows");
  }
  writeSummary(args, benchSummary(rows, names, pipelines), out);
  return 0;
}

int runBench(const BenchArguments& args, std::ostream& out, std::ostream& err) {
  return guarded(err, [&] {
    if (args.list) return listPipelines(out);
    if (!args.merge.empty()) return mergeRows(args, out);
    if (args.problems.empty()) throw InputError("bench", "no problem files given");
    // Custom pipelines alone replace the default list: a user naming them wants just those.
    const std::string builtin =
        args.pipelines.empty() && args.custom.empty() ? kDefaultPipelines : args.pipelines;
    BenchSession s{args, selectPipelines(builtin, args.custom), parseShard(args.shard)};
    const std::size_t all = args.problems.size() * s.pipelines.size() * std::size_t(args.seeds);
    if (args.count) {
      out << all << '\n';
      return 0;
    }
    s.host = hostName();
    fs::create_directories(s.scratch);
    if (!args.rows.empty()) {
      s.rows_file.open(args.rows);
      if (!s.rows_file) throw InputError("--rows " + args.rows, "cannot write the file");
    }
    for (std::size_t k = 0; k < all; ++k) s.total += s.shard.has(k) ? 1 : 0;
    ProgressLine line(err, !args.quiet);
    for (std::size_t p = 0; p < args.problems.size(); ++p) benchProblem(s, p, line);
    fs::remove_all(s.scratch);
    writeSummary(args, benchSummary(s.rows, problemNames(args.problems), s.pipelines), out);
    return 0;
  });
}

}  // namespace

Command addBenchCommand(CLI::App& app) {
  auto args = std::make_shared<BenchArguments>();
  CLI::App* cmd = app.add_subcommand(
      "bench",
      "problems x pipelines x seeds; every path audited by one backend; rows and a Markdown summary");
  cmd->add_option("problems", args->problems, "problem YAML files");
  cmd->add_option("--pipelines", args->pipelines,
                  std::string("comma-separated built-in pipelines (see --list); default ") +
                      kDefaultPipelines + " unless --pipeline is given");
  cmd->add_option("--pipeline", args->custom, "a custom pipeline NAME=key=value;key=value (repeatable)");
  cmd->add_option("--seeds", args->seeds, "RNG seeds 1..N per problem and pipeline (default 5)")
      ->check(CLI::Range(1, 100000));
  cmd->add_option("--backend", args->backend, "one collision backend for every run and the audit");
  cmd->add_option(
      "--audit-backend", args->audit_backend,
      "audit every path with this backend instead of the runs' (a path it refuses counts as 'collides')");
  cmd->add_option("--time-limit", args->time_limit, "seed_planner.time_limit (s) for every run");
  cmd->add_option("--run-timeout", args->run_timeout,
                  "wall seconds before a run is killed and counted as 'timeout' (default 600)")
      ->check(CLI::Range(1e-3, 1e7));
  cmd->add_option("--set", args->sets, "override a problem key in every run")->take_all();
  cmd->add_option("--rows", args->rows, "write one JSON line per run here");
  cmd->add_option("--summary", args->summary, "also write the Markdown summary here");
  cmd->add_flag("--list", args->list, "list the built-in pipelines");
  cmd->add_option(
      "--shard", args->shard,
      "K/N: run only the runs whose index is K-1 modulo N (job arrays; rows keep the index as run)");
  cmd->add_flag("--count", args->count, "print how many runs the arguments make, and run nothing");
  cmd->add_option("--merge", args->merge, "merge these rows files (of shards) into one summary; runs nothing")
      ->take_all();
  cmd->add_flag("--quiet", args->quiet, "no progress on stderr");
  cmd->add_flag(
      "--trajectory", args->trajectory,
      "every run also times its path (plan --trajectory): rows get motion_time_s, the summary a column");
  return {cmd, [args](std::ostream& out, std::ostream& err) { return runBench(*args, out, err); }};
}

}  // namespace varplan::cli
