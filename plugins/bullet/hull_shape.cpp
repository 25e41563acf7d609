#include "hull_shape.h"

#include <LinearMath/btConvexHullComputer.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace varplan::bullet_backend {
namespace {

// Below this many vertices the scan is as quick as a climb.
constexpr std::size_t kClimbFrom = 48;
// The climb starts from the extreme vertex along the centre of the direction's cell on a cube
// map of kCells by kCells cells a face: a step or two from the answer.
constexpr int kCells = 8;
// Directions along which a new graph's climb must reach the scan's largest dot product,
// and how near (relative to the hull's size). Bullet's hull computer quantises the points,
// so the graph is that of a polytope within about 1e-5 m of the hull: on the Panda's links a
// climb along 100,000 random directions stops at most 6.8e-11 m short (link6; the HullShape
// tests print it).
constexpr int kGraphChecks = 64;
constexpr double kClimbSlack = 1e-6;

#if defined(__SSE2__)
/** Two SSE2 lanes of a scan: each holds the first largest dot product of its indices. */
struct LaneBest {
  __m128d value = _mm_set1_pd(-std::numeric_limits<double>::infinity());
  __m128d index = _mm_set1_pd(-1.0);
  void take(__m128d dot, __m128d at) {
    const __m128d larger = _mm_cmpgt_pd(dot, value);
    value = _mm_or_pd(_mm_and_pd(larger, dot), _mm_andnot_pd(larger, value));
    index = _mm_or_pd(_mm_and_pd(larger, at), _mm_andnot_pd(larger, index));
  }
};
#endif

/** The bin of t in [-1, 1] among kCells (the first for NaN). */
int binOf(double t) {
  const double at = (t + 1.0) * (0.5 * kCells);
  return at >= 1.0 ? (at < kCells ? int(at) : kCells - 1) : 0;
}

/** The direction through the centre of a cell of the cube map. */
btVector3 cellCentre(int cell) {
  const int face = cell / (kCells * kCells), u = cell / kCells % kCells, v = cell % kCells;
  btVector3 d;
  const int axis = face / 2;
  d[axis] = face % 2 == 0 ? 1.0 : -1.0;
  d[(axis + 1) % 3] = -1.0 + (u + 0.5) * 2.0 / kCells;
  d[(axis + 2) % 3] = -1.0 + (v + 0.5) * 2.0 / kCells;
  return d;
}

}  // namespace

/** The cell of the cube map that direction d passes through (0 for a zero d). */
int HullShape::cellOf(const btVector3& d) {
  const double ax = std::abs(d.x()), ay = std::abs(d.y()), az = std::abs(d.z());
  const int axis = ax >= ay && ax >= az ? 0 : (ay >= az ? 1 : 2);
  const double m = std::abs(d[axis]);
  if (!(m > 0.0)) return 0;
  const double inverse = 1.0 / m;
  const int face = 2 * axis + (d[axis] < 0.0 ? 1 : 0);
  return (face * kCells + binOf(d[(axis + 1) % 3] * inverse)) * kCells + binOf(d[(axis + 2) % 3] * inverse);
}

HullShape::HullShape(const std::vector<btVector3>& points) {
  for (const btVector3& p : points) {
    addPoint(p, false);
    x_.push_back(p.x());
    y_.push_back(p.y());
    z_.push_back(p.z());
  }
  recalcLocalAabb();
  m_shapeType = CUSTOM_CONVEX_SHAPE_TYPE;
  if (points.size() >= kClimbFrom) buildGraph(points);
}

void HullShape::buildGraph(const std::vector<btVector3>& points) {
  btConvexHullComputer hull;
  hull.compute(&points[0].x(), int(sizeof(btVector3)), int(points.size()), 0.0, 0.0);
  std::vector<std::vector<int>> adjacent(points.size());
  for (int e = 0; e < hull.edges.size(); ++e) {
    const btConvexHullComputer::Edge& edge = hull.edges[e];
    adjacent[std::size_t(hull.original_vertex_index[edge.getSourceVertex()])].push_back(
        hull.original_vertex_index[edge.getTargetVertex()]);
  }
  first_neighbor_.push_back(0);
  for (const std::vector<int>& list : adjacent) {
    neighbors_.insert(neighbors_.end(), list.begin(), list.end());
    first_neighbor_.push_back(int(neighbors_.size()));
  }
  for (int cell = 0; cell < 6 * kCells * kCells; ++cell)
    start_of_cell_.push_back(graphExtreme(cellCentre(cell)));
  auto extent = [](const std::vector<double>& c) {
    const auto [lo, hi] = std::minmax_element(c.begin(), c.end());
    return *hi - *lo;
  };
  const double size = btVector3(extent(x_), extent(y_), extent(z_)).length();
  if (!climbAgreesWithScan(size)) {  // a graph that misses a vertex: GJK scans, no graph kept
    first_neighbor_.clear();
    neighbors_.clear();
    start_of_cell_.clear();
  }
}

/** The vertex of the graph (not every point is one) of the largest dot product with d. */
int HullShape::graphExtreme(const btVector3& d) const {
  int best = -1;
  for (int i = 0; i + 1 < int(first_neighbor_.size()); ++i) {
    const bool in_graph = first_neighbor_[std::size_t(i) + 1] > first_neighbor_[std::size_t(i)];
    if (in_graph && (best < 0 || dot(i, d) > dot(best, d))) best = i;
  }
  return std::max(best, 0);
}

/** Whether the climb reaches the scan's largest dot product, within kClimbSlack of the hull's
 *  size, along fixed unit directions. */
bool HullShape::climbAgreesWithScan(double size) const {
  std::mt19937 rng(1);
  std::normal_distribution<double> normal;
  const double slack = kClimbSlack * size;
  for (int k = 0; k < kGraphChecks; ++k) {
    const btVector3 d = btVector3(normal(rng), normal(rng), normal(rng)).normalized();
    if (dot(climbIndex(d), d) < dot(supportIndex(d), d) - slack) return false;
  }
  return true;
}

int HullShape::climbIndex(const btVector3& d) const {
  return climb(d, nullptr);
}

int HullShape::climbReads(const btVector3& d) const {
  int reads = 0;
  climb(d, &reads);
  return reads;
}

int HullShape::climb(const btVector3& d, int* reads) const {
  if (!climbs()) {
    if (reads) *reads = int(x_.size());
    return supportIndex(d);
  }
  int at = start_of_cell_[std::size_t(cellOf(d))];
  double best = dot(at, d);
  if (reads) *reads = 1;
  for (int from = -1; from != at;) {  // to a neighbour of larger dot product while there is one
    from = at;
    const int begin = first_neighbor_[std::size_t(from)], end = first_neighbor_[std::size_t(from) + 1];
    if (reads) *reads += end - begin;
    for (int j = begin; j < end; ++j) {
      const int next = neighbors_[std::size_t(j)];
      const double value = dot(next, d);
      if (value > best) best = value, at = next;
    }
  }
  return at;
}

int HullShape::supportIndex(const btVector3& d) const {
  const int n = int(x_.size());
  double best = -std::numeric_limits<double>::infinity();
  int best_index = -1;
  int i = 0;
#if defined(__SSE2__)
  const __m128d dx = _mm_set1_pd(d.x()), dy = _mm_set1_pd(d.y()), dz = _mm_set1_pd(d.z());
  auto dots = [&](int at) {
    const __m128d xy = _mm_add_pd(_mm_mul_pd(_mm_loadu_pd(&x_[std::size_t(at)]), dx),
                                  _mm_mul_pd(_mm_loadu_pd(&y_[std::size_t(at)]), dy));
    return _mm_add_pd(xy, _mm_mul_pd(_mm_loadu_pd(&z_[std::size_t(at)]), dz));
  };
  LaneBest even, odd;  // indices 4k, 4k+1 and 4k+2, 4k+3: two independent chains
  __m128d at = _mm_set_pd(1.0, 0.0);
  const __m128d two = _mm_set1_pd(2.0), four = _mm_set1_pd(4.0);
  for (; i + 4 <= n; i += 4, at = _mm_add_pd(at, four)) {
    even.take(dots(i), at);
    odd.take(dots(i + 2), _mm_add_pd(at, two));
  }
  double values[4], indices[4];
  _mm_storeu_pd(values, even.value);
  _mm_storeu_pd(values + 2, odd.value);
  _mm_storeu_pd(indices, even.index);
  _mm_storeu_pd(indices + 2, odd.index);
  for (int lane = 0; lane < 4; ++lane) {  // the largest; of equal ones the first index
    if (indices[lane] < 0.0) continue;
    if (values[lane] > best || (values[lane] == best && int(indices[lane]) < best_index)) {
      best = values[lane];
      best_index = int(indices[lane]);
    }
  }
#endif
  for (; i < n; ++i) {  // the rest (or all, without SSE2): later indices win only if larger
    const double value = dot(i, d);
    if (value > best) {
      best = value;
      best_index = i;
    }
  }
  return best_index < 0 ? 0 : best_index;
}

btVector3 HullShape::localGetSupportingVertexWithoutMargin(const btVector3& direction) const {
  if (x_.empty()) return btVector3(0, 0, 0);
  return getUnscaledPoints()[climbIndex(direction * getLocalScaling())] * getLocalScaling();
}

btVector3 HullShape::scannedSupport(const btVector3& direction) const {
  if (x_.empty()) return btVector3(0, 0, 0);
  return getUnscaledPoints()[supportIndex(direction * getLocalScaling())] * getLocalScaling();
}

}  // namespace varplan::bullet_backend
