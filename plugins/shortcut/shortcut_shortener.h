#pragma once
/** \file
 * \brief Shortcutting, in the manner of OMPL's PathSimplifier (reduceVertices, then random
 *  shortcuts between points anywhere along the path, then reduceVertices again).
 */
#include <vector>

#include "varplan/plugin/path_shortener.h"

namespace varplan::shortcut {

/** \brief The parameters of path_shortener.shortcut: max_failures, time_limit. */
std::vector<ParameterSpec> shortcutParameters();

/** \brief Replaces sub-paths by straight joint-space segments that the checker certifies:
 *  first greedily from each vertex to the farthest vertex it sees, then between random points
 *  along the path (arc-length uniform, deterministic per rng_seed) until max_failures tries in
 *  a row fail or the time runs out, then greedily again. A segment must keep a certified
 *  distance of min(clearance, the least vertex distance of what it replaces). */
class ShortcutShortener final : public PathShortener {
 protected:
  ShortenerResult doShorten(const ShortenerRequest& request) override;
};

}  // namespace varplan::shortcut
