#include "triangle_geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace varplan::spheres {

Eigen::Vector3d closestPointOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                       const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return a;
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return a + (d1 / (d1 - d3)) * ab;
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return a + (d2 / (d2 - d6)) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  }
  const double denominator = va + vb + vc;
  if (!(denominator > 0.0)) {  // degenerate: the nearest of the three edges' ends
    const Eigen::Vector3d* best = &a;
    for (const Eigen::Vector3d* v : {&b, &c}) {
      if ((p - *v).squaredNorm() < (p - *best).squaredNorm()) best = v;
    }
    return *best;
  }
  return a + ab * (vb / denominator) + ac * (vc / denominator);
}

namespace {
constexpr int kLeafSize = 4;

double squaredGap(const Eigen::Vector3d& p, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  return (p.cwiseMax(lo).cwiseMin(hi) - p).squaredNorm();
}
}  // namespace

TriangleTree::TriangleTree(std::vector<Eigen::Vector3d> vertices, std::vector<std::array<int, 3>> triangles)
    : vertices_(std::move(vertices)), triangles_(std::move(triangles)), order_(triangles_.size()) {
  std::iota(order_.begin(), order_.end(), 0);
  std::vector<Eigen::Vector3d> centroids;
  centroids.reserve(triangles_.size());
  for (const auto& t : triangles_) {
    centroids.push_back(
        (vertices_[std::size_t(t[0])] + vertices_[std::size_t(t[1])] + vertices_[std::size_t(t[2])]) / 3.0);
  }
  nodes_.reserve(2 * triangles_.size() / kLeafSize + 2);
  if (!triangles_.empty()) build(0, static_cast<int>(triangles_.size()), centroids);
}

int TriangleTree::build(int first, int count, std::vector<Eigen::Vector3d>& centroids) {
  Node node;
  node.lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  node.hi = -node.lo;
  for (int i = first; i < first + count; ++i) {
    for (int corner : triangles_[std::size_t(order_[std::size_t(i)])]) {
      node.lo = node.lo.cwiseMin(vertices_[std::size_t(corner)]);
      node.hi = node.hi.cwiseMax(vertices_[std::size_t(corner)]);
    }
  }
  const int index = static_cast<int>(nodes_.size());
  nodes_.push_back(node);
  if (count <= kLeafSize) {
    nodes_[std::size_t(index)].first = first;
    nodes_[std::size_t(index)].count = count;
    return index;
  }
  int axis = 0;
  (node.hi - node.lo).maxCoeff(&axis);
  const auto begin = order_.begin() + first;
  std::nth_element(begin, begin + count / 2, begin + count, [&](int x, int y) {
    return centroids[std::size_t(x)][axis] < centroids[std::size_t(y)][axis];
  });
  const int left = build(first, count / 2, centroids);
  const int right = build(first + count / 2, count - count / 2, centroids);
  nodes_[std::size_t(index)].left = left;
  nodes_[std::size_t(index)].right = right;
  return index;
}

TriangleTree::Nearest TriangleTree::nearest(const Eigen::Vector3d& p) const {
  Nearest best{std::numeric_limits<double>::infinity(), p};
  if (!nodes_.empty()) search(0, p, best);
  best.distance = std::sqrt(best.distance);
  return best;
}

void TriangleTree::search(int index, const Eigen::Vector3d& p, Nearest& best) const {
  const Node& node = nodes_[std::size_t(index)];
  if (node.left < 0) {
    for (int i = node.first; i < node.first + node.count; ++i) {
      const auto& t = triangles_[std::size_t(order_[std::size_t(i)])];
      const Eigen::Vector3d q = closestPointOnTriangle(
          p, vertices_[std::size_t(t[0])], vertices_[std::size_t(t[1])], vertices_[std::size_t(t[2])]);
      const double squared = (q - p).squaredNorm();
      if (squared < best.distance) best = {squared, q};  // squared until nearest() returns
    }
    return;
  }
  const Node& l = nodes_[std::size_t(node.left)];
  const Node& r = nodes_[std::size_t(node.right)];
  const double gap_l = squaredGap(p, l.lo, l.hi), gap_r = squaredGap(p, r.lo, r.hi);
  const bool left_first = gap_l <= gap_r;
  const int near = left_first ? node.left : node.right, far = left_first ? node.right : node.left;
  if (std::min(gap_l, gap_r) < best.distance) search(near, p, best);
  if (std::max(gap_l, gap_r) < best.distance) search(far, p, best);
}

}  // namespace varplan::spheres
