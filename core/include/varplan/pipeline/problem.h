#pragma once
/** \file
 * \brief A planning problem, as the problem file of the contract describes it.
 */
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "varplan/pipeline/method.h"
#include "varplan/plugin/geometry.h"
#include "varplan/plugin/robot_model.h"
#include "varplan/plugin/types.h"

namespace YAML {
class Node;
}

namespace varplan {

inline constexpr int kFormatVersion = 1;

/** \name Limits on sizes a problem controls (docs/problem-format.md, "Limits"): beyond them the
 *  loader refuses the value, exit 2, naming the key and the limit. */
///@{
inline constexpr int kMaxMeshPoints = 2000;          ///< variational.mesh_points
inline constexpr int kMaxIterationsLimit = 1000000;  ///< variational.max_iterations
inline constexpr int kMaxMultiStartSeeds = 1000;     ///< multi_start.seeds
inline constexpr int kMaxMultiStartThreads = 256;    ///< multi_start.threads
inline constexpr int kMaxGoalPoseSolutions = 100;    ///< goal_pose.solutions
inline constexpr int kMaxGoalPoseAttempts = 100000;  ///< goal_pose.attempts
///@}

/** \brief Plugin names by kind; an empty robot or collision name means "chosen from the robot file". */
struct PluginSelection {
  std::string robot;
  std::string collision;
  std::string seed = "ompl";           ///< the default pipeline's (OMPL RRTConnect); paper: "sbl"
  std::string solver = "kinsol";       ///< "none": return the seed, optimise nothing
  std::string shortener = "shortcut";  ///< between seed and solver; "none": no shortening (paper)
};

/** \brief Parameters of the variational optimisation (contract section `variational`). */
struct VariationalOptions {
  /** Unset: derived from the clearance in the default pipeline (potentialConstants()), the
   *  paper's 1e30 in the paper pipeline. */
  std::optional<double> c1;
  double c2 = 1.0;  ///< paper value
  /** Unset: the clearance in the default pipeline; the paper's 0.1 (cm) for planar robots and
   *  0.001 (m) for URDF robots in the paper pipeline. */
  std::optional<double> d0;
  int max_iterations = 100;
  double tolerance = 1.0e-6;
  std::vector<double> weights;  ///< diagonal of W; empty: identity
  /** 0: keep the seed's milestones; unset: derived from the path and the clearance in the
   *  default pipeline (meshPointsFor()), 0 in the paper pipeline. */
  std::optional<int> mesh_points;
  /** penalty (W q'' = +dP/dq) is the default: measured shorter or as short with more clearance
   *  than paper on the bundled cases (docs/variational.md). */
  Formulation formulation = Formulation::Penalty;
  PotentialKind potential = PotentialKind::Paper;
  /** gauss_newton in the default pipeline (measured faster and shorter, docs/variational.md);
   *  finite_differences, the full Jacobian, in the paper pipeline. */
  HessianKind hessian = HessianKind::GaussNewton;
};

struct MultiStartOptions {
  int seeds = 1;
  int threads = 0;
  double time_budget = 0.0;
  /** When optimising, one more run starts from this seed planner's guess with the smooth
   *  penalty (one more topology at little cost); "none": no such run. */
  std::string guess_planner = "straight_line";
};

/** \brief A pose one link must reach instead of a goal configuration (`goal_pose`). */
struct PoseGoal {
  std::string link;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();               ///< world frame, metres
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  ///< normalised
  double position_tolerance = 1.0e-3;                               ///< m
  double orientation_tolerance = 0.01;                              ///< rad
  /** Distinct collision-free inverse-kinematics solutions planned to; the shortest path wins. */
  int solutions = 4;
  int attempts = 200;  ///< inverse-kinematics starts (the start configuration, then random ones)
  /** Seconds for the whole search (inverse kinematics and the plans); once it passes, no
   *  further solution is planned to and the result says so. */
  double time_limit = 60.0;
  /** Let the path's end move along the configurations that reach the pose where that shortens
   *  the path (a free end; docs/motion.md). */
  bool slide = true;
};

/** \brief How `varplan plan --trajectory` times the path (`trajectory` section). */
struct TrajectoryOptions {
  std::vector<double> max_velocity;      ///< angle_unit/s; one value for all; empty: the robot's
  std::vector<double> max_acceleration;  ///< angle_unit/s^2; one value for all; empty: derived
  double sample_period = 0.01;           ///< s
  /** Joint-space distance (angle_unit) a corner's blend may keep from the corner; unset:
   *  0.05 rad. Halved until the timed path certifies (0: stop at every corner). */
  std::optional<double> max_deviation;
};

/** \brief One key of a plugin's problem-file section, kept as YAML text until the plugin is
 *  selected and the key's declared type and range are known. */
struct RawParameter {
  std::string yaml;       ///< the value, as YAML text
  std::string where;      ///< where the value was read: "file:line:column" or the --set argument
  std::string key_where;  ///< where the key was read (for unknown keys)
};
/** \brief A plugin's problem-file section (`seed_planner.<name>`, `bvp_solver.<name>`), by key. */
using PluginSection = std::map<std::string, RawParameter>;

/** \brief Everything a problem file says, loaded and checked, with defaults applied. */
struct Problem {
  std::filesystem::path file;    ///< empty for problems built in code
  std::filesystem::path folder;  ///< relative file names in the problem resolve against it
  int format_version = kFormatVersion;
  RobotSource robot;
  std::filesystem::path world_file;
  World world;
  AngleUnit angle_unit = AngleUnit::Degrees;
  std::vector<double> start;  ///< verbatim, in angle_unit (metres for prismatic joints)
  std::vector<double> goal;   ///< empty when goal_pose is given
  std::optional<PoseGoal> goal_pose;
  double padding = 0.0;
  PipelinePreset pipeline = PipelinePreset::Default;
  /** World units; the distance the path should keep wherever free space allows (a target,
   *  never a reason to fail). Unset: defaultClearance() (0 in the paper pipeline). */
  std::optional<double> clearance;
  PluginSelection plugins;
  std::uint64_t rng_seed = 1;
  double time_limit = 30.0;  ///< seconds, for seed planners
  /** Plugin sections (seed_planner.<name>, bvp_solver.<name>, ...), validated when selected. */
  std::map<std::string, PluginSection> seed_planner_sections;
  std::map<std::string, PluginSection> bvp_solver_sections;
  std::map<std::string, PluginSection> path_shortener_sections;
  std::map<std::string, PluginSection> collision_backend_sections;
  VariationalOptions variational;
  MultiStartOptions multi_start;
  TrajectoryOptions trajectory;
  /** Where top-level and plugin keys were read ("file:line:column" or a --set argument),
   *  for errors found after loading. */
  std::map<std::string, std::string> key_locations;

  /** \brief Where a key was read; the problem file alone if it was not recorded. */
  std::string where(const std::string& dotted_path) const;
};

/** \brief Reads a problem file and the files it names, applying `--set` overrides
 *  ("section.key=value", value a YAML flow value). Throws InputError naming file,
 *  line and key (or the --set argument) for anything invalid or unknown. */
Problem loadProblem(const std::filesystem::path& file, const std::vector<std::string>& overrides = {});

/** \brief A problem given as YAML text (a problem built in code, the Python `varplan.Problem`):
 *  as loadProblem(), relative paths taken from `folder`, errors naming `name` and the line.
 *  The result's `file` is empty. */
Problem loadProblemText(const std::string& text, const std::filesystem::path& folder, const std::string& name,
                        const std::vector<std::string>& overrides = {});

/** \brief Reads a planar or spatial world file (chosen by its keys). */
World loadWorld(const std::filesystem::path& file);
/** \brief A world document already parsed (the problem's `world` given as a map); mesh files
 *  relative to `folder`, errors naming `name`. */
World worldFromYaml(const YAML::Node& root, const std::filesystem::path& folder, const std::string& name);

/** \brief The robot-model plugin a robot file needs: "urdf" for .urdf/.xml, else "planar_chain". */
std::string defaultRobotPlugin(const std::filesystem::path& robot_file);

}  // namespace varplan
