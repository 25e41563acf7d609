#pragma once
// An independent look at a returned path: certified distance, dense sampling that does
// not rely on the certificate, joint limits and exact end points.
#include <string>

#include "varplan/pipeline/planner.h"

namespace varplan::cli {

/** Joint step (rad or m) between the dense samples of an audit. */
inline constexpr double kAuditStep = 0.002;

struct PathAudit {
  std::size_t points = 0;
  double certified = 0.0;  ///< PathChecker's certified least distance
  double sampled = 0.0;    ///< least distance over samples kAuditStep apart in every joint
  std::string closest;     ///< what realises `sampled`, in words (CollisionBackend::describe)
  bool within_limits = true;
  bool exact_ends = true;  ///< first and last points are the problem's start and goal, bit for bit
  bool free() const { return certified > 0.0 && sampled > 0.0 && within_limits; }
};

/** \\brief Audits a path given in the problem's units with the scene's backend. */
PathAudit auditPath(const Problem& problem, const Scene& scene, const Path& path_in_problem_units);

/** \\brief `path` of a result JSON file, in the problem's units; InputError names `option`. */
Path readResultPath(const std::string& file, const std::string& option);

}  // namespace varplan::cli
