#include "varplan/result_json.h"

#include <cmath>
#include <optional>

#include "varplan/kit/loading/input_file.h"
#include "varplan/plugin/errors.h"

namespace varplan::cli {
namespace {

nlohmann::json number(double value) {
  // JSON has no infinity: a path with nothing to collide with has no finite clearance.
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

nlohmann::json summaryJson(const PathSummary& summary) {
  return {{"path_length", number(summary.path_length)},
          {"min_distance", number(summary.min_distance)},
          {"points", summary.points},
          {"time_s", summary.time_s}};
}

nlohmann::json parameterJson(const ParameterValue& value) {
  return std::visit([](const auto& v) { return nlohmann::json(v); }, value);
}

/** The certified least distance of the returned path: the last stage that produced it. */
std::optional<double> returnedMinDistance(const PlanResult& result) {
  if (result.status != PlanStatus::Success) return std::nullopt;
  if (result.optimized.ran) return result.optimized.path.min_distance;
  if (result.shortened) return result.shortened->min_distance;
  if (result.seed) return result.seed->min_distance;
  return std::nullopt;
}

/** The clearance asked for, the path's least distance, and the runs of points below it. */
nlohmann::json clearanceJson(const PlanResult& result) {
  const std::optional<double> least = returnedMinDistance(result);
  nlohmann::json below = nlohmann::json::array();
  for (const ClearanceShortfall& run : result.below_clearance) {
    below.push_back({{"from_point", run.first_point},
                     {"to_point", run.last_point},
                     {"min_distance", number(run.min_distance)}});
  }
  return {{"target", result.clearance},
          {"min_distance", least ? number(*least) : nlohmann::json(nullptr)},
          {"below", below}};
}

nlohmann::json goalPoseJson(const GoalPoseReport& report) {
  nlohmann::json candidates = nlohmann::json::array();
  for (const GoalPoseReport::Candidate& c : report.candidates) {
    nlohmann::json row{{"goal", c.goal},
                       {"position_error", c.position_error},
                       {"orientation_error", c.orientation_error},
                       {"status", c.status},
                       {"time_s", c.time_s}};
    if (c.status == "success") row["path_length"] = c.path_length;
    candidates.push_back(row);
  }
  return {{"candidates", candidates},
          {"chosen", report.chosen},
          {"attempts", report.attempts},
          {"reached", report.reached},
          {"colliding", report.colliding},
          {"cut_short", report.cut_short},
          {"search_time_s", report.search_time_s},
          {"slide_from_point", report.slide_from_point},
          {"slide_gain", report.slide_gain}};
}

nlohmann::json trajectoryJson(const TrajectoryReport& t) {
  nlohmann::json out;
  out["duration"] = t.duration;
  out["times"] = t.times;
  out["positions"] = pathJson(t.positions);
  out["velocities"] = pathJson(t.velocities);
  out["accelerations"] = pathJson(t.accelerations);
  out["per_segment_duration"] = t.per_segment_duration;
  out["max_deviation"] = t.max_deviation;
  out["min_distance"] = number(t.min_distance);
  out["time_s"] = t.time_s;
  return out;
}

/** goal, goal_pose_error and goal_pose (goal_pose problems), trajectory (--trajectory). */
void addGoalAndTrajectory(const PlanResult& result, nlohmann::json& out) {
  if (result.goal_pose) {
    out["goal_pose"] = goalPoseJson(*result.goal_pose);
    if (result.status == PlanStatus::Success) {  // the returned path's end
      out["goal"] = result.goal;
      out["goal_pose_error"] = {{"position", result.goal_pose->position_error},
                                {"orientation", result.goal_pose->orientation_error}};
    }
  }
  if (result.trajectory) out["trajectory"] = trajectoryJson(*result.trajectory);
}

}  // namespace

nlohmann::json pathJson(const Path& path) {
  nlohmann::json out = nlohmann::json::array();
  for (const Configuration& q : path) out.push_back(std::vector<double>(q.data(), q.data() + q.size()));
  return out;
}

nlohmann::json resultJson(const Problem& problem, const PlanResult& result) {
  nlohmann::json out;
  out["format_version"] = kFormatVersion;
  out["status"] = toString(result.status);
  out["problem"] = problem.file.string();
  out["dof"] = result.dof;
  out["joint_names"] = result.joint_names;
  out["angle_unit"] = problem.angle_unit == AngleUnit::Degrees ? "deg" : "rad";
  out["plugins"] = {{"robot", result.plugins.robot},
                    {"collision", result.plugins.collision},
                    {"seed", result.plugins.seed},
                    {"solver", result.plugins.solver},
                    {"shortener", result.plugins.shortener}};
  if (!result.message.empty()) out["message"] = result.message;
  out["seed_status"] = result.seed_status;
  if (result.seed) {
    out["seed"] = summaryJson(*result.seed);
    out["seed"]["milestones"] = result.seed_milestones;
  } else if (!result.seed_status.empty()) {
    out["seed"] = {{"milestones", result.seed_milestones},
                   {"time_s", result.seed_time_s}};  // no path: effort only
  }
  out["shortened"] = nullptr;  // plugins.shortener: none, or no certified seed to shorten
  if (result.shortened) {
    out["shortened"] = summaryJson(*result.shortened);
    if (!result.shortener_message.empty()) out["shortened"]["message"] = result.shortener_message;
  }
  if (result.optimized.ran) {
    nlohmann::json optimized = summaryJson(result.optimized.path);
    optimized["iterations"] = result.optimized.iterations;
    optimized["converged"] = result.optimized.converged;
    optimized["stopped_by"] = result.optimized.stopped_by;
    optimized["returned_seed"] = result.optimized.returned_seed;
    if (!result.optimized.detail.empty()) optimized["detail"] = result.optimized.detail;
    if (result.optimized.rounds > 0) {
      optimized["rounds"] = result.optimized.rounds;
      optimized["margin"] = result.optimized.margin;
    }
    out["optimized"] = optimized;
  } else {
    out["optimized"] = nullptr;  // plugins.solver: none, or no seed to optimise
  }
  out["clearance"] = clearanceJson(result);
  out["path"] = pathJson(result.path);
  out["seed_path"] = pathJson(result.seed_path);
  nlohmann::json parameters = nlohmann::json::object();
  for (const auto& [name, value] : result.parameters) parameters[name] = parameterJson(value);
  out["parameters"] = parameters;
  addGoalAndTrajectory(result, out);
  return out;
}

nlohmann::json failureJson(const std::string& problem_file, PlanStatus status, const std::string& error) {
  return {{"format_version", kFormatVersion},
          {"status", toString(status)},
          {"problem", problem_file},
          {"error", error}};
}

nlohmann::json multiStartJson(const Problem& problem, const MultiStartResult& result) {
  const std::size_t shown = result.best >= 0 ? std::size_t(result.best) : 0;
  nlohmann::json out = resultJson(problem, result.runs.at(shown).result);
  nlohmann::json runs = nlohmann::json::array();
  for (const StartRun& run : result.runs) {
    nlohmann::json row{{"source", run.source}, {"rng_seed", run.rng_seed}};
    row["status"] = run.ran ? toString(run.result.status) : "not_run";
    if (run.topology >= 0) {
      row["path_length"] = run.length;
      row["min_distance"] = number(run.result.optimized.ran ? run.result.optimized.path.min_distance
                                                            : run.result.seed->min_distance);
      row["topology"] = run.topology;
    }
    runs.push_back(row);
  }
  out["multi_start"] = {{"runs", runs},
                        {"best", result.best},
                        {"topologies", result.topologies},
                        {"threads", result.threads},
                        {"wall_s", result.wall_s},
                        {"budget_exhausted", result.budget_exhausted}};
  nlohmann::json alternatives = nlohmann::json::array();
  for (int k : result.alternatives) {
    const StartRun& run = result.runs[std::size_t(k)];
    alternatives.push_back({{"run", k},
                            {"source", run.source},
                            {"rng_seed", run.rng_seed},
                            {"topology", run.topology},
                            {"path_length", run.length},
                            {"path", pathJson(run.result.path)}});
  }
  out["alternatives"] = alternatives;
  return out;
}

Path pathFromJson(const nlohmann::json& points, const std::string& where) {
  Path path;
  for (const auto& point : points) {
    if (!point.is_array()) throw InputError(where, "points must be lists of numbers");
    Configuration q(Eigen::Index(point.size()));
    for (std::size_t k = 0; k < point.size(); ++k) {
      if (!point[k].is_number()) throw InputError(where, "points must be lists of numbers");
      q[Eigen::Index(k)] = point[k].get<double>();
    }
    path.push_back(q);
  }
  return path;
}

nlohmann::json readResultDocument(const std::string& file, const std::string& option) {
  std::string text;
  try {
    text = detail::readInputText(file);
  } catch (const InputError& error) {
    throw InputError(option + " " + error.where(), error.message());
  }
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& error) {
    throw InputError(option + " " + file, std::string("not valid JSON: ") + error.what());
  }
}

}  // namespace varplan::cli
