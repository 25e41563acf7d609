// plan(): the pipeline as the stages it runs. Resolve the plugins, build the scene and check
// the ends, seed, certify the seed, shorten, optimise (whose stage certifies its own path),
// report.
#include "varplan/pipeline/planner.h"

#include <algorithm>
#include <chrono>
#include <future>

#include "pipeline_internal.h"
#include "varplan/plugin/errors.h"

namespace varplan {
namespace {
using detail::formatDouble;
using detail::locate;

void progress(const PlanOptions& options, const std::string& message) {
  if (options.progress) options.progress(message);
}

bool optimizes(const Problem& problem) {
  return problem.plugins.solver != "none";
}

/** The seed planner and solver found and their sections validated; parameters recorded. */
ResolvedPlugins resolveStage(const Problem& problem, const PluginRegistry& registry,
                             const PlanOptions& options, PlanResult& result) {
  result.plugins = selectPlugins(problem, registry);
  ResolvedPlugins resolved = resolvePlugins(problem, registry);
  detail::recordParameters(problem, "seed_planner." + problem.plugins.seed, resolved.seed_parameters, result);
  detail::recordParameters(problem, "collision_backend." + result.plugins.collision,
                           resolved.collision_parameters, result);
  if (optimizes(problem)) {
    detail::recordParameters(problem, "bvp_solver." + problem.plugins.solver, resolved.solver_parameters,
                             result);
  }
  if (problem.plugins.shortener != "none") {
    detail::recordParameters(problem, "path_shortener." + problem.plugins.shortener,
                             resolved.shortener_parameters, result);
  }
  for (const std::string& warning : resolved.warnings) progress(options, "warning: " + warning);
  return resolved;
}

/** Weights and both ends checked against the scene (InputError when wrong). */
void sceneStage(const Problem& problem, const Scene& scene, PlanResult& result) {
  result.dof = scene.robot->dof();
  result.joint_names = scene.robot->jointNames();
  if (!problem.variational.weights.empty() &&
      static_cast<int>(problem.variational.weights.size()) != result.dof) {
    throw InputError(locate(problem, "variational.weights"),
                     "variational.weights has " + std::to_string(problem.variational.weights.size()) +
                         " entries but the robot has " + std::to_string(result.dof) + " joints");
  }
  detail::recordCommonParameters(problem, *scene.robot,
                                 toInternal(problem, *scene.robot, problem.start, "start"),
                                 toInternal(problem, *scene.robot, problem.goal, "goal"), result);
  result.clearance = detail::effectiveClearance(problem, *scene.robot);
  const CheckReport check = checkEndpoints(problem, scene);
  if (!check.ok())
    throw InputError(locate(problem, check.failedKey()), check.problemDescription(*scene.backend));
}

/** Runs the seed planner; false (status no_seed) when it found nothing. */
bool seedStage(const Problem& problem, const PluginRegistry& registry, const ResolvedPlugins& resolved,
               const Scene& scene, const PlanOptions& options, PlanResult& result, Path& seed_path) {
  std::unique_ptr<SeedPlanner> planner = registry.createSeedPlanner(problem.plugins.seed);
  const Termination termination(problem.time_limit, options.cancel);
  const PathChecker limited = scene.checker->withStop(termination);  // no edge outlasts the limit
  SeedPlannerRequest request{limited,
                             toInternal(problem, *scene.robot, problem.start, "start"),
                             toInternal(problem, *scene.robot, problem.goal, "goal"),
                             resolved.seed_parameters,
                             problem.rng_seed,
                             termination};
  if (options.status) {
    request.on_progress = [&options](std::size_t milestones) {
      options.status("seed: " + std::to_string(milestones) + " milestones");
    };
  }
  request.accept_colliding_guess =
      problem.variational.potential == PotentialKind::Smooth && optimizes(problem);
  progress(options, "seed: running " + problem.plugins.seed);
  const auto start = std::chrono::steady_clock::now();
  SeedResult seed = planner->plan(request);
  result.seed_time_s = secondsSince(start);
  result.seed_status = toString(seed.status);
  result.seed_milestones = seed.milestones;
  if (seed.status != SeedStatus::Found) {
    result.status = PlanStatus::NoSeed;
    result.message = "seed planner " + problem.plugins.seed + " found no path (" + toString(seed.status) +
                     (seed.message.empty() ? "" : ": " + seed.message) + ")";
    return false;
  }
  result.seed = detail::summariseShape(problem, scene, seed.path, result.seed_time_s);
  result.seed_path = toProblemPath(problem, *scene.robot, seed.path);
  progress(options, "seed: " + std::to_string(seed.path.size()) + " points, length " +
                        formatDouble(result.seed->path_length));
  seed_path = std::move(seed.path);
  return true;
}

/** The seed's certified least distance into result.seed; false when the seed is not certified
 *  free. With `defer` (a shortener runs: no later stage reads that distance, they start from
 *  the shortened path) the seed is only proved free here, which costs a fraction of its least
 *  distance to 1e-4 where it runs level along an obstacle, and `later` computes the distance on
 *  a second thread while the stages run; plan() collects it (resolveSeedDistance). */
bool certifySeed(const Scene& scene, const Path& seed, bool defer, const PlanOptions& options,
                 PlanResult& result, std::future<double>& later) {
  if (defer && scene.checker->pathFree(seed)) {
    later = std::async(std::launch::async,
                       [&checker = *scene.checker, seed] { return checker.pathDistance(seed).lower_bound; });
    return true;
  }
  result.seed->min_distance = scene.checker->pathDistance(seed).lower_bound;
  progress(options, "seed: least distance " + formatDouble(result.seed->min_distance));
  return result.seed->min_distance > 0.0;
}

void resolveSeedDistance(const PlanOptions& options, PlanResult& result, std::future<double>& later) {
  if (!later.valid()) return;
  result.seed->min_distance = later.get();
  progress(options, "seed: least distance " + formatDouble(result.seed->min_distance));
}

bool withinLimits(const RobotModel& robot, const Path& path) {
  return std::all_of(path.begin(), path.end(),
                     [&robot](const Configuration& q) { return robot.withinLimits(q); });
}

/** Shortens the certified seed when a shortener is selected; later stages start from it. */
void shortenStage(const Problem& problem, const PluginRegistry& registry, const ResolvedPlugins& resolved,
                  const Scene& scene, const PlanOptions& options, PlanResult& result, Path& path) {
  if (problem.plugins.shortener == "none") return;
  std::unique_ptr<PathShortener> shortener = registry.createPathShortener(problem.plugins.shortener);
  progress(options, "shortener: running " + problem.plugins.shortener);
  const auto start = std::chrono::steady_clock::now();
  const ShortenerRequest request{*scene.checker,
                                 path,
                                 resolved.shortener_parameters,
                                 problem.rng_seed,
                                 Termination(0.0, options.cancel),
                                 detail::effectiveClearance(problem, *scene.robot)};
  ShortenerResult shortened = shortener->shorten(request);
  result.shortened = detail::summarise(problem, scene, shortened.path, secondsSince(start));
  result.shortener_message = shortened.message;
  progress(options, "shortener: " + std::to_string(shortened.accepted) + " of " +
                        std::to_string(shortened.tried) + " shortcuts taken, length " +
                        formatDouble(result.shortened->path_length) +
                        (shortened.message.empty() ? "" : "; " + shortened.message));
  path = std::move(shortened.path);
}

/** The seed (or its shortened form) as the answer when no solver is selected. */
void returnUnoptimized(const Problem& problem, const Scene& scene, const Path& path,
                       const PlanOptions& options, PlanResult& result) {
  progress(options, "optimiser: none selected (plugins.solver: none); returning the path as it is");
  result.optimized.ran = false;
  result.optimized.stopped_by = "not_run";
  result.path = result.shortened ? toProblemPath(problem, *scene.robot, path) : result.seed_path;
  result.status = PlanStatus::Success;
}

/** Shortens, then optimises (or returns the path as it is), from a certified seed. */
void improveStage(const Problem& problem, const PluginRegistry& registry, const ResolvedPlugins& resolved,
                  const Scene& scene, const PlanOptions& options, PlanResult& result, Path& seed) {
  shortenStage(problem, registry, resolved, scene, options, result, seed);
  if (optimizes(problem)) {
    detail::optimizeStage(problem, registry, resolved, scene, seed, options, result);
  } else {
    returnUnoptimized(problem, scene, seed, options, result);
  }
}

}  // namespace

// Runs of consecutive points of the returned path closer than the clearance.
void detail::reportClearance(const Problem& problem, const Scene& scene, PlanResult& result) {
  if (result.status != PlanStatus::Success || !(result.clearance > 0.0)) return;
  const Path internal = toInternalPath(problem, *scene.robot, result.path);
  for (std::size_t k = 0; k < internal.size(); ++k) {
    const double d = scene.backend->distance(internal[k], false).distance;
    if (d >= result.clearance) continue;
    const bool extends = !result.below_clearance.empty() && result.below_clearance.back().last_point + 1 == k;
    if (!extends) result.below_clearance.push_back({k, k, d});
    ClearanceShortfall& run = result.below_clearance.back();
    run.last_point = k;
    run.min_distance = std::min(run.min_distance, d);
  }
}

PlanResult plan(const Problem& problem, const PluginRegistry& registry, const PlanOptions& options) {
  if (problem.goal_pose) return detail::planToPose(problem, registry, options);
  return plan(problem, registry, buildScene(problem, registry), options);
}

PlanResult plan(const Problem& problem, const PluginRegistry& registry, const Scene& scene,
                const PlanOptions& options) {
  if (problem.goal_pose) return detail::planToPose(problem, registry, options);
  PlanResult result;
  result.goal = problem.goal;
  const ResolvedPlugins resolved = resolveStage(problem, registry, options, result);
  sceneStage(problem, scene, result);
  Path seed;
  if (!seedStage(problem, registry, resolved, scene, options, result, seed)) return result;
  const bool within_limits = withinLimits(*scene.robot, seed);
  std::future<double> seed_distance;  // when computed beside the later stages
  // The smooth penalty starts from any guess within the limits, colliding or not.
  if (problem.variational.potential == PotentialKind::Smooth && optimizes(problem) && within_limits) {
    certifySeed(scene, seed, false, options, result, seed_distance);
    detail::smoothStage(problem, registry, resolved, scene, seed, options, result);
  } else if (!certifySeed(scene, seed, within_limits && problem.plugins.shortener != "none", options, result,
                          seed_distance) ||
             !within_limits) {  // the rest needs a certified seed
    result.status = PlanStatus::NoSeed;
    result.message = "seed planner " + problem.plugins.seed + " returned a path that is not certified free";
  } else {
    try {
      improveStage(problem, registry, resolved, scene, options, result, seed);
    } catch (const InputError& error) {  // a limit a stage meets names its key: say where it is set
      if (error.where().find(':') != std::string::npos) throw;
      throw InputError(locate(problem, error.where()), error.where() + ": " + error.message());
    }
  }
  resolveSeedDistance(options, result, seed_distance);
  detail::reportClearance(problem, scene, result);
  detail::trajectoryStage(problem, scene, options, result);
  return result;
}

}  // namespace varplan
