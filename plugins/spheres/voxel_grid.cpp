#include "voxel_grid.h"

#include <cmath>
#include <deque>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

#include "triangle_geometry.h"

namespace varplan::spheres {
namespace {

constexpr int kMargin = 2;
constexpr double kSqrt3 = 1.7320508075688772;

/** Marks voxels whose centre lies within half a voxel diagonal of a triangle. */
void markSurface(VoxelGrid& grid, const std::vector<Eigen::Vector3d>& vertices,
                 const std::vector<std::array<int, 3>>& triangles) {
  const double reach = 0.5 * kSqrt3 * grid.h;
  for (const auto& t : triangles) {
    const Eigen::Vector3d& a = vertices[std::size_t(t[0])];
    const Eigen::Vector3d& b = vertices[std::size_t(t[1])];
    const Eigen::Vector3d& c = vertices[std::size_t(t[2])];
    const Eigen::Array3i lo = grid.cellBelow(a.cwiseMin(b).cwiseMin(c).array() - reach);
    const Eigen::Array3i hi = grid.cellAbove(a.cwiseMax(b).cwiseMax(c).array() + reach);
    for (int k = lo.z(); k <= hi.z(); ++k) {
      for (int j = lo.y(); j <= hi.y(); ++j) {
        for (int i = lo.x(); i <= hi.x(); ++i) {
          const std::size_t v = grid.index(i, j, k);
          if (grid.state[v] == VoxelGrid::Surface) continue;
          const Eigen::Vector3d centre = grid.centre(i, j, k);
          if ((closestPointOnTriangle(centre, a, b, c) - centre).norm() <= reach)
            grid.state[v] = VoxelGrid::Surface;
        }
      }
    }
  }
}

/** Flood fill from the border through non-surface voxels: whatever it reaches is outside. */
void markOutside(VoxelGrid& grid) {
  std::deque<std::size_t> queue{grid.index(0, 0, 0)};
  grid.state[queue.front()] = VoxelGrid::Outside;
  while (!queue.empty()) {
    const Eigen::Array3i cell = grid.cellOf(queue.front());
    queue.pop_front();
    for (int axis = 0; axis < 3; ++axis) {
      for (int step : {-1, 1}) {
        Eigen::Array3i next = cell;
        next[axis] += step;
        if (!grid.contains(next)) continue;
        const std::size_t n = grid.index(next.x(), next.y(), next.z());
        if (grid.state[n] != VoxelGrid::Unknown) continue;
        grid.state[n] = VoxelGrid::Outside;
        queue.push_back(n);
      }
    }
  }
}

/** Squared distance transform along one line (Felzenszwalb and Huttenlocher, 2012): out[q] =
 *  min over p of (q - p)^2 + f[p]. */
void distanceTransform1d(const std::vector<double>& f, std::vector<double>& out, std::vector<int>& v,
                         std::vector<double>& z) {
  const int n = static_cast<int>(f.size());
  const double inf = std::numeric_limits<double>::infinity();
  int k = -1;
  for (int q = 0; q < n; ++q) {
    if (f[std::size_t(q)] == inf) continue;
    double s = -inf;
    while (k >= 0) {
      const int p = v[std::size_t(k)];
      s = ((f[std::size_t(q)] + q * q) - (f[std::size_t(p)] + p * p)) / (2.0 * (q - p));
      if (s > z[std::size_t(k)]) break;
      --k;
    }
    ++k;
    v[std::size_t(k)] = q;
    z[std::size_t(k)] = k == 0 ? -inf : s;
  }
  for (int q = 0, j = 0; q < n; ++q) {
    if (k < 0) {
      out[std::size_t(q)] = inf;
      continue;
    }
    while (j < k && z[std::size_t(j + 1)] < q) ++j;
    const int p = v[std::size_t(j)];
    out[std::size_t(q)] = (q - p) * (q - p) + f[std::size_t(p)];
  }
}

}  // namespace

VoxelGrid::VoxelGrid(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, double edge,
                     std::size_t max_voxels)
    : h(edge) {
  const Eigen::Array3d cells = ((hi - lo) / h).array().ceil() + 1.0 + 2.0 * kMargin;
  const double count = cells.prod();
  if (!(count <= static_cast<double>(max_voxels))) {
    std::ostringstream text;
    text << "covering it takes " << count << " voxels of edge " << h << " (at most " << max_voxels
         << " allowed): raise max_overestimate";
    throw TooManyVoxels(text.str());
  }
  n = cells.cast<int>();
  origin = lo - kMargin * h * Eigen::Vector3d::Ones();
  state.assign(std::size_t(count), Unknown);
}

Eigen::Array3i VoxelGrid::cellOf(std::size_t v) const {
  const int i = static_cast<int>(v % std::size_t(n.x()));
  const std::size_t rest = v / std::size_t(n.x());
  return {i, static_cast<int>(rest % std::size_t(n.y())), static_cast<int>(rest / std::size_t(n.y()))};
}

Eigen::Vector3d VoxelGrid::centre(std::size_t v) const {
  const Eigen::Array3i c = cellOf(v);
  return centre(c.x(), c.y(), c.z());
}

Eigen::Array3i VoxelGrid::cellBelow(const Eigen::Array3d& point) const {
  return ((point - origin.array()) / h).floor().cast<int>().max(0).min(n - 1);
}

Eigen::Array3i VoxelGrid::cellAbove(const Eigen::Array3d& point) const {
  return ((point - origin.array()) / h).ceil().cast<int>().max(0).min(n - 1);
}

void VoxelGrid::classify(const std::vector<Eigen::Vector3d>& vertices,
                         const std::vector<std::array<int, 3>>& triangles) {
  markSurface(*this, vertices, triangles);
  markOutside(*this);
}

std::vector<double> VoxelGrid::insideDepths() const {
  std::vector<double> d = squaredCellDistances(true);
  const double half_diagonal = 0.5 * std::sqrt(3.0) * h;
  for (double& x : d) x = std::max(0.0, h * std::sqrt(x) * (1.0 - 1e-12) - half_diagonal);
  return d;
}

std::vector<double> VoxelGrid::solidDistances() const {
  std::vector<double> d = squaredCellDistances(false);
  for (double& x : d) x = h * std::sqrt(x) * (1.0 + 1e-12);
  return d;
}

std::vector<double> VoxelGrid::squaredCellDistances(bool to_outside) const {
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> d(state.size());
  for (std::size_t v = 0; v < state.size(); ++v) d[v] = (state[v] == Outside) == to_outside ? 0.0 : inf;
  const int longest = n.maxCoeff();
  std::vector<double> line, out, z(std::size_t(longest) + 1);
  std::vector<int> hull(static_cast<std::size_t>(longest));
  const std::size_t strides[3] = {1, std::size_t(n.x()), std::size_t(n.x()) * std::size_t(n.y())};
  for (int axis = 0; axis < 3; ++axis) {
    const int a = (axis + 1) % 3, b = (axis + 2) % 3;
    line.resize(std::size_t(n[axis]));
    out.resize(std::size_t(n[axis]));
    for (int s = 0; s < n[b]; ++s) {
      for (int r = 0; r < n[a]; ++r) {
        const std::size_t base = std::size_t(r) * strides[a] + std::size_t(s) * strides[b];
        for (int q = 0; q < n[axis]; ++q) line[std::size_t(q)] = d[base + std::size_t(q) * strides[axis]];
        distanceTransform1d(line, out, hull, z);
        for (int q = 0; q < n[axis]; ++q) d[base + std::size_t(q) * strides[axis]] = out[std::size_t(q)];
      }
    }
  }
  return d;
}

}  // namespace varplan::spheres
