#pragma once
/** \file
 * \brief Sphere covers kept on disk between runs, keyed by the geometry and the parameters.
 */
#include <filesystem>

#include "sphere_cover.h"

namespace varplan::spheres {

/** \brief $XDG_CACHE_HOME/varplan/spheres, else ~/.cache/varplan/spheres; empty when
 *  neither variable is set. */
std::filesystem::path cacheDirectory();

/** \brief coverSurface() (with `given` spheres, if any) through the cache in `directory` (empty:
 *  no cache); the key covers the geometry, the parameters and the given spheres. A cover read back
 *  is bit-identical to the one computed (hexadecimal floats); a file that does not parse is
 *  rebuilt; files are written under a temporary name and renamed into place, so runs in
 *  parallel never read a partial file. Failing to write leaves the cover uncached. */
SphereCover cachedSurfaceCover(const std::vector<Eigen::Vector3d>& vertices,
                               const std::vector<std::array<int, 3>>& triangles, double max_overestimate,
                               std::size_t max_voxels, const std::filesystem::path& directory,
                               const std::vector<Eigen::Vector4d>& given = {});

}  // namespace varplan::spheres
