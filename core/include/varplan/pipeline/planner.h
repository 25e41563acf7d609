#pragma once
/** \file
 * \brief The planning pipeline: plugins loaded by name, seed, optimisation, certification.
 */
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "varplan/pipeline/problem.h"
#include "varplan/plugin/path_checker.h"
#include "varplan/plugin/plugin_registry.h"
#include "varplan/plugin/termination.h"

namespace varplan {

/** \brief The robot, its collision backend and checker, built from a problem's plugins.
 *  Members are declared so that the backend dies before the robot it references. */
struct Scene {
  std::unique_ptr<RobotModel> robot;
  std::unique_ptr<CollisionBackend> backend;
  std::unique_ptr<PathChecker> checker;
  std::string robot_plugin;
  std::string collision_plugin;
};

/** \brief The selected seed planner's and solver's validated parameters. */
struct ResolvedPlugins {
  ParameterSet seed_parameters;
  ParameterSet collision_parameters;
  ParameterSet solver_parameters;     ///< empty when plugins.solver is "none"
  ParameterSet shortener_parameters;  ///< empty when plugins.shortener is "none"
  std::vector<std::string> warnings;  ///< sections of plugins that are not installed
};
/** \brief The problem's plugins with the robot model and collision backend it leaves unnamed
 *  filled in: the robot-model plugin that reads the robot file, and that plugin's default
 *  collision backend. */
PluginSelection selectPlugins(const Problem& problem, const PluginRegistry& registry);

/** \brief Checks that the selected seed planner and solver exist and that their problem-file
 *  sections are valid; throws InputError naming the plugin or the key otherwise. */
ResolvedPlugins resolvePlugins(const Problem& problem, const PluginRegistry& registry);

/** \brief Instantiates the robot model and collision backend the problem selects. */
Scene buildScene(const Problem& problem, const PluginRegistry& registry);

/** \brief Problem start/goal values converted to internal units (radians, metres);
 *  throws InputError for a wrong count or a non-finite value. */
Configuration toInternal(const Problem& problem, const RobotModel& robot, const std::vector<double>& values,
                         const std::string& key);
/** \brief A path in the problem's units to internal units (toInternal point by point). */
Path toInternalPath(const Problem& problem, const RobotModel& robot, const Path& path);
/** \brief Internal configuration to the problem's angle unit. */
std::vector<double> toProblemUnits(const Problem& problem, const RobotModel& robot, const Configuration& q);

/** \brief A path in internal units to the problem's units, its first and last points
 *  copied verbatim from the problem's start and goal (the contract). */
Path toProblemPath(const Problem& problem, const RobotModel& robot, const Path& path);

/** \brief Clearance and validity of one end configuration. */
struct EndpointReport {
  std::string name;  ///< "start" or "goal"
  bool within_limits = true;
  int violated_joint = -1;
  DistanceResult distance;
};
/** \brief Why check() failed, or nothing. */
struct CheckReport {
  EndpointReport start;
  EndpointReport goal;
  bool ok() const;
  /** \brief What is wrong, naming the bodies in collision; empty when ok(). */
  std::string problemDescription(const CollisionBackend& backend) const;
  std::string failedKey() const;  ///< "start" or "goal" (the first that fails), empty when ok()
};
/** \brief Builds the scene and checks that start and goal are within limits and free. */
CheckReport checkEndpoints(const Problem& problem, const Scene& scene);

/** NoGoal: a goal_pose that no collision-free configuration within the joint limits reaches. */
enum class PlanStatus { Success, NoSeed, NoGoal, OptimizerFailed, InvalidInput, InternalError };
/** \brief The contract's status string ("success", "no_seed", ...). */
std::string toString(PlanStatus status);
/** \brief The contract's exit code for a status (0, 1, 2, 3). */
int exitCode(PlanStatus status);

/** \brief Length and certified clearance of one path (length in the problem's units). */
struct PathSummary {
  double path_length = 0.0;
  double min_distance = 0.0;
  std::size_t points = 0;
  double time_s = 0.0;
};

/** \brief The one rule by which a later stage's path replaces an earlier one: shorter, or
 *  safer (the functional may trade length for clearance); never longer and closer at once. */
bool isImprovement(const PathSummary& candidate, const PathSummary& reference);

struct OptimizationSummary {
  PathSummary path;
  int iterations = 0;
  bool converged = false;
  std::string stopped_by;
  bool ran = false;            ///< false when plugins.solver is "none"
  bool returned_seed = false;  ///< the optimiser accepted no iterate, so the seed is returned
  int rounds = 0;              ///< continuation rounds of the smooth penalty (0: paper potential)
  double margin = 0.0;         ///< the smooth penalty's margin (world units)
  std::string detail;          ///< the solver's own message (codes such as KINSOL's), if any
};

/** \brief A run of consecutive points of the returned path closer than the clearance. */
struct ClearanceShortfall {
  std::size_t first_point = 0;
  std::size_t last_point = 0;
  double min_distance = 0.0;  ///< the least point distance in the run (world units)
};

/** \brief The timed path of `--trajectory` (problem units: angle_unit, metres, seconds). */
struct TrajectoryReport {
  std::vector<double> times;
  Path positions, velocities, accelerations;
  double duration = 0.0;
  double per_segment_duration = 0.0;  ///< rest-to-rest along each path segment: the baseline
  double max_deviation = 0.0;         ///< the corner blends' bound that certified (angle_unit)
  double min_distance = 0.0;          ///< certified clearance of the positions as a path
  double time_s = 0.0;
};

/** \brief How a goal_pose was turned into a goal configuration. */
struct GoalPoseReport {
  struct Candidate {
    std::vector<double> goal;  ///< problem units
    double position_error = 0.0, orientation_error = 0.0;
    std::string status;        ///< the plan's status to this goal; "not_planned" past the time limit
    double path_length = 0.0;  ///< of the returned path, when status is success
    double time_s = 0.0;
  };
  std::vector<Candidate> candidates;  ///< distinct collision-free solutions, nearest the start first
  int chosen = -1;                    ///< index of the goal of the returned path
  int attempts = 0;                   ///< inverse-kinematics starts made
  int reached = 0;                    ///< starts that reached the pose within tolerance
  int colliding = 0;                  ///< of those, how many were in collision
  bool cut_short = false;             ///< goal_pose.time_limit passed before every candidate was planned
  double search_time_s = 0.0;         ///< inverse kinematics alone
  double position_error = 0.0;        ///< of the returned path's end (m)
  double orientation_error = 0.0;     ///< (rad)
  /** goal_pose.slide: the path was ended from this point straight to another configuration
   *  that reaches the pose (-1: it was not), shortening it by slide_gain (angle_unit). */
  int slide_from_point = -1;
  double slide_gain = 0.0;
};

struct PlanResult {
  PlanStatus status = PlanStatus::InternalError;
  std::string message;
  int dof = 0;
  PluginSelection plugins;  ///< effective names
  std::string seed_status;
  std::size_t seed_milestones = 0;  ///< milestones (or samples) the seed planner generated
  double seed_time_s = 0.0;         ///< seconds the seed planner ran, found or not
  std::optional<PathSummary> seed;
  std::optional<PathSummary> shortened;  ///< the shortener's output; empty when none ran
  std::string shortener_message;         ///< why the shortener's path was refused, if it was
  OptimizationSummary optimized;
  Path seed_path;                                    ///< problem units; first/last exactly start/goal
  Path path;                                         ///< the returned path, problem units
  std::map<std::string, ParameterValue> parameters;  ///< every effective parameter
  double clearance = 0.0;                            ///< the clearance the path was to keep
  std::vector<ClearanceShortfall> below_clearance;   ///< where the returned path could not
  std::optional<TrajectoryReport> trajectory;        ///< with PlanOptions::trajectory
  std::optional<GoalPoseReport> goal_pose;           ///< when the problem gives a goal_pose
  std::vector<double> goal;                          ///< the goal planned to, problem units
  std::vector<std::string> joint_names;              ///< the robot's joints, in path order
};

struct PlanOptions {
  const CancelToken* cancel = nullptr;
  /** Called with each accepted relaxation iterate (iteration, path in internal units). */
  std::function<void(int, const Path&)> on_iterate;
  std::function<void(const std::string&)> progress;  ///< progress messages (the CLI prints them)
  /** A transient status ("optimiser: iteration 12", "seed: 40000 milestones"), each replacing
   *  the last (the CLI's progress line on a terminal); multi-start calls it from its threads. */
  std::function<void(const std::string&)> status;
  bool trajectory = false;  ///< time the returned path (result.trajectory; `varplan plan --trajectory`)
};

/** \brief Runs the whole pipeline. Throws InputError for invalid input (including a start
 *  or goal in collision); every other outcome is a status in the result. */
PlanResult plan(const Problem& problem, const PluginRegistry& registry, const PlanOptions& options = {});
/** \brief plan() with the scene already built (buildScene(problem, registry)), so that many
 *  queries on one robot and world load them once: only start and goal may differ from the
 *  problem the scene was built for. A goal_pose problem builds its own scenes. */
PlanResult plan(const Problem& problem, const PluginRegistry& registry, const Scene& scene,
                const PlanOptions& options = {});

}  // namespace varplan
