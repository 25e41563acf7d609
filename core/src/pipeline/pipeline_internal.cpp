#include "pipeline_internal.h"

#include <numbers>
#include <sstream>

#include "varplan/plugin/path_utils.h"

namespace varplan::detail {

double angleScale(const Problem& problem) {
  return problem.angle_unit == AngleUnit::Degrees ? 180.0 / std::numbers::pi : 1.0;
}

std::string locate(const Problem& problem, const std::string& key) {
  if (problem.file.empty()) return key;
  return problem.where(key);
}

std::string formatDouble(double value) {
  std::ostringstream out;
  out.precision(17);
  out << value;
  return out.str();
}

PathSummary summariseShape(const Problem& problem, const Scene& scene, const Path& internal, double seconds) {
  PathSummary summary;
  summary.path_length = pathLength(toProblemPath(problem, *scene.robot, internal));
  summary.points = internal.size();
  summary.time_s = seconds;
  return summary;
}

PathSummary summarise(const Problem& problem, const Scene& scene, const Path& internal, double seconds) {
  PathSummary summary = summariseShape(problem, scene, internal, seconds);
  summary.min_distance = scene.checker->pathDistance(internal).lower_bound;
  return summary;
}

double defaultD0(const RobotModel& robot) {
  constexpr double kPlanarD0 = 0.1;     // the paper's d0, in its centimetres
  constexpr double kSpatialD0 = 0.001;  // the same 1 mm, in the metres of URDF robots
  return robot.isPlanar() ? kPlanarD0 : kSpatialD0;
}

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

void recordCommonParameters(const Problem& problem, const RobotModel& robot, const Configuration& start,
                            const Configuration& goal, PlanResult& result) {
  const VariationalOptions& v = problem.variational;
  const PotentialConstants constants = potentialConstants(problem, robot, start, goal);
  auto& p = result.parameters;
  p["pipeline"] = toString(problem.pipeline);
  p["padding"] = problem.padding;
  p["clearance"] = effectiveClearance(problem, robot);
  p["seed_planner.rng_seed"] = static_cast<std::int64_t>(problem.rng_seed);
  p["seed_planner.time_limit"] = problem.time_limit;
  p["variational.formulation"] = toString(v.formulation);
  p["variational.potential"] = toString(v.potential);
  p["variational.hessian"] = toString(v.hessian);
  p["variational.c1"] = constants.c1;
  p["variational.c2"] = constants.c2;
  p["variational.d0"] = constants.d0;
  p["variational.max_iterations"] = static_cast<std::int64_t>(v.max_iterations);
  p["variational.tolerance"] = v.tolerance;
  // Derived from the path the relaxation starts from, so optimizeStage records it again.
  p["variational.mesh_points"] = static_cast<std::int64_t>(v.mesh_points.value_or(0));
  p["variational.weights"] =
      v.weights.empty() ? std::vector<double>(static_cast<std::size_t>(robot.dof()), 1.0) : v.weights;
}

}  // namespace varplan::detail
