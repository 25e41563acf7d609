// A goal_pose planned as joint goals: inverse kinematics finds distinct collision-free
// configurations that reach the pose, the pipeline plans to each (nearest the start first)
// while goal_pose.time_limit allows, and the shortest returned path wins.
#include <chrono>

#include "pipeline_internal.h"
#include "varplan/pipeline/inverse_kinematics.h"
#include "varplan/plugin/errors.h"
#include "varplan/plugin/path_utils.h"

namespace varplan::detail {
namespace {

using Clock = std::chrono::steady_clock;

void recordPoseParameters(const PoseGoal& pose, PlanResult& result) {
  auto& p = result.parameters;
  p["goal_pose.link"] = pose.link;
  p["goal_pose.position_tolerance"] = pose.position_tolerance;
  p["goal_pose.orientation_tolerance"] = pose.orientation_tolerance;
  p["goal_pose.solutions"] = std::int64_t{pose.solutions};
  p["goal_pose.attempts"] = std::int64_t{pose.attempts};
  p["goal_pose.time_limit"] = pose.time_limit;
  p["goal_pose.slide"] = pose.slide;
}

/** The link the pose names, after checking that the start is within the limits and free
 *  (checkEndpoints reports a goal_pose problem's start alone). */
int checkedLink(const Problem& problem, const Scene& scene) {
  const int link = findLink(*scene.robot, problem.goal_pose->link);  // buildScene checked it exists
  const CheckReport check = checkEndpoints(problem, scene);
  if (!check.ok()) throw InputError(locate(problem, "start"), check.problemDescription(*scene.backend));
  return link;
}

/** The problem with `goal` as its joint goal in place of the pose. */
Problem jointProblem(const Problem& problem, const std::vector<double>& goal) {
  Problem joint = problem;
  joint.goal_pose.reset();
  joint.goal = goal;
  return joint;
}

PlanResult noGoal(const Problem& problem, const Scene& scene, const GoalSearch& search,
                  GoalPoseReport report) {
  PlanResult result;
  result.status = PlanStatus::NoGoal;
  result.dof = scene.robot->dof();
  result.joint_names = scene.robot->jointNames();
  result.plugins = problem.plugins;
  result.plugins.robot = scene.robot_plugin;
  result.plugins.collision = scene.collision_plugin;
  const std::string link = "link " + problem.goal_pose->link;
  if (search.reached == 0) {
    result.message = "goal_pose: no configuration within the joint limits brings " + link +
                     " to the pose within tolerance (" + std::to_string(search.attempts) +
                     " inverse-kinematics starts; closest: position error " +
                     formatDouble(search.closest.position) + " m, orientation error " +
                     formatDouble(search.closest.orientation) + " rad)";
  } else {
    result.message = "goal_pose: every one of the " + std::to_string(search.reached) +
                     " configurations that bring " + link +
                     " to the pose collides (first: " + search.collision + ")";
  }
  recordPoseParameters(*problem.goal_pose, result);
  result.goal_pose = std::move(report);
  return result;
}

/** Plans to one candidate goal; keeps the result if it is the shortest success so far. */
void planCandidate(const Problem& problem, const PluginRegistry& registry, const PlanOptions& options,
                   std::size_t index, GoalPoseReport& report, std::optional<PlanResult>& best) {
  GoalPoseReport::Candidate& candidate = report.candidates[index];
  PlanOptions untimed = options;  // the returned path alone is timed, once the goal is final
  untimed.trajectory = false;
  const auto started = Clock::now();
  PlanResult result = plan(jointProblem(problem, candidate.goal), registry, untimed);
  candidate.time_s = secondsSince(started);
  candidate.status = toString(result.status);
  if (result.status == PlanStatus::Success) candidate.path_length = pathLength(result.path);
  const bool better =
      result.status == PlanStatus::Success &&
      (!best || best->status != PlanStatus::Success || candidate.path_length < pathLength(best->path));
  if (better || !best) {
    best = std::move(result);
    report.chosen = static_cast<int>(index);
  }
}

PathSummary& returnedSummary(PlanResult& result) {
  if (result.optimized.ran) return result.optimized.path;
  return result.shortened ? *result.shortened : *result.seed;
}

/** goal_pose.slide: the path ended earlier at another configuration reaching the pose, when
 *  that is shorter and keeps min(clearance, the path's least distance); the result redone. */
void slideStage(const Problem& problem, const Scene& scene, int link, const PlanOptions& options,
                PlanResult& result) {
  if (!problem.goal_pose->slide || result.status != PlanStatus::Success) return;
  Problem joint = jointProblem(problem, result.goal);
  const Path path = toInternalPath(joint, *scene.robot, result.path);
  PathSummary& summary = returnedSummary(result);
  const GoalSlide slide =
      slideGoal(scene, link, *problem.goal_pose, path, std::min(result.clearance, summary.min_distance));
  if (slide.from_point < 0) return;
  Path internal(path.begin(), path.begin() + slide.from_point + 1);
  internal.push_back(slide.goal);
  joint.goal = toProblemUnits(joint, *scene.robot, slide.goal);
  result.goal = joint.goal;
  result.path = toProblemPath(joint, *scene.robot, internal);
  summary = summarise(joint, scene, internal, summary.time_s);
  result.goal_pose->slide_from_point = slide.from_point;
  result.goal_pose->slide_gain = slide.gain * angleScale(problem);
  result.below_clearance.clear();
  reportClearance(joint, scene, result);
  if (options.progress)
    options.progress("goal_pose: the end slid along the goal set, length " +
                     formatDouble(summary.path_length));
}

}  // namespace

PlanResult planToPose(const Problem& problem, const PluginRegistry& registry, const PlanOptions& options) {
  const PoseGoal& pose = *problem.goal_pose;
  const auto started = Clock::now();
  const auto deadline =
      started + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(pose.time_limit));
  const Scene scene = buildScene(problem, registry);
  const int link = checkedLink(problem, scene);
  if (options.progress) options.progress("goal_pose: inverse kinematics for link " + pose.link);
  const GoalSearch search = findGoalConfigurations(*scene.robot, *scene.backend, link, pose,
                                                   toInternal(problem, *scene.robot, problem.start, "start"),
                                                   problem.rng_seed, deadline);
  GoalPoseReport report;
  report.attempts = search.attempts;
  report.reached = search.reached;
  report.colliding = search.colliding;
  report.search_time_s = secondsSince(started);
  for (std::size_t k = 0; k < search.solutions.size(); ++k) {
    report.candidates.push_back({toProblemUnits(problem, *scene.robot, search.solutions[k]),
                                 search.errors[k].position, search.errors[k].orientation, "not_planned", 0.0,
                                 0.0});
  }
  if (report.candidates.empty()) return noGoal(problem, scene, search, std::move(report));
  if (options.progress) {
    options.progress("goal_pose: " + std::to_string(report.candidates.size()) +
                     " distinct free solutions in " + std::to_string(search.attempts) + " starts");
  }
  std::optional<PlanResult> best;
  for (std::size_t k = 0; k < report.candidates.size(); ++k) {
    if (best && Clock::now() >= deadline) {  // the first candidate is always planned
      report.cut_short = true;
      break;
    }
    planCandidate(problem, registry, options, k, report, best);
  }
  recordPoseParameters(pose, *best);
  best->goal_pose = std::move(report);
  slideStage(problem, scene, link, options, *best);
  trajectoryStage(jointProblem(problem, best->goal), scene, options, *best);
  if (best->status == PlanStatus::Success) {
    const PoseError error =
        poseError(*scene.robot, toInternal(problem, *scene.robot, best->goal, "goal_pose"), link, pose);
    best->goal_pose->position_error = error.position;
    best->goal_pose->orientation_error = error.orientation;
  }
  return std::move(*best);
}

}  // namespace varplan::detail
