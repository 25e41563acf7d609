#pragma once
// `varplan view`: the data the 3D viewer page draws, and the page itself.
#include <nlohmann/json.hpp>
#include <string>

#include "varplan/pipeline/planner.h"

namespace varplan::cli {

/** \brief Everything the page draws for one result document (the contract's JSON): the robot
 *  (URDF text with its meshes embedded, or a planar chain's boxes per frame), the obstacles,
 *  the path resampled into frames, the end-effector traces of path and seed, and the
 *  clearance at every frame. InputError when the document has no path for this problem. */
nlohmann::json viewData(const Problem& problem, const Scene& scene, const nlohmann::json& result);

/** \brief The self-contained HTML page: the template and the bundled script found beside the
 *  core library (share/varplan/viewer), the data inlined. */
std::string viewPage(const nlohmann::json& data, const std::string& title);

}  // namespace varplan::cli
