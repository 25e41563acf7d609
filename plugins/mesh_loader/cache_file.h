#pragma once
/** \file
 * \brief Where varplan keeps what it computes once for later runs, and how a cache file is
 *  written so that runs in parallel never read a partial one (meshes, hulls, sphere covers).
 */
#include <filesystem>
#include <functional>
#include <ostream>

namespace varplan::mesh {

/** \brief $XDG_CACHE_HOME/varplan, else ~/.cache/varplan; empty when neither variable is set. */
std::filesystem::path varplanCacheRoot();

/** \brief Writes `file` through `write` under a temporary name beside it (the process id and a
 *  counter in it), then renames it into place; creates the directory. Any failure leaves no
 *  file, and nothing is thrown: a cache that cannot be written is only a slower run. */
void writeFileAtomically(const std::filesystem::path& file, const std::function<void(std::ostream&)>& write);

}  // namespace varplan::mesh
