// One bench run: `varplan plan` in a child process (OMPL's generator and a crash stay there),
// its result read back and its path audited by the problem's one audit backend.
#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <condition_variable>
#include <csignal>
#include <cstring>
#include <fstream>
#include <mutex>
#include <thread>

#include "varplan/bench.h"
#include "varplan/path_audit.h"
#include "varplan/plugin/path_utils.h"

extern char** environ;

namespace varplan::cli {
namespace {

namespace fs = std::filesystem;

struct Spawned {
  int code = 127;
  int signal = 0;           ///< the signal that ended the child; 0: it exited
  bool timed_out = false;   ///< the watchdog killed it
  double max_rss_mb = 0.0;  ///< the child's peak resident memory
};

/** Kills pid with SIGKILL unless it has ended within timeout_s: waits without reaping (so the
 *  pid cannot be reused under the watchdog), then reaps. Returns whether it was killed. */
bool waitWithDeadline(pid_t pid, double timeout_s) {
  std::mutex mutex;
  std::condition_variable ended;
  bool done = false;
  bool killed = false;
  std::thread watchdog([&] {
    std::unique_lock lock(mutex);
    if (!ended.wait_for(lock, std::chrono::duration<double>(timeout_s), [&] { return done; })) {
      kill(pid, SIGKILL);
      killed = true;
    }
  });
  siginfo_t info{};
  while (waitid(P_PID, static_cast<id_t>(pid), &info, WEXITED | WNOWAIT) != 0 && errno == EINTR) {
  }
  {
    const std::lock_guard lock(mutex);
    done = true;
  }
  ended.notify_one();
  watchdog.join();
  return killed;
}

/** Runs argv with stdout and stderr discarded, killed after timeout_s. */
Spawned spawn(const std::vector<std::string>& argv, double timeout_s) {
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
  Spawned spawned;
  spawned.timed_out = waitWithDeadline(pid, timeout_s);
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  spawned.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  spawned.signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
  spawned.max_rss_mb = double(usage.ru_maxrss) / 1024.0;
  return spawned;
}

/** What a child that wrote no result status says: its exit code, its signal or the timeout. */
std::string childStatus(const Spawned& child) {
  if (child.timed_out) return "timeout";
  if (child.signal != 0) {
    const char* name = sigabbrev_np(child.signal);
    return "signal " + std::to_string(child.signal) + " (SIG" + (name ? name : "?") + ")";
  }
  return "exit " + std::to_string(child.code);
}

/** The child's result, or an empty object when it wrote none (it crashed or was killed). */
nlohmann::json readJson(const fs::path& file) {
  std::ifstream in(file);
  if (!in) return nlohmann::json::object();
  try {
    nlohmann::json parsed = nlohmann::json::parse(in);
    return parsed.is_object() ? parsed : nlohmann::json::object();
  } catch (const nlohmann::json::exception&) {
    return nlohmann::json::object();
  }
}

/** A field of an object, or null when the object or the field is absent. */
nlohmann::json field(const nlohmann::json& object, const char* key) {
  return object.is_object() && object.contains(key) ? object[key] : nlohmann::json();
}

/** What the result says of each stage: the figures the formatters over rows need, as
 *  {row key, result section ("" for the top level), key in that section}. */
void addStages(const nlohmann::json& result, nlohmann::json& row) {
  static const char* const kFields[][3] = {
      {"dof", "", "dof"},
      {"seed_status", "", "seed_status"},
      {"message", "", "message"},
      {"seed_milestones", "seed", "milestones"},
      {"seed_length", "seed", "path_length"},
      {"seed_least_distance", "seed", "min_distance"},
      {"seed_points", "seed", "points"},
      {"shortened_length", "shortened", "path_length"},
      {"shortened_least_distance", "shortened", "min_distance"},
      {"optimized_length", "optimized", "path_length"},
      {"optimized_least_distance", "optimized", "min_distance"},
      {"converged", "optimized", "converged"},
      {"iterations", "optimized", "iterations"},
      {"rounds", "optimized", "rounds"},
      {"stopped_by", "optimized", "stopped_by"},
      {"returned_seed", "optimized", "returned_seed"},
      {"multi_start_topologies", "multi_start", "topologies"},
      {"multi_start_wall_s", "multi_start", "wall_s"},
      {"multi_start_threads", "multi_start", "threads"},
      {"motion_time_s", "trajectory", "duration"},
      {"per_segment_motion_s", "trajectory", "per_segment_duration"},
  };
  for (const auto& [key, section, name] : kFields) {
    row[key] = field(*section ? field(result, section) : result, name);
  }
  for (const auto& [key, section] : {std::pair{"seed_s", "seed"}, std::pair{"shortener_s", "shortened"},
                                     std::pair{"optimizer_s", "optimized"}}) {
    const nlohmann::json seconds = field(field(result, section), "time_s");
    row[key] = seconds.is_number() ? seconds : nlohmann::json(0.0);  // a stage that did not run took no time
  }
}

}  // namespace

nlohmann::json runInChild(const BenchRun& run, const fs::path& self, const fs::path& scratch,
                          const Auditor& auditor) {
  const fs::path json = scratch / "result.json";
  fs::remove(json);
  std::vector<std::string> argv{self.string(), "plan", run.file, "--quiet", "--json", json.string()};
  for (const std::string& s : run.sets) argv.insert(argv.end(), {"--set", s});
  if (run.trajectory) argv.push_back("--trajectory");
  const auto start = std::chrono::steady_clock::now();
  const Spawned child = spawn(argv, run.timeout_s);
  const double wall = secondsSince(start);
  const nlohmann::json result = readJson(json);
  nlohmann::json row{
      {"problem", run.problem}, {"file", run.file}, {"pipeline", run.pipeline.first}, {"seed", run.seed},
      {"exit", child.code},     {"wall_s", wall},   {"max_rss_mb", child.max_rss_mb}};
  const std::string plan_status = child.timed_out ? "timeout" : result.value("status", childStatus(child));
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
