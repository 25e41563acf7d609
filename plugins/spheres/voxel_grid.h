#pragma once
/** \file
 * \brief A regular grid of voxels around a triangle surface, for building sphere covers.
 */
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include <Eigen/Core>

namespace varplan::spheres {

/** \brief What a grid that would exceed its voxel budget throws. */
struct TooManyVoxels : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/** \brief Voxels of edge h around a box, two voxels of margin on every side; each voxel
 *  unknown, touching the surface, or known outside. */
struct VoxelGrid {
  enum State : std::uint8_t { Unknown, Surface, Outside };

  /** \brief Throws TooManyVoxels when the grid would hold more than max_voxels. */
  VoxelGrid(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, double h, std::size_t max_voxels);

  std::size_t index(int i, int j, int k) const {
    return (std::size_t(k) * std::size_t(n.y()) + std::size_t(j)) * std::size_t(n.x()) + std::size_t(i);
  }
  Eigen::Array3i cellOf(std::size_t v) const;
  Eigen::Vector3d centre(int i, int j, int k) const { return origin + h * Eigen::Vector3d(i, j, k); }
  Eigen::Vector3d centre(std::size_t v) const;
  bool contains(const Eigen::Array3i& cell) const { return (cell >= 0).all() && (cell < n).all(); }
  /** \brief The cell (clamped to the grid) at or below / above a point, per axis. */
  Eigen::Array3i cellBelow(const Eigen::Array3d& point) const;
  Eigen::Array3i cellAbove(const Eigen::Array3d& point) const;
  bool solid(std::size_t v) const { return state[v] != Outside; }

  /** \brief Calls f(voxel) for the voxels of the cube of half-width `radius` about a cell,
   *  every `stride`-th per axis. */
  template <typename F>
  void forEachNear(const Eigen::Array3i& cell, double radius, int stride, F&& f) const {
    const int reach = static_cast<int>(std::ceil(radius / h));
    const Eigen::Array3i lo = (cell - reach).max(0), hi = (cell + reach).min(n - 1);
    for (int k = lo.z(); k <= hi.z(); k += stride)
      for (int j = lo.y(); j <= hi.y(); j += stride)
        for (int i = lo.x(); i <= hi.x(); i += stride) f(index(i, j, k));
  }

  /** \brief Marks Surface the voxels whose centre lies within half a voxel diagonal of a
   *  triangle (so every surface point lies in one), then Outside what a flood fill from the
   *  border reaches through the others; what stays Unknown is enclosed. */
  void classify(const std::vector<Eigen::Vector3d>& vertices,
                const std::vector<std::array<int, 3>>& triangles);

  /** \brief For every voxel, the radius of the largest ball about its centre that lies inside
   *  the union of the solid (not outside) voxels: the distance to the nearest outside voxel
   *  centre less half a voxel diagonal (an exact Euclidean distance transform). */
  std::vector<double> insideDepths() const;

  /** \brief For every voxel, the distance from its centre to the nearest solid voxel centre
   *  (0 for solid voxels; an exact Euclidean distance transform). */
  std::vector<double> solidDistances() const;

  Eigen::Vector3d origin;  ///< centre of voxel (0, 0, 0)
  double h;
  Eigen::Array3i n;
  std::vector<State> state;

 private:
  /** Squared distances in cells from every voxel centre to the nearest centre of an outside
   *  voxel (to_outside) or of a solid one. */
  std::vector<double> squaredCellDistances(bool to_outside) const;
};

}  // namespace varplan::spheres
