#pragma once
// Helpers the pipeline's stages share; not installed.
#include <string>

#include "varplan/pipeline/planner.h"

namespace varplan::detail {

/** Degrees (or radians) per radian: the problem's angle unit. */
double angleScale(const Problem& problem);
/** Where a key of the problem was read, for errors; the key itself for problems built in code. */
std::string locate(const Problem& problem, const std::string& key);
/** A number with all its digits, for messages. */
std::string formatDouble(double value);
/** Length (problem units) and certified clearance of a path in internal units. */
PathSummary summarise(const Problem& problem, const Scene& scene, const Path& internal, double seconds);
/** The same without the clearance (min_distance left 0), for a caller that computes it later. */
PathSummary summariseShape(const Problem& problem, const Scene& scene, const Path& internal, double seconds);
/** The potential's d0 when the problem gives none: the paper's 1 mm (0.1 of its centimetres
 *  for planar robots). */
double defaultD0(const RobotModel& robot);

/** The diagonal of W: variational.weights, or one per joint. */
Eigen::VectorXd jointWeights(const Problem& problem, const RobotModel& robot);
/** The clearance the path should keep (world units): the problem's `clearance`, else 0.02 m
 *  for spatial robots and 2 % of a planar chain's reach; 0 in the paper pipeline. */
double effectiveClearance(const Problem& problem, const RobotModel& robot);
struct PotentialConstants {
  double c1 = 0.0;
  double c2 = 1.0;
  double d0 = 0.0;
};
/** c1, c2, d0 of eq. (6): the problem's where given; in the default pipeline d0 = clearance and
 *  c1 = the straight segment's kinetic energy; else the paper's constants. */
PotentialConstants potentialConstants(const Problem& problem, const RobotModel& robot,
                                      const Configuration& start, const Configuration& goal);
/** The relaxation's mesh size for a path: the problem's, else (default pipeline) about one
 *  point per clearance of body motion, 16 to 40 and
 *  no fewer than the path's vertices; 0 (the path's own points) in the paper's. */
int meshPointsFor(const Problem& problem, const RobotModel& robot, const Path& path);

/** Records the effective parameters in the result, in the problem's units. */
void recordParameters(const Problem& problem, const std::string& prefix, const ParameterSet& set,
                      PlanResult& result);
void recordCommonParameters(const Problem& problem, const RobotModel& robot, const Configuration& start,
                            const Configuration& goal, PlanResult& result);

/** The optimisation stages: they fill result.optimized, result.path, status and message. */
void optimizeStage(const Problem& problem, const PluginRegistry& registry, const ResolvedPlugins& resolved,
                   const Scene& scene, const Path& seed_path, const PlanOptions& options, PlanResult& result);
void smoothStage(const Problem& problem, const PluginRegistry& registry, const ResolvedPlugins& resolved,
                 const Scene& scene, const Path& guess, const PlanOptions& options, PlanResult& result);

/** A goal_pose problem: inverse kinematics, then plan() to each solution found; the shortest
 *  success is returned with result.goal_pose. */
PlanResult planToPose(const Problem& problem, const PluginRegistry& registry, const PlanOptions& options);
/** A shorter end for a pose goal's path: from point from_point straight to `goal`, another
 *  configuration that reaches the pose; from_point -1 when none shortens the path. */
struct GoalSlide {
  int from_point = -1;
  double gain = 0.0;  ///< internal units of joint-space length
  Configuration goal;
};
/** The best such end: the new last segment certified at least `keep` from every obstacle. */
GoalSlide slideGoal(const Scene& scene, int link, const PoseGoal& pose, const Path& path, double keep);
/** Where the returned path comes closer than the clearance (result.below_clearance). */
void reportClearance(const Problem& problem, const Scene& scene, PlanResult& result);
/** With PlanOptions::trajectory, times a successful result's path (result.trajectory). */
void trajectoryStage(const Problem& problem, const Scene& scene, const PlanOptions& options,
                     PlanResult& result);

}  // namespace varplan::detail
