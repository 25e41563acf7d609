#include "mesh_slabs.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace varplan::mesh {

std::vector<std::vector<Eigen::Vector3d>> slabPoints(const TriangleMesh& mesh, int axis, int slabs) {
  std::vector<std::vector<Eigen::Vector3d>> out(std::size_t(std::max(slabs, 1)));
  if (mesh.vertices.empty()) return out;
  double lo = mesh.vertices.front()[axis], hi = lo;
  for (const Eigen::Vector3d& v : mesh.vertices) lo = std::min(lo, v[axis]), hi = std::max(hi, v[axis]);
  const int n = static_cast<int>(out.size());
  const double width = (hi - lo) / n;
  auto boundary = [&](int i) { return i == n ? hi : lo + width * i; };  // slab i spans [b(i), b(i + 1)]
  for (const Eigen::Vector3d& v : mesh.vertices) {
    for (int s = 0; s < n; ++s) {
      if (v[axis] >= boundary(s) && v[axis] <= boundary(s + 1)) out[std::size_t(s)].push_back(v);
    }
  }
  // Where an edge crosses a boundary between two slabs, its crossing is a corner of both.
  for (const std::array<int, 3>& t : mesh.triangles) {
    for (int e = 0; e < 3; ++e) {
      const Eigen::Vector3d& a = mesh.vertices[std::size_t(t[std::size_t(e)])];
      const Eigen::Vector3d& b = mesh.vertices[std::size_t(t[std::size_t((e + 1) % 3)])];
      const double low = std::min(a[axis], b[axis]), high = std::max(a[axis], b[axis]);
      for (int i = 1; i < n; ++i) {
        const double c = boundary(i);
        if (!(low < c && c < high)) continue;
        Eigen::Vector3d crossing = a + (c - a[axis]) / (b[axis] - a[axis]) * (b - a);
        crossing[axis] = c;
        out[std::size_t(i - 1)].push_back(crossing);
        out[std::size_t(i)].push_back(crossing);
      }
    }
  }
  return out;
}

double enclosedVolume(const TriangleMesh& mesh) {
  double six_volume = 0.0;
  for (const std::array<int, 3>& t : mesh.triangles) {
    const Eigen::Vector3d& a = mesh.vertices[std::size_t(t[0])];
    six_volume += a.dot(mesh.vertices[std::size_t(t[1])].cross(mesh.vertices[std::size_t(t[2])]));
  }
  return std::max(six_volume / 6.0, 0.0);
}

SlabPlan planSlabs(const TriangleMesh& mesh, const HullMeasure& whole, const HullMeasurer& measure) {
  SlabPlan plan;
  if (mesh.vertices.empty()) return plan;
  Eigen::Vector3d lo = mesh.vertices.front(), hi = lo;
  for (const Eigen::Vector3d& v : mesh.vertices) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
  (hi - lo).maxCoeff(&plan.axis);
  double total = whole.volume;
  for (int slabs = 2; slabs <= kMostSlabs; slabs *= 2) {
    double sliced = 0.0;
    for (const std::vector<Eigen::Vector3d>& points : slabPoints(mesh, plan.axis, slabs))
      sliced += measure(points).volume;
    if (total - sliced < kSlabDepth * whole.area) break;  // more slabs would not be much tighter
    plan.slabs = slabs;
    total = sliced;
  }
  return plan;
}

std::uint64_t trianglesHash(const TriangleMesh& mesh) {
  std::uint64_t hash = 1469598103934665603ull;
  for (const std::array<int, 3>& t : mesh.triangles) {
    for (int i : t) hash = (hash ^ std::uint64_t(std::uint32_t(i))) * 1099511628211ull;
  }
  return hash;
}

}  // namespace varplan::mesh
