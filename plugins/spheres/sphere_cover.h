#pragma once
/** \file
 * \brief Spheres that contain a triangle surface and the solid it encloses.
 */
#include <array>
#include <cstddef>
#include <vector>

#include <Eigen/Core>

namespace varplan::spheres {

/** \brief Spheres (centre x, y, z, radius) whose union contains a solid, and how far at most
 *  any point of the union lies from it. */
struct SphereCover {
  std::vector<Eigen::Vector4d> spheres;
  double overestimate = 0.0;
};

/** \brief Covers a triangle surface and what it encloses, conservatively by construction.
 *
 * The bounding box is cut into voxels of edge h = max_overestimate / (3 sqrt 3). Voxels whose
 * centre lies within half a diagonal of a triangle are "surface" (so every surface point is in
 * one); a flood fill from the border through the others marks the outside, and the rest is
 * enclosed. A candidate sphere at a solid voxel has the radius of the largest ball inside the
 * solid voxels plus 2/3 max_overestimate (the voxels' own reach beyond the solid
 * is the other third); spheres are picked greedily, shallowest uncovered voxel
 * first (of the candidates that cover it, the one covering most), until every solid voxel cube lies inside
 * one, and each shrunk to the voxels it covered. Every point of the union lies within max_overestimate of the
 * surface or enclosed volume. Throws TooManyVoxels (voxel_grid.h) when the grid would exceed max_voxels.
 *
 * `given` spheres (a sphere file's) are kept as they are and cover the voxels whose cubes they
 * contain; spheres are added, as above, only for what they leave out, so the union contains the
 * solid whatever they were. The overestimate then also bounds how far they reach beyond it
 * (on the grid, which spans them too), however far that is. */
SphereCover coverSurface(const std::vector<Eigen::Vector3d>& vertices,
                         const std::vector<std::array<int, 3>>& triangles, double max_overestimate,
                         std::size_t max_voxels, const std::vector<Eigen::Vector4d>& given = {});

/** \brief Spheres along a capsule's axis (length of the straight part, along z) whose union
 *  contains it and reaches at most `overestimate` beyond it. */
SphereCover coverCapsule(double radius, double length, double overestimate);

}  // namespace varplan::spheres
