#include "obstacle_shape.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace varplan::spheres {
namespace {

/** A unit vector along v, or along x when v is (nearly) zero. */
Eigen::Vector3d directionOf(const Eigen::Vector3d& v) {
  const double norm = v.norm();
  return norm > 0.0 ? Eigen::Vector3d(v / norm) : Eigen::Vector3d::UnitX();
}

PointDistance fromCore(const Eigen::Vector3d& p, const Eigen::Vector3d& core, double radius) {
  const Eigen::Vector3d n = directionOf(p - core);
  return {(p - core).norm() - radius, core + radius * n, n};
}

PointDistance boxDistance(const Box& box, const Eigen::Vector3d& p) {
  const Eigen::Vector3d half = 0.5 * box.size;
  const Eigen::Vector3d excess = p.cwiseAbs() - half;
  if (excess.maxCoeff() > 0.0) {
    const Eigen::Vector3d nearest = p.cwiseMax(-half).cwiseMin(half);
    return {(p - nearest).norm(), nearest, directionOf(p - nearest)};
  }
  int axis = 0;
  const double depth = excess.maxCoeff(&axis);  // the nearest face, <= 0
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  normal[axis] = p[axis] < 0.0 ? -1.0 : 1.0;
  Eigen::Vector3d nearest = p;
  nearest[axis] = normal[axis] * half[axis];
  return {depth, nearest, normal};
}

PointDistance cylinderDistance(const Cylinder& cylinder, const Eigen::Vector3d& p) {
  const double half = 0.5 * cylinder.length;
  const Eigen::Vector2d xy = p.head<2>();
  const double radial = xy.norm();
  const Eigen::Vector2d out = radial > 0.0 ? Eigen::Vector2d(xy / radial) : Eigen::Vector2d::UnitX();
  const double radial_excess = radial - cylinder.radius, axial_excess = std::abs(p.z()) - half;
  if (radial_excess > 0.0 || axial_excess > 0.0) {
    const Eigen::Vector2d rim = radial > cylinder.radius ? Eigen::Vector2d(cylinder.radius * out) : xy;
    const Eigen::Vector3d nearest(rim.x(), rim.y(), std::clamp(p.z(), -half, half));
    return {(p - nearest).norm(), nearest, directionOf(p - nearest)};
  }
  if (radial_excess > axial_excess) {
    const Eigen::Vector3d normal(out.x(), out.y(), 0.0);
    return {radial_excess, Eigen::Vector3d(cylinder.radius * out.x(), cylinder.radius * out.y(), p.z()),
            normal};
  }
  const double side = p.z() < 0.0 ? -1.0 : 1.0;
  return {axial_excess, Eigen::Vector3d(p.x(), p.y(), side * half), Eigen::Vector3d(0.0, 0.0, side)};
}

PointDistance polytopeDistance(const Polytope& poly, const Eigen::Vector3d& p) {
  int face = 0;
  double deepest = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < poly.normals.size(); ++i) {
    const double d = poly.normals[i].dot(p) - poly.offsets[i];
    if (d > deepest) {
      deepest = d;
      face = static_cast<int>(i);
    }
  }
  if (deepest <= 0.0) {  // inside: the nearest face plane
    const Eigen::Vector3d& n = poly.normals[std::size_t(face)];
    return {deepest, p - deepest * n, n};
  }
  PointDistance best{std::numeric_limits<double>::infinity(), p, Eigen::Vector3d::UnitX()};
  for (const auto& t : poly.triangles) {
    const Eigen::Vector3d q =
        closestPointOnTriangle(p, poly.vertices[std::size_t(t[0])], poly.vertices[std::size_t(t[1])],
                               poly.vertices[std::size_t(t[2])]);
    const double d = (p - q).norm();
    if (d < best.distance) best = {d, q, directionOf(p - q)};
  }
  return best;
}

PointDistance meshDistance(const TriangleTree& tree, const Eigen::Vector3d& p) {
  const TriangleTree::Nearest nearest = tree.nearest(p);
  return {nearest.distance, nearest.point, directionOf(p - nearest.point), false};
}

}  // namespace

Polytope makePolytope(const ConvexPrism& prism) {
  Polytope poly{prism.vertices, prism.triangles, {}, {}};
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& v : prism.vertices) centre += v;
  centre /= static_cast<double>(std::max<std::size_t>(prism.vertices.size(), 1));
  for (const auto& t : prism.triangles) {
    const Eigen::Vector3d& a = prism.vertices[std::size_t(t[0])];
    Eigen::Vector3d n = (prism.vertices[std::size_t(t[1])] - a).cross(prism.vertices[std::size_t(t[2])] - a);
    if (!(n.norm() > 0.0)) continue;  // a degenerate triangle bounds nothing
    n.normalize();
    if (n.dot(a - centre) < 0.0) n = -n;  // outward: away from the interior point
    poly.normals.push_back(n);
    poly.offsets.push_back(n.dot(a));
  }
  return poly;
}

PointDistance pointDistance(const ObstacleSolid& solid, const Eigen::Vector3d& p) {
  if (const auto* box = std::get_if<Box>(&solid)) return boxDistance(*box, p);
  if (const auto* sphere = std::get_if<Sphere>(&solid))
    return fromCore(p, Eigen::Vector3d::Zero(), sphere->radius);
  if (const auto* cylinder = std::get_if<Cylinder>(&solid)) return cylinderDistance(*cylinder, p);
  if (const auto* capsule = std::get_if<Capsule>(&solid)) {
    const double half = 0.5 * capsule->length;
    return fromCore(p, Eigen::Vector3d(0.0, 0.0, std::clamp(p.z(), -half, half)), capsule->radius);
  }
  if (const auto* poly = std::get_if<Polytope>(&solid)) return polytopeDistance(*poly, p);
  return meshDistance(*std::get<std::shared_ptr<const TriangleTree>>(solid), p);
}

}  // namespace varplan::spheres
