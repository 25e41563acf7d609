#include "varplan/kit/spatial/bounding_box.h"

#include <algorithm>

namespace varplan {

void Aabb::extend(const Eigen::Vector3d& point) {
  lo = lo.cwiseMin(point);
  hi = hi.cwiseMax(point);
}

Aabb Aabb::inflated(double margin) const {
  return {lo.array() - margin, hi.array() + margin};
}

Aabb Aabb::transformed(const Eigen::Isometry3d& pose) const {
  // Centre and half extents: the rotated half extents' absolute sum bounds every corner.
  const Eigen::Vector3d centre = pose * (0.5 * (lo + hi));
  const Eigen::Vector3d half = pose.linear().cwiseAbs() * (0.5 * (hi - lo));
  return {centre - half, centre + half};
}

double Aabb::maxNorm() const {
  return lo.cwiseAbs().cwiseMax(hi.cwiseAbs()).norm();
}

double gap(const Aabb& a, const Aabb& b) {
  const Eigen::Vector3d separation = (a.lo - b.hi).cwiseMax(b.lo - a.hi).cwiseMax(0.0);
  return separation.norm();
}

std::optional<Aabb> primitiveBounds(const Shape& shape, double thickness) {
  const double half_t = 0.5 * thickness;
  struct Visitor {
    double half_t;
    std::optional<Aabb> operator()(const Rectangle& r) const {
      const Eigen::Vector3d half(0.5 * r.size.x(), 0.5 * r.size.y(), half_t);
      return Aabb{-half, half};
    }
    std::optional<Aabb> operator()(const Polygon& p) const {
      Aabb box;
      for (const Eigen::Vector2d& v : p.vertices) {
        box.extend({v.x(), v.y(), -half_t});
        box.extend({v.x(), v.y(), half_t});
      }
      return box;
    }
    std::optional<Aabb> operator()(const Box& b) const { return Aabb{-0.5 * b.size, 0.5 * b.size}; }
    std::optional<Aabb> operator()(const Sphere& s) const {
      return Aabb{Eigen::Vector3d::Constant(-s.radius), Eigen::Vector3d::Constant(s.radius)};
    }
    std::optional<Aabb> operator()(const Cylinder& c) const {
      const Eigen::Vector3d half(c.radius, c.radius, 0.5 * c.length);
      return Aabb{-half, half};
    }
    std::optional<Aabb> operator()(const Capsule& c) const {
      const Eigen::Vector3d half(c.radius, c.radius, 0.5 * c.length + c.radius);
      return Aabb{-half, half};
    }
    std::optional<Aabb> operator()(const Mesh&) const { return std::nullopt; }
  };
  return std::visit(Visitor{half_t}, shape);
}

}  // namespace varplan
