#include "scanned_hull_shape.h"

#include <limits>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace varplan::bullet_backend {
namespace {

/** The dot product in btVector3::dot's order of operations, so the same bits. */
inline double dotAt(double x, double y, double z, const btVector3& d) {
  return x * d.x() + y * d.y() + z * d.z();
}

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

}  // namespace

ScannedHullShape::ScannedHullShape(const std::vector<btVector3>& points) {
  for (const btVector3& p : points) {
    addPoint(p, false);
    x_.push_back(p.x());
    y_.push_back(p.y());
    z_.push_back(p.z());
  }
  recalcLocalAabb();
  m_shapeType = CUSTOM_CONVEX_SHAPE_TYPE;
}

int ScannedHullShape::supportIndex(const btVector3& d) const {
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
    const double dot = dotAt(x_[std::size_t(i)], y_[std::size_t(i)], z_[std::size_t(i)], d);
    if (dot > best) {
      best = dot;
      best_index = i;
    }
  }
  return best_index < 0 ? 0 : best_index;
}

btVector3 ScannedHullShape::localGetSupportingVertexWithoutMargin(const btVector3& direction) const {
  if (x_.empty()) return btVector3(0, 0, 0);
  return getUnscaledPoints()[supportIndex(direction * getLocalScaling())] * getLocalScaling();
}

}  // namespace varplan::bullet_backend
