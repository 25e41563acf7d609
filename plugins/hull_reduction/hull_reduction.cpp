#include "hull_reduction.h"

#include <algorithm>
#include <limits>
#include <queue>
#include <utility>

namespace varplan::hull {
namespace {

/** The kept vertices, in the order kept, and which of the input they are. */
class Kept {
 public:
  Kept(const std::vector<Eigen::Vector3d>& all, KeptHull& hull)
      : all_(all), kept_(all.size(), false), hull_(hull) {}

  void keep(std::size_t i) {
    if (kept_[i]) return;
    kept_[i] = true;
    hull_.add(all_[i]);
    vertices_.push_back(all_[i]);
  }
  bool kept(std::size_t i) const { return kept_[i]; }
  const std::vector<Eigen::Vector3d>& vertices() const { return vertices_; }
  double distanceFrom(std::size_t i) const { return hull_.distanceFrom(all_[i]); }

 private:
  const std::vector<Eigen::Vector3d>& all_;
  std::vector<bool> kept_;
  std::vector<Eigen::Vector3d> vertices_;
  KeptHull& hull_;
};

void keepAxisExtremes(const std::vector<Eigen::Vector3d>& hull, Kept& kept) {
  for (int axis = 0; axis < 3; ++axis) {
    const auto [lo, hi] = std::minmax_element(
        hull.begin(), hull.end(), [axis](const auto& a, const auto& b) { return a[axis] < b[axis]; });
    kept.keep(std::size_t(lo - hull.begin()));
    kept.keep(std::size_t(hi - hull.begin()));
  }
}

}  // namespace

ReducedHull reduceHull(const std::vector<Eigen::Vector3d>& hull, double tolerance, KeptHull& kept_hull) {
  if (hull.size() <= 4 || !(tolerance > 0.0)) return {hull, 0.0};
  Kept kept(hull, kept_hull);
  keepAxisExtremes(hull, kept);
  // Lazy greedy: a vertex's distance to the kept hull only falls as vertices are kept, so
  // a stale bound at the top of the queue is recomputed, and one still at the top after
  // that is the farthest of all.
  std::priority_queue<std::pair<double, std::size_t>> bounds;
  for (std::size_t i = 0; i < hull.size(); ++i) {
    if (!kept.kept(i)) bounds.emplace(std::numeric_limits<double>::infinity(), i);
  }
  while (!bounds.empty()) {
    const std::size_t i = bounds.top().second;
    bounds.pop();
    const double distance = kept.distanceFrom(i);
    if (!bounds.empty() && distance < bounds.top().first) {
      bounds.emplace(distance, i);
      continue;
    }
    if (distance <= tolerance && kept.vertices().size() >= 4) return {kept.vertices(), distance};
    kept.keep(i);
  }
  return {kept.vertices(), 0.0};
}

}  // namespace varplan::hull
