#include "varplan/kit/spatial/penetration_depth.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <tuple>
#include <vector>

namespace varplan {
namespace {

/** A point of the Minkowski difference a - b with the points of a and b it came from. */
struct Vertex {
  Eigen::Vector3d w, a, b;
};

class MinkowskiDifference {
 public:
  MinkowskiDifference(const SupportMap& a, const SupportMap& b) : a_(a), b_(b) {}
  /** Support maps get unit directions: FCL's scale sphere and capsule radii by the length. */
  Vertex support(const Eigen::Vector3d& direction) const {
    const Eigen::Vector3d unit = direction.normalized();
    Vertex v{Eigen::Vector3d::Zero(), a_(unit), b_(-unit)};
    v.w = v.a - v.b;
    return v;
  }

 private:
  const SupportMap& a_;
  const SupportMap& b_;
};

using Simplex = std::vector<Vertex>;

/** The parameter t of the point a + t (b - a) of the line through a and b nearest the origin. */
double nearestParameter(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d edge = b - a;
  return -a.dot(edge) / std::max(edge.squaredNorm(), std::numeric_limits<double>::min());
}

/** Keeps the vertices of the feature of segment (s[0], s[1]) nearest the origin; returns
 *  the nearest point. */
Eigen::Vector3d reduceSegment(Simplex& s) {
  const Eigen::Vector3d edge = s[1].w - s[0].w;
  const double t = nearestParameter(s[0].w, s[1].w);
  if (t <= 0.0) s = {s[0]};
  if (t >= 1.0) s = {s[1]};
  return t <= 0.0 || t >= 1.0 ? s[0].w : Eigen::Vector3d(s[0].w + t * edge);
}

/** Barycentric weights of the point of triangle (a, b, c) nearest the origin, by Voronoi
 *  regions (Ericson, Real-Time Collision Detection 5.1.5). */
Eigen::Vector3d nearestWeights(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a;
  const double d1 = -ab.dot(a), d2 = -ac.dot(a), d3 = -ab.dot(b), d4 = -ac.dot(b);
  const double d5 = -ab.dot(c), d6 = -ac.dot(c);
  if (d1 <= 0.0 && d2 <= 0.0) return {1.0, 0.0, 0.0};
  if (d3 >= 0.0 && d4 <= d3) return {0.0, 1.0, 0.0};
  if (d6 >= 0.0 && d5 <= d6) return {0.0, 0.0, 1.0};
  const double vc = d1 * d4 - d3 * d2, vb = d5 * d2 - d1 * d6, va = d3 * d6 - d5 * d4;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    const double t = d1 / (d1 - d3);
    return {1.0 - t, t, 0.0};
  }
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    const double t = d2 / (d2 - d6);
    return {1.0 - t, 0.0, t};
  }
  if (va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0) {
    const double t = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return {0.0, 1.0 - t, t};
  }
  const double scale = 1.0 / (va + vb + vc);
  return {1.0 - (vb + vc) * scale, vb * scale, vc * scale};
}

/** The same for triangle (s[0], s[1], s[2]). */
Eigen::Vector3d reduceTriangle(Simplex& s) {
  const Eigen::Vector3d weights = nearestWeights(s[0].w, s[1].w, s[2].w);
  Simplex kept;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < 3; ++i) {
    if (weights[Eigen::Index(i)] <= 0.0) continue;
    kept.push_back(s[i]);
    point += weights[Eigen::Index(i)] * s[i].w;
  }
  s = kept;
  return point;
}

double volume(const Simplex& s) {
  return std::abs((s[1].w - s[0].w).cross(s[2].w - s[0].w).dot(s[3].w - s[0].w));
}

/** The same for a tetrahedron; a zero vector and the whole simplex where it holds the origin. */
Eigen::Vector3d reduceTetrahedron(Simplex& s) {
  static constexpr std::array<std::array<int, 4>, 4> kFaces{
      {{0, 1, 2, 3}, {0, 3, 1, 2}, {0, 2, 3, 1}, {1, 3, 2, 0}}};
  double longest = 0.0;
  for (std::size_t i = 1; i < 4; ++i) longest = std::max(longest, (s[i].w - s[0].w).norm());
  const bool flat = volume(s) <= 1e-12 * longest * longest * longest;
  double best = std::numeric_limits<double>::infinity();
  Simplex kept = s;
  Eigen::Vector3d nearest = Eigen::Vector3d::Zero();
  for (const auto& f : kFaces) {
    const Eigen::Vector3d& p = s[std::size_t(f[0])].w;
    const Eigen::Vector3d n = (s[std::size_t(f[1])].w - p).cross(s[std::size_t(f[2])].w - p);
    // The origin beyond this face, seen from the opposite vertex; a flat tetrahedron's
    // faces are all looked at.
    if (!flat && (-p).dot(n) * (s[std::size_t(f[3])].w - p).dot(n) >= 0.0) continue;
    Simplex face{s[std::size_t(f[0])], s[std::size_t(f[1])], s[std::size_t(f[2])]};
    const Eigen::Vector3d point = reduceTriangle(face);
    if (point.squaredNorm() < best) {
      best = point.squaredNorm();
      nearest = point;
      kept = face;
    }
  }
  s = kept;
  return nearest;
}

Eigen::Vector3d reduce(Simplex& s) {
  switch (s.size()) {
    case 1: return s[0].w;
    case 2: return reduceSegment(s);
    case 3: return reduceTriangle(s);
    default: return reduceTetrahedron(s);
  }
}

/** What GJK found: the origin inside the simplex, or the simplex's point nearest it. */
struct GjkOutcome {
  bool inside = false;
  Simplex simplex;
  Eigen::Vector3d nearest = Eigen::Vector3d::Zero();
  double scale = 0.0;  // the largest support point seen: the size rounding is relative to
};

/** GJK: grows a simplex of the difference towards the origin until it holds it (within
 *  1e-12 of the scale), a separating direction turns up or the nearest point stops moving. */
GjkOutcome gjk(const MinkowskiDifference& difference) {
  GjkOutcome out;
  out.simplex = {difference.support(Eigen::Vector3d::UnitX())};
  out.nearest = out.simplex[0].w;
  out.scale = std::max(1e-300, out.nearest.norm());
  for (int iteration = 0; iteration < 128; ++iteration) {
    const Eigen::Vector3d& v = out.nearest;
    if (v.norm() <= 1e-12 * out.scale) break;
    const Vertex w = difference.support(-v);
    out.scale = std::max(out.scale, w.w.norm());
    if (v.squaredNorm() - v.dot(w.w) <= 1e-14 * v.squaredNorm()) return out;  // converged apart
    Simplex grown = out.simplex;
    grown.push_back(w);
    const Eigen::Vector3d next = reduce(grown);
    // reduce keeps four vertices only where they hold the origin (and are not flat).
    if (grown.size() == 4) {
      out.simplex = grown;
      out.nearest = next;
      break;
    }
    if (next.squaredNorm() >= v.squaredNorm()) return out;  // rounding: no progress
    out.simplex = grown;
    out.nearest = next;
  }
  out.inside = out.simplex.size() == 4 || out.nearest.norm() <= 1e-12 * out.scale;
  return out;
}

/** The points of a and b behind the nearest point of a simplex of at most three vertices. */
std::pair<Eigen::Vector3d, Eigen::Vector3d> witnesses(const Simplex& s) {
  Eigen::Vector3d weights(1.0, 0.0, 0.0);
  if (s.size() == 2) {
    const double t = std::clamp(nearestParameter(s[0].w, s[1].w), 0.0, 1.0);
    weights = {1.0 - t, t, 0.0};
  } else if (s.size() == 3) {
    weights = nearestWeights(s[0].w, s[1].w, s[2].w);
  }
  std::pair<Eigen::Vector3d, Eigen::Vector3d> out{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  for (std::size_t i = 0; i < s.size() && i < 3; ++i) {
    out.first += weights[Eigen::Index(i)] * s[i].a;
    out.second += weights[Eigen::Index(i)] * s[i].b;
  }
  return out;
}

/** Directions to look along for the vertex that turns a degenerate simplex into a solid one. */
std::vector<Eigen::Vector3d> widening(const Simplex& s) {
  std::vector<Eigen::Vector3d> out;
  if (s.size() == 1) {
    for (int axis = 0; axis < 3; ++axis) out.push_back(Eigen::Vector3d::Unit(axis));
  } else if (s.size() == 2) {
    const Eigen::Vector3d edge = s[1].w - s[0].w;
    Eigen::Index least = 0;
    edge.cwiseAbs().minCoeff(&least);
    const Eigen::Vector3d side = edge.cross(Eigen::Vector3d::Unit(least)).normalized();
    out = {side, edge.normalized().cross(side)};
  } else {
    out = {(s[1].w - s[0].w).cross(s[2].w - s[0].w).normalized()};
  }
  const std::size_t n = out.size();
  for (std::size_t i = 0; i < n; ++i) out.push_back(-out[i]);
  return out;
}

/** The size of a simplex relative to `scale`: length, area or volume over scale's power. */
double relativeSize(const Simplex& s, double scale) {
  if (s.size() == 2) return (s[1].w - s[0].w).norm() / scale;
  if (s.size() == 3) return (s[1].w - s[0].w).cross(s[2].w - s[0].w).norm() / (scale * scale);
  return volume(s) / (scale * scale * scale);
}

/** Grows a simplex that touches the origin into a tetrahedron of nonzero volume. */
bool widenToTetrahedron(const MinkowskiDifference& difference, Simplex& s, double scale) {
  while (s.size() < 4) {
    bool grown = false;
    for (const Eigen::Vector3d& direction : widening(s)) {
      Simplex trial = s;
      trial.push_back(difference.support(direction));
      if (relativeSize(trial, scale) > 1e-9) {
        s = trial;
        grown = true;
        break;
      }
    }
    if (!grown) return false;
  }
  return true;
}

struct Face {
  std::array<int, 3> v;
  Eigen::Vector3d normal;   // outward, unit
  Eigen::Vector3d weights;  // of the face's point nearest the origin
  // Of the origin from the triangle (not its plane: a sliver's normal is too rough to
  // place it); +inf where degenerate.
  double distance;
  /** Where to look for the next support point: towards the nearest point, or along the
   *  normal where the origin touches the face. */
  Eigen::Vector3d direction;
};

/** The expanding polytope: faces around the origin, pushed out towards the difference's
 *  boundary one support point at a time. */
class ExpandingPolytope {
 public:
  ExpandingPolytope(const MinkowskiDifference& difference, const Simplex& tetrahedron)
      : difference_(difference), vertices_(tetrahedron) {
    const Eigen::Vector3d centre = (vertices_[0].w + vertices_[1].w + vertices_[2].w + vertices_[3].w) / 4.0;
    for (const std::array<int, 3>& f :
         std::array<std::array<int, 3>, 4>{{{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}}}) {
      Face face = makeFace(f[0], f[1], f[2]);
      if (face.normal.dot(vertices_[std::size_t(f[0])].w - centre) < 0.0) face = makeFace(f[0], f[2], f[1]);
      faces_.push_back(face);
    }
  }

  /** Expands until the nearest face is within `tolerance` of the boundary or the
   *  iterations run out; the nearest face then. */
  const Face& expand(double tolerance, int max_iterations) {
    for (int iteration = 0; iteration < max_iterations; ++iteration) {
      const Face nearest = faces_[nearestFace()];
      const Vertex w = difference_.support(nearest.direction);
      if (w.w.dot(nearest.direction) - nearest.distance <= tolerance) break;
      vertices_.push_back(w);
      addApex(int(vertices_.size()) - 1, nearestFace());
    }
    return faces_[nearestFace()];
  }

  const Vertex& vertex(int i) const { return vertices_[std::size_t(i)]; }

 private:
  Face makeFace(int i, int j, int k) const {
    const Eigen::Vector3d &p = vertices_[std::size_t(i)].w, &q = vertices_[std::size_t(j)].w,
                          &r = vertices_[std::size_t(k)].w;
    Eigen::Vector3d n = (q - p).cross(r - p);
    const double length = n.norm();
    const double inf = std::numeric_limits<double>::infinity();
    if (!(length > 0.0))
      return {{i, j, k}, Eigen::Vector3d::UnitX(), Eigen::Vector3d(1, 0, 0), inf, Eigen::Vector3d::UnitX()};
    n /= length;
    const Eigen::Vector3d weights = nearestWeights(p, q, r);
    const Eigen::Vector3d nearest = weights.x() * p + weights.y() * q + weights.z() * r;
    const double distance = nearest.norm();
    const bool touching = distance <= 1e-12 * std::max({p.norm(), q.norm(), r.norm()});
    return {{i, j, k}, n, weights, distance, touching ? n : Eigen::Vector3d(nearest / distance)};
  }

  std::size_t nearestFace() const {
    std::size_t best = 0;
    for (std::size_t f = 1; f < faces_.size(); ++f) {
      if (faces_[f].distance < faces_[best].distance) best = f;
    }
    return best;
  }

  /** The face across each directed edge: keys (from, to) sorted, for the twin lookup. */
  std::vector<std::pair<std::array<int, 2>, std::size_t>> edgeFaces() const {
    std::vector<std::pair<std::array<int, 2>, std::size_t>> out;
    for (std::size_t f = 0; f < faces_.size(); ++f) {
      for (std::size_t e = 0; e < 3; ++e) out.push_back({{faces_[f].v[e], faces_[f].v[(e + 1) % 3]}, f});
    }
    std::sort(out.begin(), out.end());
    return out;
  }

  bool sees(const Face& face, const Eigen::Vector3d& w) const {
    return std::isfinite(face.distance) && face.normal.dot(w - vertices_[std::size_t(face.v[0])].w) > 0.0;
  }

  /** Replaces the faces the new vertex sees, grown from the nearest one across edges, by a
   *  cone from it to their horizon (a region grown this way keeps the hull closed where
   *  rounding makes a far face seem to see it). */
  void addApex(int apex, std::size_t nearest) {
    const Eigen::Vector3d& w = vertices_[std::size_t(apex)].w;
    const auto edges = edgeFaces();
    std::vector<char> removed(faces_.size(), 0);
    std::vector<std::size_t> stack{nearest};
    std::vector<std::array<int, 2>> horizon;
    removed[nearest] = 1;
    while (!stack.empty()) {
      const Face face = faces_[stack.back()];
      stack.pop_back();
      for (std::size_t e = 0; e < 3; ++e) {
        const std::array<int, 2> edge{face.v[e], face.v[(e + 1) % 3]};
        const std::array<int, 2> reverse{edge[1], edge[0]};
        const auto twin = std::lower_bound(edges.begin(), edges.end(), std::pair{reverse, std::size_t(0)});
        const bool paired = twin != edges.end() && twin->first == reverse;
        if (paired && removed[twin->second]) continue;
        if (paired && sees(faces_[twin->second], w)) {
          const std::size_t other = twin->second;
          removed[other] = 1;
          stack.push_back(other);
        } else {
          horizon.push_back(edge);
        }
      }
    }
    std::vector<Face> kept;
    for (std::size_t f = 0; f < faces_.size(); ++f) {
      if (!removed[f]) kept.push_back(faces_[f]);
    }
    for (const std::array<int, 2>& edge : horizon) kept.push_back(makeFace(edge[0], edge[1], apex));
    faces_ = std::move(kept);
  }

  const MinkowskiDifference& difference_;
  Simplex vertices_;
  std::vector<Face> faces_;
};

/** The penetration of overlapping cores by the expanding polytope, from GJK's simplex. */
std::optional<Penetration> corePenetration(const MinkowskiDifference& difference, GjkOutcome gjk_outcome,
                                           double tolerance, int max_iterations) {
  if (!widenToTetrahedron(difference, gjk_outcome.simplex, gjk_outcome.scale)) {
    // Flat cores (two segments in one plane, two points) holding the origin: no depth of
    // their own, out of the flat along its normal; the radii give the depth.
    Penetration out;
    std::tie(out.point_a, out.point_b) = witnesses(gjk_outcome.simplex);
    out.normal = widening(gjk_outcome.simplex).front();
    return out;
  }
  ExpandingPolytope polytope(difference, gjk_outcome.simplex);
  const Face& face = polytope.expand(tolerance, max_iterations);
  if (!std::isfinite(face.distance)) return std::nullopt;
  const Vertex &p = polytope.vertex(face.v[0]), &q = polytope.vertex(face.v[1]),
               &r = polytope.vertex(face.v[2]);
  const Eigen::Vector3d& weights = face.weights;
  Penetration out;
  out.depth = face.distance;
  out.normal = -face.direction;  // moving a against it takes the origin out
  out.point_a = weights.x() * p.a + weights.y() * q.a + weights.z() * r.a;
  out.point_b = weights.x() * p.b + weights.y() * q.b + weights.z() * r.b;
  return out;
}

}  // namespace

std::optional<Separation> convexSeparation(const ConvexSolid& a, const ConvexSolid& b) {
  const MinkowskiDifference difference(a.core, b.core);
  const GjkOutcome found = gjk(difference);
  const double gap = found.nearest.norm();
  if (found.inside || gap <= 1e-9 * found.scale || gap <= a.radius + b.radius) return std::nullopt;
  Separation out;
  std::tie(out.point_a, out.point_b) = witnesses(found.simplex);
  out.normal = found.nearest / gap;
  out.point_a -= a.radius * out.normal;
  out.point_b += b.radius * out.normal;
  out.distance = gap - a.radius - b.radius;
  return out;
}

std::optional<Penetration> penetration(const ConvexSolid& a, const ConvexSolid& b, double tolerance,
                                       int max_iterations) {
  const MinkowskiDifference difference(a.core, b.core);
  const GjkOutcome found = gjk(difference);
  const double margin = a.radius + b.radius;
  const double gap = found.nearest.norm();
  std::optional<Penetration> out;
  if (found.inside || gap <= 1e-9 * found.scale) {
    out = corePenetration(difference, found, tolerance, max_iterations);
  } else if (gap < margin) {  // the cores apart, their balls overlapping
    out = Penetration{};
    std::tie(out->point_a, out->point_b) = witnesses(found.simplex);
    out->depth = -gap;
    out->normal = found.nearest / gap;  // from b's core to a's
  }
  if (!out) return out;
  out->point_a -= a.radius * out->normal;
  out->point_b += b.radius * out->normal;
  out->depth = std::max(out->depth + margin, 0.0);
  return out;
}

}  // namespace varplan
