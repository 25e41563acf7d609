// The optimisation stages of the pipeline: the relaxation from a certified seed, and the
// smooth penalty from a guess that may collide.
#include <algorithm>
#include <chrono>
#include <cstdio>

#include "pipeline_internal.h"
#include "varplan/pipeline/variational.h"

namespace varplan::detail {
namespace {

constexpr int kSmoothRounds = 8;  // continuation: the penalty weight grows 10^7-fold at most

/** The relaxation's settings for a path: the problem's, with what it leaves unset derived
 *  (potentialConstants, meshPointsFor), recorded in the result's parameters. */
VariationalSettings variationalSettings(const Problem& problem, const RobotModel& robot, const Path& path,
                                        PlanResult& result) {
  const VariationalOptions& v = problem.variational;
  const PotentialConstants constants = potentialConstants(problem, robot, path.front(), path.back());
  VariationalSettings settings;
  settings.potential = v.potential;
  settings.c1 = constants.c1;
  settings.c2 = constants.c2;
  settings.d0 = constants.d0;
  settings.weights = jointWeights(problem, robot);
  settings.formulation = v.formulation;
  settings.hessian = v.hessian;
  settings.mesh_points = meshPointsFor(problem, robot, path);
  settings.clearance = effectiveClearance(problem, robot);
  result.parameters["variational.mesh_points"] = static_cast<std::int64_t>(settings.mesh_points);
  return settings;
}

/** The problem's iteration limit and tolerance, the caller's cancel token and iterate hook. */
BvpOptions relaxationOptions(const Problem& problem, const PlanOptions& options) {
  BvpOptions bvp;
  bvp.max_iterations = problem.variational.max_iterations;
  bvp.tolerance = problem.variational.tolerance;
  bvp.termination = Termination(0.0, options.cancel);
  if (options.on_iterate || options.status) {
    bvp.on_iterate = [&options](int iteration, const Eigen::MatrixXd& Z) {
      if (options.status) options.status("optimiser: iteration " + std::to_string(iteration));
      if (!options.on_iterate) return;
      Path path;
      for (Eigen::Index k = 0; k < Z.cols(); ++k) path.push_back(Z.col(k).head(Z.rows() / 2));
      options.on_iterate(iteration, path);
    };
  }
  return bvp;
}

void report(const PlanOptions& options, const std::string& message) {
  if (options.progress) options.progress(message);
}

/** Why the seed is returned instead of the optimiser's path. */
const char* whySeedReturned(bool moved, bool certified) {
  if (!moved) return "the optimiser accepted no iterate";
  if (!certified) return "the optimised path failed certification";
  return "the optimised path is longer and closer to obstacles than the seed";
}

/** Why the relaxation stopped, in words. */
const char* plainStop(BvpStop stop) {
  switch (stop) {
    case BvpStop::Converged: return "converged";
    case BvpStop::MaxIterations: return "the iteration limit";
    case BvpStop::TimeLimit: return "the time limit";
    case BvpStop::NoProgress: return "no further improvement";
    case BvpStop::Cancelled: return "cancelled";
    case BvpStop::NumericalFailure: return "the solver could take no further step";
  }
  return "unknown";
}

/** A length for a sentence: four significant digits. */
std::string lengthText(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", value);
  return text;
}

/** What the stages did to the path, in words: "optimised: 939 -> 402 -> 271 deg in 42
 *  iterations; stopped: no further improvement" (seed, shortened, returned lengths). */
std::string plainOutcome(const Problem& problem, const PlanResult& result, BvpStop stop) {
  std::string lengths = lengthText(result.seed->path_length);
  if (result.shortened) lengths += " -> " + lengthText(result.shortened->path_length);
  const std::string unit = problem.angle_unit == AngleUnit::Degrees ? " deg" : " rad";
  const int n = result.optimized.iterations;
  const std::string iterations = std::to_string(n) + (n == 1 ? " iteration" : " iterations");
  if (result.optimized.returned_seed) {
    return "kept the " + std::string(result.shortened ? "shortened " : "") + "seed: " + lengths + unit +
           "; " + iterations + ", stopped: " + plainStop(stop);
  }
  return "optimised: " + lengths + " -> " + lengthText(result.optimized.path.path_length) + unit + " in " +
         iterations + "; stopped: " + plainStop(stop);
}

}  // namespace

void optimizeStage(const Problem& problem, const PluginRegistry& registry, const ResolvedPlugins& resolved,
                   const Scene& scene, const Path& seed_path, const PlanOptions& options,
                   PlanResult& result) {
  std::unique_ptr<BvpSolver> solver = registry.createBvpSolver(problem.plugins.solver);
  report(options, "optimiser: relaxing with " + problem.plugins.solver);
  // What the optimiser starts from: the seed, or its shortened form.
  const PathSummary input = result.shortened ? *result.shortened : *result.seed;
  const auto start = std::chrono::steady_clock::now();
  VariationalSettings settings = variationalSettings(problem, *scene.robot, seed_path, result);
  settings.seed_clearance = input.min_distance;  // certified when it was summarised
  const OptimizationOutcome outcome =
      optimizePath(*scene.checker, seed_path, settings, *solver, resolved.solver_parameters,
                   relaxationOptions(problem, options));
  const double seconds = secondsSince(start);
  OptimizationSummary& optimized = result.optimized;
  optimized.ran = true;
  optimized.iterations = outcome.solver.iterations + outcome.push_out_iterations;
  optimized.converged = outcome.solver.stopped_by == BvpStop::Converged;
  optimized.stopped_by = toString(outcome.solver.stopped_by);
  const bool moved = optimized.iterations > 0;
  // A positive certified least distance and every point within the limits: the path is free.
  if (moved) optimized.path = summarise(problem, scene, outcome.path, seconds);
  const bool certified = moved && optimized.path.min_distance > 0.0 &&
                         std::all_of(outcome.path.begin(), outcome.path.end(),
                                     [&](const Configuration& q) { return scene.robot->withinLimits(q); });
  const bool improved = certified && isImprovement(optimized.path, input);
  if (!improved) {
    optimized.path = input;  // the input's own (certified) summary
    optimized.path.time_s = seconds;
  }
  optimized.returned_seed = !improved;
  result.path = toProblemPath(problem, *scene.robot, improved ? outcome.path : seed_path);
  result.status = PlanStatus::Success;        // the seed was certified before the optimiser ran
  optimized.detail = outcome.solver.message;  // the solver's own words and codes: the JSON keeps them
  result.message = plainOutcome(problem, result, outcome.solver.stopped_by);
  if (!improved) result.message += std::string(" (") + whySeedReturned(moved, certified) + ")";
  report(options, "optimiser: " + std::to_string(optimized.iterations) + " iterations, stopped by " +
                      optimized.stopped_by + ", length " + formatDouble(optimized.path.path_length));
}

void smoothStage(const Problem& problem, const PluginRegistry& registry, const ResolvedPlugins& resolved,
                 const Scene& scene, const Path& guess, const PlanOptions& options, PlanResult& result) {
  std::unique_ptr<BvpSolver> solver = registry.createBvpSolver(problem.plugins.solver);
  report(options, "optimiser: smooth penalty with " + problem.plugins.solver);
  const auto start = std::chrono::steady_clock::now();
  const GuessOutcome outcome = optimizeFromGuess(
      *scene.checker, guess, variationalSettings(problem, *scene.robot, guess, result), *solver,
      resolved.solver_parameters, relaxationOptions(problem, options), kSmoothRounds);
  OptimizationSummary& optimized = result.optimized;
  optimized.ran = true;
  optimized.iterations = outcome.iterations;
  optimized.rounds = outcome.rounds;
  optimized.margin = outcome.margin;
  optimized.converged = outcome.last.solver.stopped_by == BvpStop::Converged;
  optimized.stopped_by = toString(outcome.last.solver.stopped_by);
  optimized.path = summarise(problem, scene, outcome.last.path, secondsSince(start));
  const bool seed_free = result.seed->min_distance > 0.0;
  result.status = PlanStatus::Success;
  if (!outcome.certified && !seed_free) {
    result.status = PlanStatus::OptimizerFailed;
    result.message = "smooth penalty: after " + std::to_string(outcome.rounds) +
                     " rounds the path still collides (least distance " +
                     formatDouble(optimized.path.min_distance) + ")";
  } else if (!outcome.certified) {  // a free guess stays a valid answer
    optimized.returned_seed = true;
    result.path = result.seed_path;
    result.message = "smooth penalty: the optimised path failed certification; the seed is returned";
  } else {
    optimized.returned_seed = seed_free && !isImprovement(optimized.path, *result.seed);
    result.path = toProblemPath(problem, *scene.robot, optimized.returned_seed ? guess : outcome.last.path);
    if (optimized.returned_seed)
      result.message = "smooth penalty: no shorter or safer than the seed; the seed is returned";
  }
  report(options, "optimiser: " + std::to_string(outcome.rounds) + " rounds, " +
                      std::to_string(outcome.iterations) + " iterations, " +
                      (outcome.certified ? "certified free" : "still colliding") + ", length " +
                      formatDouble(optimized.path.path_length));
}

}  // namespace varplan::detail
