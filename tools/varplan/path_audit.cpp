#include "varplan/path_audit.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <limits>

#include "varplan/kit/loading/input_file.h"
#include "varplan/pipeline/inverse_kinematics.h"
#include "varplan/plugin/errors.h"
#include "varplan/plugin/path_utils.h"
#include "varplan/result_json.h"

namespace varplan::cli {
namespace {

/** The goal's values bit for bit, or (goal_pose) a configuration whose link is within the pose's
 *  tolerances. */
bool endsAtGoal(const Problem& problem, const Scene& scene, const Configuration& raw,
                const Configuration& q) {
  if (!problem.goal_pose) {
    return raw.size() == Eigen::Index(problem.goal.size()) &&
           std::equal(problem.goal.begin(), problem.goal.end(), raw.data());
  }
  const int link = findLink(*scene.robot, problem.goal_pose->link);
  if (link < 0) return false;
  return withinTolerance(poseError(*scene.robot, q, link, *problem.goal_pose), *problem.goal_pose);
}

}  // namespace

PathAudit auditPath(const Problem& problem, const Scene& scene, const Path& raw) {
  PathAudit audit;
  audit.points = raw.size();
  if (raw.empty()) {
    audit.exact_ends = false;
    audit.certified = audit.sampled = -std::numeric_limits<double>::infinity();
    return audit;
  }
  auto same = [](const Configuration& q, const std::vector<double>& values) {
    return q.size() == Eigen::Index(values.size()) && std::equal(values.begin(), values.end(), q.data());
  };
  Path path;
  for (const Configuration& q : raw) {
    path.push_back(
        toInternal(problem, *scene.robot, std::vector<double>(q.data(), q.data() + q.size()), "path"));
  }
  audit.exact_ends = same(raw.front(), problem.start) && endsAtGoal(problem, scene, raw.back(), path.back());
  audit.certified = scene.checker->pathDistance(path).lower_bound;
  audit.sampled = std::numeric_limits<double>::infinity();
  for (const Configuration& q : densifyPath(path, kAuditStep)) {
    const DistanceResult d = scene.backend->distance(q);
    if (d.distance < audit.sampled) {
      audit.sampled = d.distance;
      audit.closest = scene.backend->describe(d);
    }
    audit.within_limits = audit.within_limits && scene.robot->withinLimits(q);
  }
  return audit;
}

Path readResultPath(const std::string& file, const std::string& option) {
  const nlohmann::json document = readResultDocument(file, option);
  if (!document.contains("path") || !document["path"].is_array() || document["path"].empty()) {
    throw InputError(option + " " + file, "no non-empty 'path' list");
  }
  return pathFromJson(document["path"], option + " " + file);
}

}  // namespace varplan::cli
