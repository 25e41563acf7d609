#include "varplan/kit/spatial/bounding_box.h"

#include <algorithm>
#include <cmath>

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

double orientedGap(const Aabb& a, const Eigen::Isometry3d& pose_a, const Aabb& b,
                   const Eigen::Isometry3d& pose_b) {
  const Eigen::Vector3d half_a = 0.5 * (a.hi - a.lo), half_b = 0.5 * (b.hi - b.lo);
  if (!(half_a.minCoeff() >= 0.0 && half_b.minCoeff() >= 0.0)) return 0.0;  // an empty box bounds nothing
  // In a's frame: b's axes are the columns of R, its centre is t from a's centre.
  const Eigen::Matrix3d R = pose_a.linear().transpose() * pose_b.linear();
  const Eigen::Matrix3d abs_R = R.cwiseAbs();
  const Eigen::Vector3d t =
      pose_a.linear().transpose() * (pose_b * (0.5 * (b.lo + b.hi)) - pose_a * (0.5 * (a.lo + a.hi)));
  double widest = 0.0;
  for (int i = 0; i < 3; ++i) {  // a's face normals, then b's
    widest = std::max(widest, std::abs(t[i]) - half_a[i] - abs_R.row(i).dot(half_b));
    widest = std::max(widest, std::abs(R.col(i).dot(t)) - abs_R.col(i).dot(half_a) - half_b[i]);
  }
  for (int i = 0; i < 3; ++i) {  // a_i x b_j, whose length is sqrt(1 - R_ij^2)
    const int i1 = (i + 1) % 3, i2 = (i + 2) % 3;
    for (int j = 0; j < 3; ++j) {
      const int j1 = (j + 1) % 3, j2 = (j + 2) % 3;
      const double length = std::sqrt(std::max(0.0, 1.0 - R(i, j) * R(i, j)));
      if (length < 1e-4) continue;  // near-parallel edges: rounding would dominate; faces cover it
      const double centres = std::abs(t[i2] * R(i1, j) - t[i1] * R(i2, j));
      const double radii = half_a[i1] * abs_R(i2, j) + half_a[i2] * abs_R(i1, j) + half_b[j1] * abs_R(i, j2) +
                           half_b[j2] * abs_R(i, j1);
      widest = std::max(widest, (centres - radii) / length);
    }
  }
  return widest;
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
