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
/** The potential's d0 when the problem gives none: the paper's 1 mm (0.1 of its centimetres
 *  for planar robots). */
double defaultD0(const RobotModel& robot);

/** Records the effective parameters in the result, in the problem's units. */
void recordParameters(const Problem& problem, const std::string& prefix, const ParameterSet& set,
                      PlanResult& result);
void recordCommonParameters(const Problem& problem, const RobotModel& robot, PlanResult& result);

/** The optimisation stages: they fill result.optimized, result.path, status and message. */
void optimizeStage(const Problem& problem, const PluginRegistry& registry, const ResolvedPlugins& resolved,
                   const Scene& scene, const Path& seed_path, const PlanOptions& options, PlanResult& result);
void smoothStage(const Problem& problem, const PluginRegistry& registry, const ResolvedPlugins& resolved,
                 const Scene& scene, const Path& guess, const PlanOptions& options, PlanResult& result);

}  // namespace varplan::detail
