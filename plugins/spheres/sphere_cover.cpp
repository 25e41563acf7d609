#include "sphere_cover.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

#include "triangle_geometry.h"
#include "voxel_grid.h"

namespace varplan::spheres {
namespace {

constexpr double kSqrt3 = 1.7320508075688772;
/** Candidates whose new coverage is counted exactly at each pick (the rest ranked by size). */
constexpr std::size_t kCandidatesCounted = 64;
/** Voxel edge = max_overestimate / (this x sqrt 3): the voxels spend 1/this of the overestimate,
 *  the spheres the rest. On the Panda's links 2 takes 5x the spheres of 3, and 4 saves a
 *  further 18 % for twice the time. */
constexpr double kVoxelFraction = 3.0;

struct Greedy {
  const VoxelGrid& grid;
  const std::vector<double>&
      depth;     ///< radius of the largest ball about a voxel centre inside the solid voxels
  double slack;  ///< added to a candidate's depth
  std::vector<char> covered;
  double half_diagonal;

  double reach(std::size_t u) const { return depth[u] + slack; }
  /** The distance from a point to the farthest corner of voxel w's cube (at most). */
  double farCorner(const Eigen::Vector3d& point, std::size_t w) const {
    return (grid.centre(w) - point).norm() + half_diagonal;
  }

  /** Uncovered solid voxels the sphere about u of the given radius would cover (every other
   *  voxel per axis: a ranking, not an exact count). */
  int newCoverage(std::size_t u, double radius) const {
    const Eigen::Vector3d c = grid.centre(u);
    int count = 0;
    grid.forEachNear(grid.cellOf(u), radius, 2, [&](std::size_t w) {
      if (grid.solid(w) && !covered[w] && farCorner(c, w) <= radius) ++count;
    });
    return count;
  }

  std::size_t bestCandidateFor(std::size_t v, double deepest) const {
    std::vector<std::pair<double, std::size_t>> candidates;  // (-reach, voxel)
    grid.forEachNear(grid.cellOf(v), deepest + slack, 1, [&](std::size_t u) {
      if (grid.solid(u) && farCorner(grid.centre(u), v) <= reach(u)) candidates.emplace_back(-reach(u), u);
    });
    const std::size_t keep = std::min<std::size_t>(candidates.size(), kCandidatesCounted);
    std::partial_sort(candidates.begin(), candidates.begin() + std::ptrdiff_t(keep), candidates.end());
    std::size_t best = v;
    int best_count = -1;
    for (std::size_t i = 0; i < keep; ++i) {
      const int count = newCoverage(candidates[i].second, reach(candidates[i].second));
      if (count > best_count) {
        best_count = count;
        best = candidates[i].second;
      }
    }
    return best;
  }

  /** Marks what the sphere about u covers; returns the radius those voxels need. */
  double place(std::size_t u) {
    const Eigen::Vector3d c = grid.centre(u);
    double needed = half_diagonal;
    grid.forEachNear(grid.cellOf(u), reach(u), 1, [&](std::size_t w) {
      if (!grid.solid(w) || covered[w]) return;
      const double corner = farCorner(c, w);
      if (corner <= reach(u)) {
        covered[w] = 1;
        needed = std::max(needed, corner);
      }
    });
    return needed;
  }
};

/** Voxels over the surface's box and the given spheres' (the same grid as without them when
 *  there are none). */
VoxelGrid gridAround(const std::vector<Eigen::Vector3d>& vertices,
                     const std::vector<std::array<int, 3>>& triangles,
                     const std::vector<Eigen::Vector4d>& given, double h, std::size_t max_voxels) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (const auto& t : triangles) {
    for (int corner : t) {
      lo = lo.cwiseMin(vertices[std::size_t(corner)]);
      hi = hi.cwiseMax(vertices[std::size_t(corner)]);
    }
  }
  for (const Eigen::Vector4d& s : given) {
    lo = lo.cwiseMin(s.head<3>() - Eigen::Vector3d::Constant(s.w()));
    hi = hi.cwiseMax(s.head<3>() + Eigen::Vector3d::Constant(s.w()));
  }
  return VoxelGrid(lo, hi, h, max_voxels);
}

/** How far at most the given spheres reach beyond the solid: over the voxels a sphere meets,
 *  the distance from the voxel's centre to the nearest solid voxel's centre, plus half a
 *  diagonal to any point of the cube and half a diagonal from a solid voxel's centre to the
 *  solid (distance to a set is 1-Lipschitz). */
double givenReach(const VoxelGrid& grid, const std::vector<Eigen::Vector4d>& given) {
  if (given.empty()) return 0.0;
  const std::vector<double> to_solid = grid.solidDistances();
  const double e = 0.5 * kSqrt3 * grid.h;
  double reach = 0.0;
  for (const Eigen::Vector4d& s : given) {
    const Eigen::Vector3d c = s.head<3>();
    grid.forEachNear(grid.cellBelow(c.array()), s.w() + e, 1, [&](std::size_t v) {
      if ((grid.centre(v) - c).norm() <= s.w() + e) reach = std::max(reach, to_solid[v] + 2.0 * e);
    });
  }
  return reach;
}

/** Marks covered the solid voxels whose cube lies inside a given sphere. */
void coverByGiven(Greedy& greedy, const std::vector<Eigen::Vector4d>& given) {
  for (const Eigen::Vector4d& s : given) {
    const Eigen::Vector3d c = s.head<3>();
    greedy.grid.forEachNear(greedy.grid.cellBelow(c.array()), s.w(), 1, [&](std::size_t w) {
      if (greedy.grid.solid(w) && greedy.farCorner(c, w) <= s.w()) greedy.covered[w] = 1;
    });
  }
}

}  // namespace

SphereCover coverSurface(const std::vector<Eigen::Vector3d>& vertices,
                         const std::vector<std::array<int, 3>>& triangles, double max_overestimate,
                         std::size_t max_voxels, const std::vector<Eigen::Vector4d>& given) {
  if (triangles.empty()) return {given, 0.0};
  const double h = max_overestimate / (kVoxelFraction * kSqrt3);
  VoxelGrid grid = gridAround(vertices, triangles, given, h, max_voxels);
  grid.classify(vertices, triangles);
  const std::vector<double> depth = grid.insideDepths();

  std::vector<std::size_t> order;
  double deepest = 0.0;
  for (std::size_t v = 0; v < grid.state.size(); ++v) {
    if (!grid.solid(v)) continue;
    order.push_back(v);
    deepest = std::max(deepest, depth[v]);
  }
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return depth[a] < depth[b]; });

  const double voxel_slack = kSqrt3 * h;  // solid voxels reach this far beyond the solid
  Greedy greedy{grid, depth, max_overestimate - voxel_slack, std::vector<char>(grid.state.size(), 0),
                0.5 * kSqrt3 * h};
  SphereCover cover{given, givenReach(grid, given)};
  coverByGiven(greedy, given);
  for (std::size_t v : order) {
    if (greedy.covered[v]) continue;
    const std::size_t u = greedy.bestCandidateFor(v, deepest);
    const double radius = greedy.place(u) * (1.0 + 1e-12);
    const Eigen::Vector3d c = grid.centre(u);
    cover.spheres.emplace_back(c.x(), c.y(), c.z(), radius);
    cover.overestimate = std::max(cover.overestimate, std::max(radius - depth[u], 0.0) + voxel_slack);
  }
  return cover;
}

SphereCover coverCapsule(double radius, double length, double overestimate) {
  // Spheres of radius R at spacing s cover the cylinder of radius r when (s/2)^2 + r^2 <= R^2.
  const double big = radius + overestimate;
  const double spacing = 2.0 * std::sqrt(big * big - radius * radius);
  const int gaps = std::max(1, static_cast<int>(std::ceil(length / spacing)));
  SphereCover cover;
  for (int i = 0; i <= gaps; ++i) {
    cover.spheres.emplace_back(0.0, 0.0, -0.5 * length + length * i / gaps, big);
  }
  cover.overestimate = overestimate;
  return cover;
}

}  // namespace varplan::spheres
