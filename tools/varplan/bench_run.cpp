// One bench run: `varplan plan` in a child process (OMPL's generator and a crash stay there),
// its result read back and its path audited by the problem's one audit backend.
#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>

#include "varplan/bench.h"
#include "varplan/path_audit.h"
#include "varplan/plugin/path_utils.h"

extern char** environ;

namespace varplan::cli {
namespace {

namespace fs = std::filesystem;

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

nlohmann::json readJson(const fs::path& file) {
  std::ifstream in(file);
  if (!in) return {};
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception&) {
    return {};
  }
}

/** A field of an object, or null when the object or the field is absent. */
nlohmann::json field(const nlohmann::json& object, const char* key) {
  return object.is_object() && object.contains(key) ? object[key] : nlohmann::json();
}

/** What the result says of each stage: the figures the formatters over rows need. */
void addStages(const nlohmann::json& result, nlohmann::json& row) {
  const nlohmann::json seed = field(result, "seed"), optimized = field(result, "optimized");
  row["dof"] = field(result, "dof");
  row["seed_status"] = field(result, "seed_status");
  row["seed_milestones"] = field(seed, "milestones");
  row["seed_length"] = field(seed, "path_length");
  row["seed_least_distance"] = field(seed, "min_distance");
  row["seed_points"] = field(seed, "points");
  row["seed_s"] = field(seed, "time_s").is_number() ? field(seed, "time_s") : nlohmann::json(0.0);
  row["optimizer_s"] =
      field(optimized, "time_s").is_number() ? field(optimized, "time_s") : nlohmann::json(0.0);
  row["optimized_length"] = field(optimized, "path_length");
  row["optimized_least_distance"] = field(optimized, "min_distance");
  row["converged"] = field(optimized, "converged");
  row["iterations"] = field(optimized, "iterations");
  row["rounds"] = field(optimized, "rounds");
  row["stopped_by"] = field(optimized, "stopped_by");
  row["returned_seed"] = field(optimized, "returned_seed");
  row["message"] = field(result, "message");
  const nlohmann::json multi = field(result, "multi_start");
  if (multi.is_object()) {
    row["multi_start_topologies"] = field(multi, "topologies");
    row["multi_start_wall_s"] = field(multi, "wall_s");
    row["multi_start_threads"] = field(multi, "threads");
  }
}

}  // namespace

nlohmann::json runInChild(const BenchRun& run, const fs::path& self, const fs::path& scratch,
                          const Auditor& auditor) {
  const fs::path json = scratch / "result.json";
  fs::remove(json);
  std::vector<std::string> argv{self.string(), "plan", run.file, "--quiet", "--json", json.string()};
  for (const std::string& s : run.sets) argv.insert(argv.end(), {"--set", s});
  const auto start = std::chrono::steady_clock::now();
  const Spawned child = spawn(argv);
  const double wall = secondsSince(start);
  const nlohmann::json result = readJson(json);
  nlohmann::json row{
      {"problem", run.problem}, {"file", run.file}, {"pipeline", run.pipeline.first}, {"seed", run.seed},
      {"exit", child.code},     {"wall_s", wall},   {"max_rss_mb", child.max_rss_mb}};
  const std::string plan_status = result.value("status", std::string("exit ") + std::to_string(child.code));
  row["plan_status"] = plan_status;
  row["audit_backend"] = auditor.scene.collision_plugin;
  std::string status = plan_status;
  if (plan_status == "success") {
    const Path path = readResultPath(json.string(), "bench");
    const PathAudit audit = auditPath(auditor.problem, auditor.scene, path);
    if (!audit.free() || !audit.exact_ends) status = "collides";  // a failure, whoever produced it
    row["least_distance"] = audit.certified;
    row["path_length"] = pathLength(path);
    row["points"] = audit.points;
  }
  row["status"] = status;
  addStages(result, row);
  return row;
}

}  // namespace varplan::cli
