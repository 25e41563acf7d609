#include "varplan/plan_document.h"

#include <algorithm>
#include <cmath>

#include "varplan/pipeline/multi_start.h"
#include "varplan/plugin/errors.h"
#include "varplan/plugin/path_utils.h"
#include "varplan/result_json.h"

namespace varplan::cli {
namespace {

constexpr std::size_t kMaxOutputPoints = 1000000;  // --max-step may not ask for more

/** The path densified for --max-step; refuses, before allocating, a step that would make
 *  more than kMaxOutputPoints points. */
Path densifiedForOutput(const Path& path, double max_step) {
  std::size_t points = 1;
  for (std::size_t k = 1; k < path.size(); ++k) {
    const double largest = (path[k] - path[k - 1]).cwiseAbs().maxCoeff();
    points += static_cast<std::size_t>(std::min(1e18, std::max(1.0, std::ceil(largest / max_step))));
    if (points > kMaxOutputPoints) {
      throw InputError("--max-step " + std::to_string(max_step),
                       "the path would have more than " + std::to_string(kMaxOutputPoints) + " points");
    }
  }
  return densifyPath(path, max_step);
}

/** Several seeds on a thread pool; the best run is the result. */
PlannedDocument planSeveral(const Problem& problem, const PluginRegistry& registry,
                            const PlanOptions& options, double max_step) {
  if (options.progress)
    options.progress("multi-start: " + std::to_string(problem.multi_start.seeds) + " seeds");
  MultiStartResult runs = planMultiStart(problem, registry, options);
  if (max_step > 0.0) {
    for (StartRun& run : runs.runs) {
      if (!run.result.path.empty()) run.result.path = densifiedForOutput(run.result.path, max_step);
    }
  }
  PlannedDocument out;
  out.document = multiStartJson(problem, runs);
  if (options.progress) {
    options.progress("multi-start: " + std::to_string(runs.topologies) + " topologies in " +
                     std::to_string(runs.wall_s) + " s on " + std::to_string(runs.threads) + " threads");
  }
  out.result = runs.runs.at(runs.best >= 0 ? std::size_t(runs.best) : 0).result;
  return out;
}

}  // namespace

PlannedDocument planDocument(const Problem& problem, const PluginRegistry& registry,
                             const PlanOptions& options, double max_step, const Scene* scene) {
  if (!(max_step >= 0.0 && std::isfinite(max_step)))  // 0: not given
    throw InputError("--max-step", "must be a positive number");
  if (problem.multi_start.seeds > 1) return planSeveral(problem, registry, options, max_step);
  PlannedDocument out;
  out.result = scene ? plan(problem, registry, *scene, options) : plan(problem, registry, options);
  if (max_step > 0.0 && !out.result.path.empty())
    out.result.path = densifiedForOutput(out.result.path, max_step);
  out.document = resultJson(problem, out.result);
  return out;
}

}  // namespace varplan::cli
