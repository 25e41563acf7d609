#include "varplan/svg_writer.h"

#include <algorithm>
#include <limits>
#include <sstream>

#include "varplan/plugin/errors.h"

namespace varplan::cli {
namespace {

constexpr int kRobotPoses = 7;  // poses drawn along the returned path, start and goal included
constexpr double kCanvas = 800.0;

using Point = Eigen::Vector2d;

std::vector<Point> outline(const Body& body, const Eigen::Isometry3d& frame) {
  std::vector<Point> local;
  if (const auto* rect = std::get_if<Rectangle>(&body.shape)) {
    const Point h = 0.5 * rect->size;
    local = {{-h.x(), -h.y()}, {h.x(), -h.y()}, {h.x(), h.y()}, {-h.x(), h.y()}};
  } else if (const auto* polygon = std::get_if<Polygon>(&body.shape)) {
    local = polygon->vertices;
  }
  std::vector<Point> out;
  for (const Point& p : local)
    out.push_back((frame * body.pose * Eigen::Vector3d(p.x(), p.y(), 0)).head<2>());
  return out;
}

Point endEffector(const RobotModel& robot, const Configuration& q) {
  const int last = robot.linkCount() - 1;
  const std::vector<Eigen::Isometry3d> poses = robot.linkPoses(q);
  const Body& body = robot.linkBodies(last).front();
  double reach = 0.0;
  if (const auto* rect = std::get_if<Rectangle>(&body.shape)) reach = 0.5 * rect->size.x();
  return (poses[last] * body.pose * Eigen::Vector3d(reach, 0, 0)).head<2>();
}

class Canvas {
 public:
  Canvas(Point lo, Point hi) : lo_(lo), hi_(hi) {
    scale_ = kCanvas / std::max(hi.x() - lo.x(), hi.y() - lo.y());
  }
  std::string xy(const Point& p) const {
    std::ostringstream out;
    out << (p.x() - lo_.x()) * scale_ << ',' << (hi_.y() - p.y()) * scale_;  // y up
    return out.str();
  }
  std::string points(const std::vector<Point>& ps) const {
    std::string out;
    for (const Point& p : ps) out += xy(p) + ' ';
    return out;
  }
  double width() const { return (hi_.x() - lo_.x()) * scale_; }
  double height() const { return (hi_.y() - lo_.y()) * scale_; }

 private:
  Point lo_, hi_;
  double scale_;
};

/** What the picture shows, in world coordinates. */
struct Drawing {
  std::vector<std::vector<Point>> obstacles, poses;
  std::vector<Point> ee_seed, ee_final;
  std::optional<PlanarBounds> bounds;
  Point lo = Point::Constant(std::numeric_limits<double>::infinity()), hi = -lo;

  void grow(const std::vector<Point>& ps) {
    for (const Point& p : ps) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  }
};

Drawing drawing(const Problem& problem, const Scene& scene, const PlanResult& result) {
  const RobotModel& robot = *scene.robot;
  Drawing d;
  const Path final_path = toInternalPath(problem, robot, result.path);
  const Path seed_path = toInternalPath(problem, robot, result.seed_path);
  for (const Configuration& q : final_path) d.ee_final.push_back(endEffector(robot, q));
  for (const Configuration& q : seed_path) d.ee_seed.push_back(endEffector(robot, q));
  for (const Body& body : scene.backend->world().obstacles)
    d.obstacles.push_back(outline(body, Eigen::Isometry3d::Identity()));
  const Path& drawn = final_path.empty() ? seed_path : final_path;
  for (int k = 0; k < kRobotPoses && !drawn.empty(); ++k) {
    const std::size_t index = (drawn.size() - 1) * static_cast<std::size_t>(k) / (kRobotPoses - 1);
    const std::vector<Eigen::Isometry3d> frames = robot.linkPoses(drawn[index]);
    for (int link = 0; link < robot.linkCount(); ++link) {
      for (const Body& body : robot.linkBodies(link)) d.poses.push_back(outline(body, frames[link]));
    }
  }
  for (const auto& o : d.obstacles) d.grow(o);
  for (const auto& p : d.poses) d.grow(p);
  d.grow(d.ee_final);
  d.grow(d.ee_seed);
  d.bounds = scene.backend->world().bounds;
  if (d.bounds) d.grow({d.bounds->min, d.bounds->max});
  return d;
}

}  // namespace

std::string planSvg(const Problem& problem, const Scene& scene, const PlanResult& result) {
  if (!scene.robot->isPlanar()) throw InputError("--svg", "an SVG picture needs a planar robot");
  const Drawing d = drawing(problem, scene, result);
  const Point margin = Point::Constant(0.05 * std::max(d.hi.x() - d.lo.x(), d.hi.y() - d.lo.y()) + 1e-9);
  Canvas canvas(d.lo - margin, d.hi + margin);
  std::ostringstream svg;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << canvas.width() << "\" height=\""
      << canvas.height() << "\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  if (d.bounds) {
    const Point a = d.bounds->min, b = d.bounds->max;
    svg << "<polygon points=\"" << canvas.points({a, {b.x(), a.y()}, b, {a.x(), b.y()}})
        << "\" fill=\"none\" stroke=\"black\" stroke-width=\"2\"/>\n";
  }
  for (const auto& o : d.obstacles) svg << "<polygon points=\"" << canvas.points(o) << "\" fill=\"#888\"/>\n";
  for (const auto& p : d.poses) {
    svg << "<polygon points=\"" << canvas.points(p)
        << "\" fill=\"#4a90d9\" fill-opacity=\"0.25\" stroke=\"#1f5fa8\"/>\n";
  }
  svg << "<polyline points=\"" << canvas.points(d.ee_seed)
      << "\" fill=\"none\" stroke=\"#d9534f\" stroke-dasharray=\"6 4\" stroke-width=\"2\"/>\n";
  svg << "<polyline points=\"" << canvas.points(d.ee_final)
      << "\" fill=\"none\" stroke=\"#1a7f37\" stroke-width=\"2.5\"/>\n";
  svg << "<text x=\"10\" y=\"20\" font-family=\"sans-serif\" font-size=\"14\">"
      << problem.file.filename().string()
      << ": seed (red, dashed) and returned path (green) of the end effector</text>\n</svg>\n";
  return svg.str();
}

}  // namespace varplan::cli
