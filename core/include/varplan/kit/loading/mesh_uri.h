#pragma once
// Where a robot file's mesh reference points: file://, package:// and relative names.
#include <filesystem>
#include <string>

namespace varplan::detail {

/** \brief The file a URDF mesh `filename` names: file://path as given; package://name/rest
 *  the folder `name` found above `folder` (the URDF's), else rest beside it; anything else
 *  relative to `folder`. */
std::filesystem::path resolveMeshUri(const std::string& uri, const std::filesystem::path& folder);

}  // namespace varplan::detail
