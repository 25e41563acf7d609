#include "varplan/kit/planar/planar_geometry.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace varplan::planar {
namespace {

double cross(const Point& o, const Point& a, const Point& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

bool onSegment(const Point& a, const Point& b, const Point& p) {
  return std::min(a.x(), b.x()) <= p.x() && p.x() <= std::max(a.x(), b.x()) &&
         std::min(a.y(), b.y()) <= p.y() && p.y() <= std::max(a.y(), b.y());
}

int sign(double v) {
  return (v > 0.0) - (v < 0.0);
}

/** Point strictly inside or on the boundary of the counter-clockwise triangle (a, b, c). */
bool inTriangle(const Point& p, const Point& a, const Point& b, const Point& c) {
  return cross(a, b, p) >= 0.0 && cross(b, c, p) >= 0.0 && cross(c, a, p) >= 0.0;
}

using IndexPolygon = std::vector<int>;

IndexPolygon mergeAlong(const IndexPolygon& x, std::size_t ix, const IndexPolygon& y, std::size_t iy) {
  // x has edge (x[ix], x[ix+1]); y has the same edge reversed at (y[iy], y[iy+1]).
  IndexPolygon merged;
  const std::size_t nx = x.size(), ny = y.size();
  for (std::size_t k = 0; k < nx; ++k) merged.push_back(x[(ix + 1 + k) % nx]);  // from x[ix+1] round to x[ix]
  merged.pop_back();                                                            // x[ix] comes again from y
  for (std::size_t k = 0; k + 1 < ny; ++k)
    merged.push_back(y[(iy + 1 + k) % ny]);  // y[iy+1]=x[ix] .. before y[iy]
  return merged;
}

}  // namespace

double signedArea(const std::vector<Point>& polygon) {
  double twice = 0.0;
  for (std::size_t i = 0, n = polygon.size(); i < n; ++i) {
    const Point& a = polygon[i];
    const Point& b = polygon[(i + 1) % n];
    twice += a.x() * b.y() - b.x() * a.y();
  }
  return 0.5 * twice;
}

bool segmentsIntersect(const Point& a, const Point& b, const Point& c, const Point& d) {
  const int d1 = sign(cross(c, d, a)), d2 = sign(cross(c, d, b));
  const int d3 = sign(cross(a, b, c)), d4 = sign(cross(a, b, d));
  if (d1 * d2 < 0 && d3 * d4 < 0) return true;
  return (d1 == 0 && onSegment(c, d, a)) || (d2 == 0 && onSegment(c, d, b)) ||
         (d3 == 0 && onSegment(a, b, c)) || (d4 == 0 && onSegment(a, b, d));
}

std::optional<std::string> simplePolygonDefect(const std::vector<Point>& polygon) {
  const std::size_t n = polygon.size();
  if (n < 3) return "a polygon needs at least 3 vertices, got " + std::to_string(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (!polygon[i].allFinite()) return "vertex " + std::to_string(i) + " is not finite";
  }
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      if (polygon[i] == polygon[j]) {
        return "vertices " + std::to_string(i) + " and " + std::to_string(j) + " coincide";
      }
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      const bool adjacent = j == i + 1 || (i == 0 && j == n - 1);
      if (adjacent) continue;
      if (segmentsIntersect(polygon[i], polygon[(i + 1) % n], polygon[j], polygon[(j + 1) % n])) {
        std::ostringstream message;
        message << "the polygon is not simple: edge " << i << " crosses edge " << j;
        return message.str();
      }
    }
  }
  const double scale = [&] {
    double s = 0.0;
    for (const Point& p : polygon) s = std::max(s, p.cwiseAbs().maxCoeff());
    return std::max(s, 1.0);
  }();
  if (std::abs(signedArea(polygon)) <= 1e-12 * scale * scale) return "the polygon has zero area (degenerate)";
  return std::nullopt;
}

bool isConvex(const std::vector<Point>& polygon) {
  const std::size_t n = polygon.size();
  int orientation = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const int s = sign(cross(polygon[i], polygon[(i + 1) % n], polygon[(i + 2) % n]));
    if (s == 0) continue;
    if (orientation == 0) orientation = s;
    if (s != orientation) return false;
  }
  return true;
}

namespace {

std::vector<std::array<int, 3>> triangulateIndices(const std::vector<Point>& v) {
  std::vector<int> remaining(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) remaining[i] = static_cast<int>(i);
  std::vector<std::array<int, 3>> triangles;
  std::size_t guard = 0;
  while (remaining.size() > 3) {
    const std::size_t n = remaining.size();
    bool clipped = false;
    for (std::size_t k = 0; k < n && !clipped; ++k) {
      const int p = remaining[(k + n - 1) % n], i = remaining[k], q = remaining[(k + 1) % n];
      const double turn = cross(v[p], v[i], v[q]);
      if (turn < 0.0) continue;  // reflex vertex
      bool empty = true;
      for (int r : remaining) {
        if (r == p || r == i || r == q) continue;
        if (inTriangle(v[r], v[p], v[i], v[q])) {
          empty = false;
          break;
        }
      }
      if (!empty) continue;
      if (turn > 0.0) triangles.push_back({p, i, q});  // a collinear vertex is dropped
      remaining.erase(remaining.begin() + static_cast<std::ptrdiff_t>(k));
      clipped = true;
    }
    if (!clipped || ++guard > 4 * v.size()) {
      throw std::invalid_argument("triangulate: no ear found (polygon not simple?)");
    }
  }
  if (cross(v[remaining[0]], v[remaining[1]], v[remaining[2]]) > 0.0) {
    triangles.push_back({remaining[0], remaining[1], remaining[2]});
  }
  return triangles;
}

std::vector<Point> counterClockwise(const std::vector<Point>& polygon) {
  std::vector<Point> v = polygon;
  if (signedArea(v) < 0.0) std::reverse(v.begin(), v.end());
  return v;
}

}  // namespace

std::vector<Triangle> triangulate(const std::vector<Point>& polygon) {
  const std::vector<Point> v = counterClockwise(polygon);
  std::vector<Triangle> out;
  for (const auto& t : triangulateIndices(v)) out.push_back({v[t[0]], v[t[1]], v[t[2]]});
  return out;
}

std::vector<std::vector<Point>> convexDecomposition(const std::vector<Point>& polygon) {
  const std::vector<Point> v = counterClockwise(polygon);
  if (isConvex(v)) return {v};
  std::vector<IndexPolygon> pieces;
  for (const auto& t : triangulateIndices(v)) pieces.push_back({t[0], t[1], t[2]});
  auto toPoints = [&v](const IndexPolygon& piece) {
    std::vector<Point> points;
    for (int index : piece) points.push_back(v[index]);
    return points;
  };
  bool merged = true;
  while (merged) {
    merged = false;
    for (std::size_t a = 0; a < pieces.size() && !merged; ++a) {
      for (std::size_t b = a + 1; b < pieces.size() && !merged; ++b) {
        const IndexPolygon& x = pieces[a];
        const IndexPolygon& y = pieces[b];
        for (std::size_t ix = 0; ix < x.size() && !merged; ++ix) {
          for (std::size_t iy = 0; iy < y.size() && !merged; ++iy) {
            if (x[ix] != y[(iy + 1) % y.size()] || x[(ix + 1) % x.size()] != y[iy]) continue;
            IndexPolygon candidate = mergeAlong(x, ix, y, iy);
            if (!isConvex(toPoints(candidate))) continue;
            pieces[a] = std::move(candidate);
            pieces.erase(pieces.begin() + static_cast<std::ptrdiff_t>(b));
            merged = true;
          }
        }
      }
    }
  }
  std::vector<std::vector<Point>> out;
  for (const IndexPolygon& piece : pieces) out.push_back(toPoints(piece));
  return out;
}

}  // namespace varplan::planar
