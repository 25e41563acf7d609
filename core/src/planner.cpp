#include "varplan/core/planner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <sstream>

#include "plugin_parameters.h"
#include "varplan/core/errors.h"
#include "varplan/core/path_utils.h"
#include "varplan/core/variational.h"

namespace varplan {
namespace {

double angleScale(const Problem& problem) {
  return problem.angle_unit == AngleUnit::Degrees ? 180.0 / std::numbers::pi : 1.0;
}

std::string locate(const Problem& problem, const std::string& key) {
  if (problem.file.empty()) return key;
  return problem.locator.whereRemembered(key);
}

constexpr double kPlanarD0 = 0.1;     // the paper's d0, in its centimetres
constexpr double kSpatialD0 = 0.001;  // the same 1 mm, in the metres of URDF robots
constexpr int kSmoothRounds = 8;      // continuation: the penalty weight grows 10^7-fold at most

std::string formatDouble(double value) {
  std::ostringstream out;
  out.precision(17);
  out << value;
  return out.str();
}

PathSummary summarise(const Problem& problem, const Scene& scene, const Path& internal, double seconds) {
  PathSummary summary;
  summary.path_length = pathLength(toProblemPath(problem, *scene.robot, internal));
  summary.min_distance = scene.checker->pathDistance(internal).lower_bound;
  summary.points = internal.size();
  summary.time_s = seconds;
  return summary;
}

/** Records a plugin's effective parameters in the problem's units (angles in angle_unit). */
void recordParameters(const Problem& problem, const std::string& prefix, const ParameterSet& set,
                      PlanResult& result) {
  const double to_problem = angleScale(problem);
  for (auto [name, value] : set.values()) {
    if (set.unit(name) == ParameterUnit::Angle) {
      if (auto* number = std::get_if<double>(&value)) *number *= to_problem;
      if (auto* numbers = std::get_if<std::vector<double>>(&value)) {
        for (double& v : *numbers) v *= to_problem;
      }
    }
    result.parameters[prefix + "." + name] = value;
  }
}

void recordCommonParameters(const Problem& problem, const RobotModel& robot, PlanResult& result) {
  const VariationalOptions& v = problem.variational;
  auto& p = result.parameters;
  p["padding"] = problem.padding;
  p["seed_planner.rng_seed"] = static_cast<std::int64_t>(problem.rng_seed);
  p["seed_planner.time_limit"] = problem.time_limit;
  p["variational.formulation"] = v.formulation;
  p["variational.potential"] = v.potential;
  p["variational.c1"] = v.c1;
  p["variational.c2"] = v.c2;
  p["variational.d0"] = v.d0.value_or(robot.isPlanar() ? kPlanarD0 : kSpatialD0);
  p["variational.max_iterations"] = static_cast<std::int64_t>(v.max_iterations);
  p["variational.tolerance"] = v.tolerance;
  p["variational.mesh_points"] = static_cast<std::int64_t>(v.mesh_points);
  p["variational.weights"] =
      v.weights.empty() ? std::vector<double>(static_cast<std::size_t>(robot.dof()), 1.0) : v.weights;
}

void warn(const PlanOptions& options, const std::string& message) {
  if (options.progress) options.progress("warning: " + message);
}

VariationalSettings variationalSettings(const Problem& problem, const RobotModel& robot) {
  const VariationalOptions& v = problem.variational;
  VariationalSettings settings;
  settings.potential = v.potential == "smooth" ? PotentialKind::Smooth : PotentialKind::Paper;
  settings.c1 = v.c1;
  settings.c2 = v.c2;
  settings.d0 = v.d0.value_or(robot.isPlanar() ? kPlanarD0 : kSpatialD0);
  settings.weights = v.weights.empty()
                         ? Eigen::VectorXd::Ones(robot.dof())
                         : Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(v.weights.data(), robot.dof()));
  settings.formulation = v.formulation == "penalty" ? Formulation::Penalty : Formulation::Paper;
  settings.mesh_points = v.mesh_points;
  return settings;
}

/** The problem's iteration limit and tolerance, the caller's cancel token and iterate hook. */
BvpOptions relaxationOptions(const Problem& problem, const PlanOptions& options) {
  BvpOptions bvp;
  bvp.max_iterations = problem.variational.max_iterations;
  bvp.tolerance = problem.variational.tolerance;
  bvp.termination = Termination(0.0, options.cancel);
  if (options.on_iterate) {
    bvp.on_iterate = [&options](int iteration, const Eigen::MatrixXd& Z) {
      Path path;
      for (Eigen::Index k = 0; k < Z.cols(); ++k) path.push_back(Z.col(k).head(Z.rows() / 2));
      options.on_iterate(iteration, path);
    };
  }
  return bvp;
}

/** Relaxes the seed; returns the optimised path if it is certified and the solver moved it. */
void optimiseStage(const Problem& problem, const PluginRegistry& registry, const ResolvedPlugins& resolved,
                   const Scene& scene, const Path& seed_path, const PlanOptions& options,
                   PlanResult& result) {
  std::unique_ptr<BvpSolver> solver = registry.createBvpSolver(problem.plugins.solver);
  const BvpOptions bvp = relaxationOptions(problem, options);
  if (options.progress) options.progress("optimiser: relaxing with " + problem.plugins.solver);
  const auto start = std::chrono::steady_clock::now();
  const OptimizationOutcome outcome =
      optimizePath(*scene.checker, seed_path, variationalSettings(problem, *scene.robot), *solver,
                   resolved.solver_parameters, bvp);
  const double seconds = secondsSince(start);
  OptimizationSummary& optimized = result.optimized;
  optimized.ran = true;
  optimized.iterations = outcome.solver.iterations;
  optimized.converged = outcome.solver.stopped_by == BvpStop::Converged;
  optimized.stopped_by = toString(outcome.solver.stopped_by);
  // Returned only if certified and an improvement: shorter, or safer (the functional may
  // trade length for clearance), never longer and closer to obstacles at once.
  const bool moved = outcome.solver.iterations > 0;
  const bool certified = moved && scene.checker->pathFree(outcome.path);
  bool improved = false;
  if (certified) {
    optimized.path = summarise(problem, scene, outcome.path, seconds);
    improved = optimized.path.path_length < result.seed->path_length ||
               optimized.path.min_distance > result.seed->min_distance;
  }
  if (!improved) {
    optimized.path = *result.seed;  // the seed's own (certified) summary
    optimized.path.time_s = seconds;
  }
  optimized.returned_seed = !improved;
  const Path& chosen = improved ? outcome.path : seed_path;
  result.path = toProblemPath(problem, *scene.robot, chosen);
  result.status = PlanStatus::Success;  // the seed was certified before the optimiser ran
  if (!outcome.solver.message.empty()) result.message = "optimiser: " + outcome.solver.message;
  if (!improved) {
    const char* why = !moved       ? "the optimiser accepted no iterate"
                      : !certified ? "the optimised path failed certification"
                                   : "the optimised path is longer and closer to obstacles than the seed";
    result.message += std::string(result.message.empty() ? "" : "; ") + why + "; the seed is returned";
  }
  if (options.progress) {
    options.progress("optimiser: " + std::to_string(optimized.iterations) + " iterations, stopped by " +
                     optimized.stopped_by + ", length " + formatDouble(optimized.path.path_length));
  }
}

/** The smooth penalty from a guess that may collide: success only if the result is certified. */
void smoothStage(const Problem& problem, const PluginRegistry& registry, const ResolvedPlugins& resolved,
                 const Scene& scene, const Path& guess, const PlanOptions& options, PlanResult& result) {
  std::unique_ptr<BvpSolver> solver = registry.createBvpSolver(problem.plugins.solver);
  const BvpOptions bvp = relaxationOptions(problem, options);
  if (options.progress) options.progress("optimiser: smooth penalty with " + problem.plugins.solver);
  const auto start = std::chrono::steady_clock::now();
  const GuessOutcome outcome =
      optimizeFromGuess(*scene.checker, guess, variationalSettings(problem, *scene.robot), *solver,
                        resolved.solver_parameters, bvp, kSmoothRounds);
  const double seconds = secondsSince(start);
  OptimizationSummary& optimized = result.optimized;
  optimized.ran = true;
  optimized.iterations = outcome.iterations;
  optimized.rounds = outcome.rounds;
  optimized.margin = outcome.margin;
  optimized.converged = outcome.last.solver.stopped_by == BvpStop::Converged;
  optimized.stopped_by = toString(outcome.last.solver.stopped_by);
  optimized.path = summarise(problem, scene, outcome.last.path, seconds);
  const bool seed_free = result.seed->min_distance > 0.0;
  if (!outcome.certified) {
    if (seed_free) {  // a free guess stays a valid answer
      optimized.returned_seed = true;
      result.path = result.seed_path;
      result.status = PlanStatus::Success;
      result.message = "smooth penalty: the optimised path failed certification; the seed is returned";
    } else {
      result.status = PlanStatus::OptimizerFailed;
      result.message = "smooth penalty: after " + std::to_string(outcome.rounds) +
                       " rounds the path still collides (least distance " +
                       formatDouble(optimized.path.min_distance) + ")";
    }
  } else {
    const bool worse = seed_free && optimized.path.path_length >= result.seed->path_length &&
                       optimized.path.min_distance <= result.seed->min_distance;
    optimized.returned_seed = worse;
    result.path = toProblemPath(problem, *scene.robot, worse ? guess : outcome.last.path);
    result.status = PlanStatus::Success;
    if (worse) result.message = "smooth penalty: no shorter or safer than the seed; the seed is returned";
  }
  if (options.progress) {
    options.progress("optimiser: " + std::to_string(outcome.rounds) + " rounds, " +
                     std::to_string(outcome.iterations) + " iterations, " +
                     (outcome.certified ? "certified free" : "still colliding") + ", length " +
                     formatDouble(optimized.path.path_length));
  }
}

}  // namespace

ResolvedPlugins resolvePlugins(const Problem& problem, const PluginRegistry& registry) {
  ResolvedPlugins resolved;
  const PluginInfo& seed =
      registry.info(PluginKind::SeedPlanner, problem.plugins.seed, locate(problem, "plugins.seed"));
  resolved.seed_parameters =
      detail::pluginParameters(problem, seed, "seed_planner", problem.seed_planner_sections);
  if (problem.plugins.solver != "none") {
    const PluginInfo& solver =
        registry.info(PluginKind::BvpSolver, problem.plugins.solver, locate(problem, "plugins.solver"));
    resolved.solver_parameters =
        detail::pluginParameters(problem, solver, "bvp_solver", problem.bvp_solver_sections);
  }
  for (const std::string& section : detail::sectionsWithoutPlugin(
           registry, PluginKind::SeedPlanner, "seed_planner", problem.seed_planner_sections)) {
    resolved.warnings.push_back(section + " configures a seed planner that is not installed; ignored");
  }
  for (const std::string& section : detail::sectionsWithoutPlugin(
           registry, PluginKind::BvpSolver, "bvp_solver", problem.bvp_solver_sections)) {
    resolved.warnings.push_back(section + " configures a BVP solver that is not installed; ignored");
  }
  return resolved;
}

Scene buildScene(const Problem& problem, const PluginRegistry& registry) {
  Scene scene;
  scene.robot_plugin = problem.plugins.robot;
  scene.collision_plugin = problem.plugins.collision;
  scene.robot =
      registry.createRobotModel(problem.plugins.robot, problem.robot, locate(problem, "plugins.robot"));
  CollisionOptions options;
  options.padding = problem.padding;
  scene.backend = registry.createCollisionBackend(problem.plugins.collision, *scene.robot, problem.world,
                                                  options, locate(problem, "plugins.collision"));
  scene.checker = std::make_unique<PathChecker>(*scene.robot, *scene.backend);
  return scene;
}

Configuration toInternal(const Problem& problem, const RobotModel& robot, const std::vector<double>& values,
                         const std::string& key) {
  if (static_cast<int>(values.size()) != robot.dof()) {
    throw InputError(locate(problem, key), key + " has " + std::to_string(values.size()) +
                                               " values but the robot has " + std::to_string(robot.dof()) +
                                               " joints");
  }
  Configuration q(robot.dof());
  for (int j = 0; j < robot.dof(); ++j) {
    if (!std::isfinite(values[j])) throw InputError(locate(problem, key), key + " has a non-finite value");
    q[j] = robot.jointKind(j) == JointKind::Revolute ? values[j] / angleScale(problem) : values[j];
  }
  return q;
}

Path toInternalPath(const Problem& problem, const RobotModel& robot, const Path& path) {
  Path out;
  out.reserve(path.size());
  for (const Configuration& q : path) {
    out.push_back(toInternal(problem, robot, std::vector<double>(q.data(), q.data() + q.size()), "path"));
  }
  return out;
}

std::vector<double> toProblemUnits(const Problem& problem, const RobotModel& robot, const Configuration& q) {
  std::vector<double> out(static_cast<std::size_t>(q.size()));
  for (int j = 0; j < robot.dof(); ++j) {
    out[j] = robot.jointKind(j) == JointKind::Revolute ? q[j] * angleScale(problem) : q[j];
  }
  return out;
}

Path toProblemPath(const Problem& problem, const RobotModel& robot, const Path& path) {
  Path out;
  out.reserve(path.size());
  for (const Configuration& q : path) {
    const std::vector<double> values = toProblemUnits(problem, robot, q);
    out.push_back(Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size())));
  }
  // The contract: the path begins and ends exactly at the values of the problem file.
  if (!out.empty()) {
    out.front() = Eigen::Map<const Eigen::VectorXd>(problem.start.data(),
                                                    static_cast<Eigen::Index>(problem.start.size()));
    out.back() = Eigen::Map<const Eigen::VectorXd>(problem.goal.data(),
                                                   static_cast<Eigen::Index>(problem.goal.size()));
  }
  return out;
}

bool CheckReport::ok() const {
  return start.within_limits && goal.within_limits && start.distance.distance > 0.0 &&
         goal.distance.distance > 0.0;
}

std::string CheckReport::problemDescription(const CollisionBackend& backend) const {
  std::ostringstream out;
  for (const EndpointReport* end : {&start, &goal}) {
    if (!end->within_limits) {
      out << end->name << " is outside the joint limits (joint " << end->violated_joint + 1 << ")";
      return out.str();
    }
    if (end->distance.distance <= 0.0) {
      out << end->name << " is in collision (distance " << end->distance.distance << ", "
          << backend.describe(end->distance) << ")";
      return out.str();
    }
  }
  return {};
}

std::string CheckReport::failedKey() const {
  for (const EndpointReport* end : {&start, &goal}) {
    if (!end->within_limits || end->distance.distance <= 0.0) return end->name;
  }
  return {};
}

CheckReport checkEndpoints(const Problem& problem, const Scene& scene) {
  CheckReport report;
  auto inspect = [&](const std::vector<double>& values, const std::string& name) {
    EndpointReport end;
    end.name = name;
    const Configuration q = toInternal(problem, *scene.robot, values, name);
    for (int j = 0; j < scene.robot->dof() && end.within_limits; ++j) {
      const JointLimit limit = scene.robot->jointLimit(j);
      if (q[j] < limit.lower || q[j] > limit.upper) {
        end.within_limits = false;
        end.violated_joint = j;
      }
    }
    end.distance = scene.backend->distance(q);
    return end;
  };
  report.start = inspect(problem.start, "start");
  report.goal = inspect(problem.goal, "goal");
  return report;
}

std::string toString(PlanStatus status) {
  switch (status) {
    case PlanStatus::Success: return "success";
    case PlanStatus::NoSeed: return "no_seed";
    case PlanStatus::OptimizerFailed: return "optimizer_failed";
    case PlanStatus::InvalidInput: return "invalid_input";
    case PlanStatus::InternalError: return "internal_error";
  }
  return "internal_error";
}

int exitCode(PlanStatus status) {
  switch (status) {
    case PlanStatus::Success: return 0;
    case PlanStatus::NoSeed:
    case PlanStatus::OptimizerFailed: return 1;
    case PlanStatus::InvalidInput: return 2;
    case PlanStatus::InternalError: return 3;
  }
  return 3;
}

PlanResult plan(const Problem& problem, const PluginRegistry& registry, const PlanOptions& options) {
  PlanResult result;
  result.plugins = problem.plugins;

  const ResolvedPlugins resolved = resolvePlugins(problem, registry);
  recordParameters(problem, "seed_planner." + problem.plugins.seed, resolved.seed_parameters, result);
  const bool optimise = problem.plugins.solver != "none";
  if (optimise) {
    recordParameters(problem, "bvp_solver." + problem.plugins.solver, resolved.solver_parameters, result);
  }
  for (const std::string& warning : resolved.warnings) warn(options, warning);

  Scene scene = buildScene(problem, registry);
  result.dof = scene.robot->dof();
  if (!problem.variational.weights.empty() &&
      static_cast<int>(problem.variational.weights.size()) != result.dof) {
    throw InputError(locate(problem, "variational.weights"),
                     "variational.weights has " + std::to_string(problem.variational.weights.size()) +
                         " entries but the robot has " + std::to_string(result.dof) + " joints");
  }
  recordCommonParameters(problem, *scene.robot, result);
  const CheckReport check = checkEndpoints(problem, scene);
  if (!check.ok()) {
    const std::string key =
        check.start.within_limits && check.start.distance.distance > 0.0 ? "goal" : "start";
    throw InputError(locate(problem, key), check.problemDescription(*scene.backend));
  }

  std::unique_ptr<SeedPlanner> seed_planner = registry.createSeedPlanner(problem.plugins.seed);
  SeedPlannerRequest request{*scene.checker,
                             toInternal(problem, *scene.robot, problem.start, "start"),
                             toInternal(problem, *scene.robot, problem.goal, "goal"),
                             resolved.seed_parameters,
                             problem.rng_seed,
                             Termination(problem.time_limit, options.cancel)};
  const bool smooth = problem.variational.potential == "smooth";
  request.accept_colliding_guess = smooth && optimise;
  const auto seed_start = std::chrono::steady_clock::now();
  if (options.progress) options.progress("seed: running " + problem.plugins.seed);
  SeedResult seed = seed_planner->plan(request);
  const double seed_seconds = secondsSince(seed_start);
  result.seed_status = toString(seed.status);
  result.seed_milestones = seed.milestones;
  result.seed_time_s = seed_seconds;
  if (seed.status != SeedStatus::Found) {
    result.status = PlanStatus::NoSeed;
    result.message = "seed planner " + problem.plugins.seed + " found no path (" + toString(seed.status) +
                     (seed.message.empty() ? "" : ": " + seed.message) + ")";
    return result;
  }
  result.seed = summarise(problem, scene, seed.path, seed_seconds);
  result.seed_path = toProblemPath(problem, *scene.robot, seed.path);
  const bool within_limits =
      std::all_of(seed.path.begin(), seed.path.end(),
                  [&scene](const Configuration& q) { return scene.robot->withinLimits(q); });
  if (smooth && optimise && within_limits) {
    if (options.progress) {
      options.progress("seed: " + std::to_string(seed.path.size()) + " points, length " +
                       formatDouble(result.seed->path_length) + ", least distance " +
                       formatDouble(result.seed->min_distance));
    }
    smoothStage(problem, registry, resolved, scene, seed.path, options, result);
    return result;
  }
  if (!(result.seed->min_distance > 0.0) || !within_limits) {
    result.status = PlanStatus::NoSeed;
    result.message = "seed planner " + problem.plugins.seed + " returned a path that is not certified free";
    return result;
  }
  if (options.progress) {
    options.progress("seed: " + std::to_string(seed.path.size()) + " points, length " +
                     formatDouble(result.seed->path_length));
  }

  if (optimise) {
    optimiseStage(problem, registry, resolved, scene, seed.path, options, result);
    return result;
  }
  if (options.progress)
    options.progress("optimiser: none selected (plugins.solver: none); returning the seed");
  result.optimized.ran = false;
  result.optimized.stopped_by = "not_run";
  result.path = result.seed_path;
  result.status = PlanStatus::Success;
  return result;
}

}  // namespace varplan
