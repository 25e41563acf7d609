#include "varplan/kit/spatial/planar_extrusion.h"

#include <algorithm>

#include "varplan/kit/planar/planar_geometry.h"
#include "varplan/kit/spatial/bounding_box.h"

namespace varplan {

double planarExtrusionThickness(const RobotModel& robot, const World& world) {
  // Any planar overlap is shallower than the larger body's extent; GJK converges poorly on
  // needlessly tall prisms, so no taller than twice the largest planar body.
  double extent = 0.0;
  auto consider = [&extent](const Body& body) {
    if (!isPlanar(body.shape)) return;
    const Aabb box = *primitiveBounds(body.shape);
    extent = std::max(extent, (box.hi - box.lo).head<2>().norm());
  };
  for (const Body& body : world.obstacles) consider(body);
  for (int link = 0; link < robot.linkCount(); ++link) {
    for (const Body& body : robot.linkBodies(link)) consider(body);
  }
  return 2.0 * std::max(extent, 1e-3);
}

std::vector<ConvexPrism> extrudePolygon(const Polygon& polygon, double thickness) {
  std::vector<ConvexPrism> prisms;
  const double half = 0.5 * thickness;
  for (const std::vector<planar::Point>& piece : planar::convexDecomposition(polygon.vertices)) {
    ConvexPrism prism;
    const int n = static_cast<int>(piece.size());
    for (const planar::Point& p : piece) prism.vertices.emplace_back(p.x(), p.y(), -half);
    for (const planar::Point& p : piece) prism.vertices.emplace_back(p.x(), p.y(), half);
    for (int i = 1; i + 1 < n; ++i) {
      prism.triangles.push_back({0, i + 1, i});          // bottom, facing -z
      prism.triangles.push_back({n, n + i, n + i + 1});  // top, facing +z
    }
    for (int i = 0; i < n; ++i) {
      const int j = (i + 1) % n;
      prism.triangles.push_back({i, j, n + j});
      prism.triangles.push_back({i, n + j, n + i});
    }
    prisms.push_back(std::move(prism));
  }
  return prisms;
}

std::vector<Body> planarBoundsWalls(const PlanarBounds& bounds, double thickness) {
  const Eigen::Vector2d lo = bounds.min, hi = bounds.max;
  const double t = thickness;
  auto wall = [t](const std::string& name, Eigen::Vector2d from, Eigen::Vector2d to) {
    Body body{name, Box{{to.x() - from.x(), to.y() - from.y(), t}}, Eigen::Isometry3d::Identity()};
    const Eigen::Vector2d centre = 0.5 * (from + to);
    body.pose.translation() = Eigen::Vector3d(centre.x(), centre.y(), 0.0);
    return body;
  };
  return {wall("bounds_left", {lo.x() - t, lo.y() - t}, {lo.x(), hi.y() + t}),
          wall("bounds_right", {hi.x(), lo.y() - t}, {hi.x() + t, hi.y() + t}),
          wall("bounds_bottom", {lo.x(), lo.y() - t}, {hi.x(), lo.y()}),
          wall("bounds_top", {lo.x(), hi.y()}, {hi.x(), hi.y() + t})};
}

}  // namespace varplan
