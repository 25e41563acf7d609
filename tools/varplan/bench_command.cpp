// varplan bench: problems x named pipelines x seeds, each run in its own process (OMPL's
// random seed is process-wide), every returned path audited by one backend.
#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>

#include "varplan/guarded.h"
#include "varplan/path_audit.h"
#include "varplan/plugin/errors.h"
#include "varplan/plugin/path_utils.h"
#include "varplan/spatial_commands.h"

extern char** environ;

namespace varplan::cli {
namespace {

namespace fs = std::filesystem;

/** The built-in pipelines: --set overrides on top of the problem file. */
const std::map<std::string, std::vector<std::string>>& builtinPipelines() {
  static const std::map<std::string, std::vector<std::string>> table{
      {"sbl+variational", {"plugins.seed=sbl", "plugins.solver=kinsol"}},
      {"sbl+variational:newton", {"plugins.seed=sbl", "plugins.solver=newton"}},
      {"sbl+variational:paper",
       {"plugins.seed=sbl", "plugins.solver=kinsol", "variational.formulation=paper"}},
      {"sbl", {"plugins.seed=sbl", "plugins.solver=none"}},
      {"straight+smooth",
       {"plugins.seed=straight_line", "plugins.solver=kinsol", "variational.potential=smooth"}},
      {"ompl:RRTConnect",
       {"plugins.seed=ompl", "seed_planner.ompl.planner=RRTConnect", "plugins.solver=none"}},
      {"ompl:RRTConnect+simplifyMax",
       {"plugins.seed=ompl", "seed_planner.ompl.planner=RRTConnect", "seed_planner.ompl.simplify=max",
        "plugins.solver=none"}},
      {"ompl:SBL+simplifyMax",
       {"plugins.seed=ompl", "seed_planner.ompl.planner=SBL", "seed_planner.ompl.simplify=max",
        "plugins.solver=none"}},
      {"ompl:RRTConnect+variational",
       {"plugins.seed=ompl", "seed_planner.ompl.planner=RRTConnect", "plugins.solver=kinsol"}},
      {"ompl:RRTstar", {"plugins.seed=ompl", "seed_planner.ompl.planner=RRTstar", "plugins.solver=none"}},
      {"ompl:BITstar", {"plugins.seed=ompl", "seed_planner.ompl.planner=BITstar", "plugins.solver=none"}},
  };
  return table;
}

std::vector<std::string> split(const std::string& text, char by) {
  std::vector<std::string> parts;
  std::stringstream stream(text);
  for (std::string part; std::getline(stream, part, by);) {
    if (!part.empty()) parts.push_back(part);
  }
  return parts;
}

struct Spawned {
  int code = 127;
  double max_rss_mb = 0.0;  ///< the child's peak resident memory
};

/** Runs argv with stdout and stderr discarded. */
Spawned spawn(const std::vector<std::string>& argv) {
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  const int failed = posix_spawn(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (failed != 0) return {};
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : 128, double(usage.ru_maxrss) / 1024.0};
}

double quantile(std::vector<double> values, double q) {
  if (values.empty()) return std::nan("");
  std::sort(values.begin(), values.end());
  const double at = q * double(values.size() - 1);
  const std::size_t lo = std::size_t(at), hi = std::min(lo + 1, values.size() - 1);
  return values[lo] + (at - double(lo)) * (values[hi] - values[lo]);
}

std::string spread(const std::vector<double>& values, int digits) {
  if (values.empty()) return "-";
  std::ostringstream out;
  out << std::fixed << std::setprecision(digits) << quantile(values, 0.5) << " [" << quantile(values, 0.25)
      << ", " << quantile(values, 0.75) << "]";
  return out.str();
}

double number(const nlohmann::json& object, const char* key) {
  return object.is_object() && object.contains(key) && object[key].is_number() ? object[key].get<double>()
                                                                               : 0.0;
}

}  // namespace

int runBench(const BenchArguments& args, std::ostream& out, std::ostream& err) {
  return guarded(err, [&] {
    PluginRegistry registry;
    registry.loadFrom(PluginRegistry::defaultSearchPath());
    if (args.list) {
      for (const auto& [name, sets] : builtinPipelines()) {
        out << name << ':';
        for (const std::string& s : sets) out << ' ' << s;
        out << '\n';
      }
      return 0;
    }
    if (args.problems.empty()) throw InputError("bench", "no problem files given");
    std::vector<std::pair<std::string, std::vector<std::string>>> pipelines;
    for (const std::string& name : split(args.pipelines, ',')) {
      const auto found = builtinPipelines().find(name);
      if (found == builtinPipelines().end()) {
        throw InputError("--pipelines " + name,
                         "unknown pipeline (varplan bench --list shows them; or use --pipeline NAME=SETS)");
      }
      pipelines.emplace_back(name, found->second);
    }
    for (const std::string& custom : args.custom) {
      const auto equals = custom.find('=');
      if (equals == std::string::npos || equals == 0)
        throw InputError("--pipeline " + custom, "expected NAME=key=value;key=value");
      pipelines.emplace_back(custom.substr(0, equals), split(custom.substr(equals + 1), ';'));
    }
    if (pipelines.empty()) throw InputError("--pipelines", "no pipeline selected");

    const fs::path self = fs::read_symlink("/proc/self/exe");
    const fs::path scratch = fs::temp_directory_path() / ("varplan-bench-" + std::to_string(getpid()));
    fs::create_directories(scratch);
    std::ofstream rows;
    if (!args.rows.empty()) {
      rows.open(args.rows);
      if (!rows) throw InputError("--rows " + args.rows, "cannot write the file");
    }
    struct Cell {
      int runs = 0, successes = 0;
      std::vector<double> length, clearance, seed_s, optimiser_s, wall_s;
    };
    std::map<std::pair<std::string, std::string>, Cell> cells;
    std::vector<std::string> problem_names;
    for (const std::string& file : args.problems) {
      std::vector<std::string> base = args.sets;
      if (!args.backend.empty()) base.push_back("plugins.collision=" + args.backend);
      // The one backend that audits every path, whoever produced it.
      const Problem audit_problem = loadProblem(file, base);
      const Scene audit_scene = buildScene(audit_problem, registry);
      const std::string name = fs::path(file).stem().string();
      problem_names.push_back(name);
      for (const auto& [pipeline, sets] : pipelines) {
        for (int seed = 1; seed <= args.seeds; ++seed) {
          std::vector<std::string> argv{self.string(), "plan", file, "--quiet"};
          const fs::path json = scratch / "result.json";
          fs::remove(json);
          argv.insert(argv.end(), {"--json", json.string()});
          std::vector<std::string> all = base;
          all.insert(all.end(), sets.begin(), sets.end());
          all.push_back("seed_planner.rng_seed=" + std::to_string(seed));
          if (args.time_limit > 0.0)
            all.push_back("seed_planner.time_limit=" + std::to_string(args.time_limit));
          for (const std::string& s : all) argv.insert(argv.end(), {"--set", s});
          const auto start = std::chrono::steady_clock::now();
          const Spawned child = spawn(argv);
          const int code = child.code;
          const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
          nlohmann::json result;
          if (std::ifstream in(json); in) {
            try {
              result = nlohmann::json::parse(in);
            } catch (const nlohmann::json::exception&) {
            }
          }
          nlohmann::json row{{"problem", name}, {"pipeline", pipeline}, {"seed", seed},
                             {"exit", code},    {"wall_s", wall},       {"max_rss_mb", child.max_rss_mb}};
          const std::string plan_status = result.value("status", std::string("exit ") + std::to_string(code));
          row["plan_status"] = plan_status;
          std::string status = plan_status;
          Cell& cell = cells[{name, pipeline}];
          ++cell.runs;
          if (plan_status == "success") {
            const PathAudit audit =
                auditPath(audit_problem, audit_scene, readResultPath(json.string(), "bench"));
            if (!audit.free() || !audit.exact_ends) status = "collides";  // a failure, whoever produced it
            row["least_distance"] = audit.certified;
            row["path_length"] = pathLength(readResultPath(json.string(), "bench"));
            row["points"] = audit.points;
          }
          row["status"] = status;
          const nlohmann::json seed_info = result.contains("seed") ? result["seed"] : nlohmann::json();
          const nlohmann::json optimized =
              result.contains("optimized") ? result["optimized"] : nlohmann::json();
          row["seed_s"] = number(seed_info, "time_s");
          row["optimiser_s"] = number(optimized, "time_s");
          row["iterations"] = number(optimized, "iterations");
          if (status == "success") {
            ++cell.successes;
            cell.length.push_back(row["path_length"].get<double>());
            cell.clearance.push_back(row["least_distance"].get<double>());
            cell.seed_s.push_back(row["seed_s"].get<double>());
            cell.optimiser_s.push_back(row["optimiser_s"].get<double>());
          }
          cell.wall_s.push_back(wall);
          if (rows) rows << row.dump() << '\n' << std::flush;
          if (!args.quiet)
            err << "bench: " << name << " " << pipeline << " seed " << seed << ": " << status << '\n';
        }
      }
    }
    fs::remove_all(scratch);

    std::ostringstream summary;
    summary
        << "| problem | pipeline | success | length, median [IQR] | least distance, median [IQR] | seed s | "
           "optimiser s | wall s |\n|---|---|---|---|---|---|---|---|\n";
    for (const std::string& name : problem_names) {
      for (const auto& [pipeline, sets] : pipelines) {
        const Cell& c = cells[{name, pipeline}];
        summary << "| " << name << " | " << pipeline << " | " << c.successes << "/" << c.runs << " | "
                << spread(c.length, 2) << " | " << spread(c.clearance, 4) << " | " << spread(c.seed_s, 2)
                << " | " << spread(c.optimiser_s, 2) << " | " << spread(c.wall_s, 2) << " |\n";
      }
    }
    if (!args.summary.empty()) {
      std::ofstream file(args.summary);
      if (!file || !(file << summary.str()))
        throw InputError("--summary " + args.summary, "cannot write the file");
    }
    out << summary.str();
    return 0;
  });
}

}  // namespace varplan::cli
