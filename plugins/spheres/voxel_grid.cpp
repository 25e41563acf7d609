#include "voxel_grid.h"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

namespace varplan::spheres {
namespace {

constexpr int kMargin = 2;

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

std::vector<double> VoxelGrid::insideDepths() const {
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> d(state.size());
  for (std::size_t v = 0; v < state.size(); ++v) d[v] = state[v] == Outside ? 0.0 : inf;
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
  const double half_diagonal = 0.5 * std::sqrt(3.0) * h;
  for (double& x : d) x = std::max(0.0, h * std::sqrt(x) * (1.0 - 1e-12) - half_diagonal);
  return d;
}

}  // namespace varplan::spheres
