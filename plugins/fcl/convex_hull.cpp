#include "convex_hull.h"

#include <Eigen/Geometry>

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

#include <algorithm>
#include <cstdio>
#include <limits>
#include <map>
#include <utility>

namespace varplan::fcl_backend {
namespace {

/** One qhull run, freed whatever happens; its messages go to a discarded stream. */
class QhullRun {
 public:
  QhullRun() : errors_(std::fopen("/dev/null", "w")) { qh_zero(&qh_, errors_); }
  ~QhullRun() {
    qh_freeqhull(&qh_, !qh_ALL);
    int still_long = 0, total_long = 0;
    qh_memfreeshort(&qh_, &still_long, &total_long);
    if (errors_) std::fclose(errors_);
  }
  QhullRun(const QhullRun&) = delete;
  QhullRun& operator=(const QhullRun&) = delete;

  /** "Qt": triangulated facets; qhull's default merging keeps the hull convex under roundoff. */
  bool run(std::vector<coordT>& coordinates, int count) {
    char options[] = "qhull Qt";
    return qh_new_qhull(&qh_, 3, count, coordinates.data(), False, options, nullptr, errors_) == 0;
  }
  qhT* get() { return &qh_; }

 private:
  FILE* errors_;
  qhT qh_{};
};

/** The largest height of a point above a face plane of the hull (0 when none is above), and
 *  the least depth of `centre` below a face plane. */
std::pair<double, double> heights(const ConvexHull& hull, const std::vector<Eigen::Vector3d>& points,
                                  const Eigen::Vector3d& centre) {
  double outside = 0.0, depth = std::numeric_limits<double>::infinity();
  for (const auto& t : hull.triangles) {
    const Eigen::Vector3d& a = hull.vertices[std::size_t(t[0])];
    Eigen::Vector3d normal =
        (hull.vertices[std::size_t(t[1])] - a).cross(hull.vertices[std::size_t(t[2])] - a);
    if (!(normal.norm() > 0.0)) continue;
    normal.normalize();
    depth = std::min(depth, normal.dot(a - centre));
    for (const Eigen::Vector3d& p : points) outside = std::max(outside, normal.dot(p - a));
  }
  return {outside, depth};
}

/** Scales the hull about its centre until every face plane has moved out past the points
 *  above it: a plane at depth h below the centre moves out by (s - 1) h. */
void growOverRoundoff(ConvexHull& hull, const std::vector<Eigen::Vector3d>& points) {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& v : hull.vertices) centre += v;
  centre /= double(hull.vertices.size());
  const auto [outside, depth] = heights(hull, points, centre);
  if (outside <= 0.0 || !(depth > 0.0)) return;
  double size = 0.0;
  for (const Eigen::Vector3d& v : hull.vertices) size = std::max(size, (v - centre).norm());
  // Twice the height, and the scaling's own roundoff many times over.
  const double scale = 1.0 + (2.0 * outside + 64.0 * std::numeric_limits<double>::epsilon() * size) / depth;
  for (Eigen::Vector3d& v : hull.vertices) v = centre + scale * (v - centre);
  hull.grown = (scale - 1.0) * size;
}

}  // namespace

std::optional<ConvexHull> convexHull(const std::vector<Eigen::Vector3d>& points) {
  if (points.size() < 4) return std::nullopt;
  std::vector<coordT> coordinates;
  coordinates.reserve(3 * points.size());
  for (const Eigen::Vector3d& p : points) coordinates.insert(coordinates.end(), {p.x(), p.y(), p.z()});
  QhullRun qhull;
  if (!qhull.run(coordinates, static_cast<int>(points.size()))) return std::nullopt;
  qhT* qh = qhull.get();
  ConvexHull hull;
  std::map<int, int> index_of;  // input point -> hull vertex
  auto vertex_index = [&](vertexT* vertex) {
    const int id = qh_pointid(qh, vertex->point);
    const auto [it, added] = index_of.emplace(id, static_cast<int>(hull.vertices.size()));
    if (added) hull.vertices.push_back(points[std::size_t(id)]);
    return it->second;
  };
  facetT* facet = nullptr;
  FORALLfacets {
    if (facet->upperdelaunay || qh_setsize(qh, facet->vertices) != 3) continue;
    std::array<int, 3> triangle{};
    for (int k = 0; k < 3; ++k)
      triangle[std::size_t(k)] = vertex_index(static_cast<vertexT*>(facet->vertices->e[k].p));
    // Orient every face outward: its normal away from the hull's inside.
    const Eigen::Vector3d& a = hull.vertices[std::size_t(triangle[0])];
    const Eigen::Vector3d n =
        (hull.vertices[std::size_t(triangle[1])] - a).cross(hull.vertices[std::size_t(triangle[2])] - a);
    if (n.dot(Eigen::Vector3d(facet->normal[0], facet->normal[1], facet->normal[2])) < 0.0)
      std::swap(triangle[1], triangle[2]);
    hull.triangles.push_back(triangle);
  }
  if (hull.triangles.size() < 4) return std::nullopt;
  growOverRoundoff(hull, points);
  return hull;
}

const char* qhullVersion() {
  return qh_version;
}

}  // namespace varplan::fcl_backend
