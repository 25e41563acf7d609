// varplan bench: problems x named pipelines x seeds, each run in its own process, every
// returned path audited by one backend; JSON rows and a Markdown summary.
#include <unistd.h>
#include <chrono>

#include <fstream>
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
  bool trajectory = false;  ///< every run times its path (rows: motion_time_s)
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

int runBench(const BenchArguments& args, std::ostream& out, std::ostream& err) {
  return guarded(err, [&] {
    if (args.list) return listPipelines(out);
    if (args.problems.empty()) throw InputError("bench", "no problem files given");
    // Custom pipelines alone replace the default list: a user naming them wants just those.
    const std::string builtin =
        args.pipelines.empty() && args.custom.empty() ? kDefaultPipelines : args.pipelines;
    const std::vector<Pipeline> pipelines = selectPipelines(builtin, args.custom);
    const PluginRegistry registry = loadRegistry();
    const fs::path self = fs::read_symlink("/proc/self/exe");
    const fs::path scratch = fs::temp_directory_path() / ("varplan-bench-" + std::to_string(getpid()));
    fs::create_directories(scratch);
    std::ofstream rows_file;
    if (!args.rows.empty()) {
      rows_file.open(args.rows);
      if (!rows_file) throw InputError("--rows " + args.rows, "cannot write the file");
    }
    std::vector<nlohmann::json> rows;
    std::vector<std::string> names;
    ProgressLine line(err, !args.quiet);
    const std::size_t total = args.problems.size() * pipelines.size() * std::size_t(args.seeds);
    const auto started = std::chrono::steady_clock::now();
    for (const std::string& file : args.problems) {
      const std::vector<std::string> shared = sharedSets(args);
      std::vector<std::string> audit_sets = shared;
      if (!args.audit_backend.empty()) audit_sets.push_back("plugins.collision=" + args.audit_backend);
      const Problem audit_problem = loadProblem(file, audit_sets);
      const Auditor auditor{audit_problem, buildScene(audit_problem, registry)};
      names.push_back(fs::path(file).stem().string());
      for (const Pipeline& pipeline : pipelines) {
        for (int seed = 1; seed <= args.seeds; ++seed) {
          BenchRun run{file, names.back(), pipeline, shared, seed, args.run_timeout, args.trajectory};
          run.sets.insert(run.sets.end(), pipeline.second.begin(), pipeline.second.end());
          run.sets.push_back("seed_planner.rng_seed=" + std::to_string(seed));
          line.show(benchProgress(rows.size(), total, started) + ": " + run.problem + " " + pipeline.first +
                    " seed " + std::to_string(seed));
          rows.push_back(runInChild(run, self, scratch, auditor));
          if (rows_file) rows_file << rows.back().dump() << '\n' << std::flush;
          if (!args.quiet) {
            line.message("bench: " + run.problem + " " + pipeline.first + " seed " + std::to_string(seed) +
                         ": " + rows.back()["status"].get<std::string>());
          }
        }
      }
    }
    fs::remove_all(scratch);
    const std::string summary = benchSummary(rows, names, pipelines);
    if (!args.summary.empty()) writeFile(args.summary, summary, "--summary");
    out << summary;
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
  cmd->add_flag("--quiet", args->quiet, "no progress on stderr");
  cmd->add_flag(
      "--trajectory", args->trajectory,
      "every run also times its path (plan --trajectory): rows get motion_time_s, the summary a column");
  return {cmd, [args](std::ostream& out, std::ostream& err) { return runBench(*args, out, err); }};
}

}  // namespace varplan::cli
