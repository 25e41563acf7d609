#pragma once
/** \file
 * \brief A planning problem, as the problem file of the contract describes it.
 */
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "varplan/core/geometry.h"
#include "varplan/core/plugin_registry.h"
#include "varplan/core/types.h"

namespace varplan {

inline constexpr int kFormatVersion = 1;

/** \brief Plugin names by kind; an empty robot or collision name means "chosen from the robot file". */
struct PluginSelection {
  std::string robot;
  std::string collision;
  std::string seed = "sbl";
  std::string solver = "kinsol";  ///< "none": return the seed, optimise nothing
};

/** \brief Parameters of the variational optimisation (contract section `variational`). */
struct VariationalOptions {
  double c1 = 1.0e30;        ///< paper value (Section 3)
  double c2 = 1.0;           ///< paper value
  std::optional<double> d0;  ///< unset: 0.1 for planar robots (paper, cm), 0.001 for URDF (m)
  int max_iterations = 100;
  double tolerance = 1.0e-6;
  std::vector<double> weights;  ///< diagonal of W; empty: identity
  int mesh_points = 0;          ///< 0: keep the seed's milestones
  /** penalty (W q'' = +dP/dq) is the default: measured shorter or as short with more clearance
   *  than paper on the bundled cases (docs/variational.md). */
  std::string formulation = "penalty";
  std::string potential = "paper";
};

struct MultiStartOptions {
  int seeds = 1;
  int threads = 0;
  double time_budget = 0.0;
};

/** \brief Names where a value came from: "file:line:column" or the --set argument. */
class SourceLocator {
 public:
  SourceLocator() = default;
  explicit SourceLocator(std::string file) : file_(std::move(file)) {}

  void addOverride(const std::string& dotted_path, const std::string& argument);
  /** \brief Location of the node at dotted_path (an override if it or a parent was set). */
  std::string where(const std::string& dotted_path, const YAML::Node& node) const;
  const std::string& file() const { return file_; }
  /** \brief Remembers where a key was read, for errors raised after loading. */
  void remember(const std::string& dotted_path, const YAML::Node& node);
  /** \brief Where a remembered key was read (the file alone if it was not). */
  std::string whereRemembered(const std::string& dotted_path) const;

 private:
  std::string file_;
  std::map<std::string, std::string> overrides_;
  std::map<std::string, std::string> remembered_;
};

/** \brief Everything a problem file says, loaded and checked, with defaults applied. */
struct Problem {
  std::filesystem::path file;  ///< empty for problems built in code
  int format_version = kFormatVersion;
  RobotSource robot;
  std::filesystem::path world_file;
  World world;
  AngleUnit angle_unit = AngleUnit::Degrees;
  std::vector<double> start;  ///< verbatim, in angle_unit (metres for prismatic joints)
  std::vector<double> goal;
  double padding = 0.0;
  PluginSelection plugins;
  std::uint64_t rng_seed = 1;
  double time_limit = 30.0;  ///< seconds, for seed planners
  /** Plugin sections (seed_planner.<name>, bvp_solver.<name>), validated when selected. */
  std::map<std::string, YAML::Node> seed_planner_sections;
  std::map<std::string, YAML::Node> bvp_solver_sections;
  VariationalOptions variational;
  MultiStartOptions multi_start;
  SourceLocator locator;
};

/** \brief Reads a problem file and the files it names, applying `--set` overrides
 *  ("section.key=value", value a YAML flow value). Throws InputError naming file,
 *  line and key (or the --set argument) for anything invalid or unknown. */
Problem loadProblem(const std::filesystem::path& file, const std::vector<std::string>& overrides = {});

/** \brief Reads a planar or spatial world file (chosen by its keys). */
World loadWorld(const std::filesystem::path& file);

/** \brief Parses "a.b.c=value" into the path and a YAML value; throws InputError naming it. */
std::pair<std::string, YAML::Node> parseOverride(const std::string& argument);

/** \brief The robot-model plugin a robot file needs: "urdf" for .urdf/.xml, else "planar_chain". */
std::string defaultRobotPlugin(const std::filesystem::path& robot_file);

}  // namespace varplan
