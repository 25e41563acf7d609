#include "convex_distance.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace varplan::planar_polygon {
namespace {

Point outwardNormal(const Point& from, const Point& to) {
  const Point edge = to - from;
  return Point(edge.y(), -edge.x()).normalized();  // right of the edge: outside a CCW polygon
}

/** Deepest separation of `other` along the edges of `poly`: max over edges of min over vertices. */
struct Axis {
  double separation = -std::numeric_limits<double>::infinity();
  Point normal = Point::Zero();
  Point origin = Point::Zero();
  Point vertex = Point::Zero();
};

Axis bestAxis(std::span<const Point> poly, std::span<const Point> other) {
  Axis best;
  const std::size_t n = poly.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Point& p = poly[i];
    const Point normal = outwardNormal(p, poly[(i + 1) % n]);
    double least = std::numeric_limits<double>::infinity();
    Point deepest = other[0];
    for (const Point& v : other) {
      const double s = normal.dot(v - p);
      if (s < least) {
        least = s;
        deepest = v;
      }
    }
    if (least > best.separation) best = {least, normal, p, deepest};
  }
  return best;
}

/** Closest vertex-of-one to edge-of-other pair, for separated convex polygons. */
void closestFeatures(std::span<const Point> verts, std::span<const Point> poly, bool verts_are_a,
                     double& best, ConvexDistance& out) {
  const std::size_t n = poly.size();
  for (const Point& v : verts) {
    for (std::size_t i = 0; i < n; ++i) {
      const Point c = closestOnSegment(v, poly[i], poly[(i + 1) % n]);
      const double d2 = (v - c).squaredNorm();
      if (d2 < best) {
        best = d2;
        out.point_a = verts_are_a ? v : c;
        out.point_b = verts_are_a ? c : v;
      }
    }
  }
}

}  // namespace

Point closestOnSegment(const Point& p, const Point& s0, const Point& s1) {
  const Point edge = s1 - s0;
  const double length2 = edge.squaredNorm();
  if (length2 <= 0.0) return s0;
  const double t = std::clamp(edge.dot(p - s0) / length2, 0.0, 1.0);
  return s0 + t * edge;
}

ConvexDistance convexDistance(std::span<const Point> a, std::span<const Point> b) {
  const Axis from_a = bestAxis(a, b);  // B's vertices against A's edges
  const Axis from_b = bestAxis(b, a);  // A's vertices against B's edges
  ConvexDistance out{};
  if (from_a.separation > 0.0 || from_b.separation > 0.0) {
    double best = std::numeric_limits<double>::infinity();
    closestFeatures(a, b, true, best, out);
    closestFeatures(b, a, false, best, out);
    out.distance = std::sqrt(best);
    const Point gap = out.point_a - out.point_b;
    out.normal = out.distance > 0.0
                     ? Point(gap / out.distance)
                     : (from_b.separation >= from_a.separation ? from_b.normal : Point(-from_a.normal));
    return out;
  }
  // Overlap: the penetration depth is the least overlap over all edge normals.
  if (from_b.separation >= from_a.separation) {
    out.distance = from_b.separation;
    out.normal = from_b.normal;
    out.point_a = from_b.vertex;
    out.point_b = from_b.vertex - from_b.separation * from_b.normal;  // foot on B's edge line
  } else {
    out.distance = from_a.separation;
    out.normal = -from_a.normal;
    out.point_b = from_a.vertex;
    out.point_a = from_a.vertex - from_a.separation * from_a.normal;  // foot on A's edge line
  }
  return out;
}

ConvexDistance distanceToBoundsExterior(std::span<const Point> a, const Point& lo, const Point& hi) {
  ConvexDistance out{};
  out.distance = std::numeric_limits<double>::infinity();
  for (const Point& v : a) {
    const double gaps[4] = {v.x() - lo.x(), hi.x() - v.x(), v.y() - lo.y(), hi.y() - v.y()};
    const Point normals[4] = {Point(1, 0), Point(-1, 0), Point(0, 1), Point(0, -1)};
    for (int k = 0; k < 4; ++k) {
      if (gaps[k] < out.distance) {
        out.distance = gaps[k];
        out.normal = normals[k];
        out.point_a = v;
        out.point_b = v - gaps[k] * normals[k];  // foot on the wall
      }
    }
  }
  return out;
}

}  // namespace varplan::planar_polygon
