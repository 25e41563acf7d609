#include "varplan/pipeline/multi_start.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <mutex>
#include <thread>

#include "varplan/plugin/errors.h"
#include "varplan/plugin/path_utils.h"

namespace varplan {
namespace {

/** The configuration at arc-length fraction s of a polyline. */
Configuration atFraction(const Path& path, const std::vector<double>& cumulative, double s) {
  return pointAtLength(path, cumulative, s * cumulative.back()).q;
}

}  // namespace

bool sameTopology(const PathChecker& checker, const Path& a, const Path& b, int rungs) {
  const std::vector<double> la = cumulativeLengths(a), lb = cumulativeLengths(b);
  for (int i = 0; i < rungs; ++i) {
    const double s = static_cast<double>(i) / (rungs - 1);
    if (!checker.segmentFree(atFraction(a, la, s), atFraction(b, lb, s))) return false;
  }
  return true;
}

namespace {

/** The runs: seeds rng_seed, rng_seed + 1, ...; and, when optimising, the guess planner's
 *  path (the straight segment by default) with the smooth penalty. */
std::vector<Problem> startProblems(const Problem& problem, MultiStartResult& out) {
  std::vector<Problem> problems;
  for (int k = 0; k < problem.multi_start.seeds; ++k) {
    Problem p = problem;
    p.rng_seed = problem.rng_seed + static_cast<std::uint64_t>(k);
    problems.push_back(std::move(p));
    out.runs.push_back({problem.plugins.seed, problems.back().rng_seed, {}, false, -1, 0.0});
  }
  const std::string& guess = problem.multi_start.guess_planner;
  if (problem.plugins.solver != "none" && guess != "none" && problem.plugins.seed != guess) {
    Problem p = problem;
    p.plugins.seed = guess;
    p.variational.potential = PotentialKind::Smooth;
    problems.push_back(std::move(p));
    out.runs.push_back({guess + "+smooth", problem.rng_seed, {}, false, -1, 0.0});
  }
  return problems;
}

/** The caller's thread watches the clock while the workers run; true if the budget cut them short. */
bool watchBudget(double seconds, std::chrono::steady_clock::time_point start,
                 const std::atomic<std::size_t>& finished, std::size_t total, const CancelToken* caller,
                 CancelToken& budget) {
  const auto deadline = start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                    std::chrono::duration<double>(seconds));
  while (finished.load() < total && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    if (caller && caller->cancelled()) break;
  }
  if (finished.load() >= total) return false;
  budget.cancel();
  return true;
}

/** Every run on a pool of threads; the first exception cancels the rest and is rethrown. */
void runOnPool(const std::vector<Problem>& problems, const PluginRegistry& registry,
               const PlanOptions& options, double time_budget, MultiStartResult& out) {
  CancelToken budget;
  const auto start = std::chrono::steady_clock::now();
  std::atomic<std::size_t> next{0}, finished{0};
  std::mutex failure_mutex;
  std::exception_ptr failure;
  auto worker = [&] {
    for (std::size_t k = next++; k < problems.size(); k = next++) {
      if (budget.cancelled()) return;
      PlanOptions run_options;
      run_options.cancel = &budget;
      run_options.trajectory = options.trajectory;
      try {
        out.runs[k].result = plan(problems[k], registry, run_options);
        out.runs[k].ran = true;
      } catch (...) {
        std::lock_guard lock(failure_mutex);
        if (!failure) failure = std::current_exception();
        budget.cancel();
      }
      const std::size_t done = ++finished;
      if (options.status) {
        options.status("multi-start: " + std::to_string(done) + "/" + std::to_string(problems.size()) +
                       " runs done");
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < out.threads; ++t) pool.emplace_back(worker);
  if (time_budget > 0.0) {
    out.budget_exhausted = watchBudget(time_budget, start, finished, problems.size(), options.cancel, budget);
  }
  for (std::thread& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
  out.wall_s = secondsSince(start);
}

/** Selection and grouping on the caller's thread, in run order: deterministic. */
void groupByTopology(const Problem& problem, const PluginRegistry& registry, MultiStartResult& out) {
  const Scene scene = buildScene(problem, registry);
  std::vector<Path> representatives;
  std::vector<int> best_of_group;
  for (std::size_t k = 0; k < out.runs.size(); ++k) {
    StartRun& run = out.runs[k];
    if (!run.ran || run.result.status != PlanStatus::Success || run.result.path.empty()) continue;
    run.length = pathLength(run.result.path);
    const Path internal = toInternalPath(problem, *scene.robot, run.result.path);
    for (std::size_t g = 0; g < representatives.size() && run.topology < 0; ++g) {
      if (sameTopology(*scene.checker, representatives[g], internal)) run.topology = static_cast<int>(g);
    }
    if (run.topology < 0) {
      run.topology = static_cast<int>(representatives.size());
      representatives.push_back(internal);
      best_of_group.push_back(static_cast<int>(k));
    } else if (run.length < out.runs[std::size_t(best_of_group[std::size_t(run.topology)])].length) {
      best_of_group[std::size_t(run.topology)] = static_cast<int>(k);
    }
    if (out.best < 0 || run.length < out.runs[std::size_t(out.best)].length) out.best = static_cast<int>(k);
  }
  out.topologies = static_cast<int>(representatives.size());
  for (int k : best_of_group) {
    if (k != out.best) out.alternatives.push_back(k);
  }
  std::sort(out.alternatives.begin(), out.alternatives.end(), [&out](int a, int b) {
    const double la = out.runs[std::size_t(a)].length, lb = out.runs[std::size_t(b)].length;
    return la < lb || (la == lb && a < b);
  });
}

}  // namespace

MultiStartResult planMultiStart(const Problem& problem, const PluginRegistry& registry,
                                const PlanOptions& options) {
  MultiStartResult out;
  const std::vector<Problem> problems = startProblems(problem, out);
  // Validate once on this thread, so that bad input is an InputError, not a failed run.
  (void)resolvePlugins(problem, registry);
  const std::string& guess = problem.multi_start.guess_planner;
  if (guess != "none" && !registry.has(PluginKind::SeedPlanner, guess)) {
    throw InputError(problem.where("multi_start.guess_planner"),
                     "multi_start.guess_planner: unknown seed plugin '" + guess + "' (or none)");
  }
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const int wanted = problem.multi_start.threads > 0 ? problem.multi_start.threads : static_cast<int>(cores);
  out.threads = std::max(1, std::min<int>(wanted, static_cast<int>(problems.size())));
  runOnPool(problems, registry, options, problem.multi_start.time_budget, out);
  groupByTopology(problem, registry, out);
  return out;
}

}  // namespace varplan
