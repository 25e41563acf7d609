#include "sphere_tree.h"

#include <algorithm>
#include <limits>

namespace varplan::spheres {
namespace {
constexpr int kLeafSize = 8;
}

SphereTree::SphereTree(const std::vector<Eigen::Vector4d>& spheres) {
  std::vector<Eigen::Vector4d> ordered = spheres;
  if (!ordered.empty()) build(ordered, 0, static_cast<int>(ordered.size()));
  for (const Eigen::Vector4d& s : ordered) {
    x.push_back(s[0]);
    y.push_back(s[1]);
    z.push_back(s[2]);
    r.push_back(s[3]);
  }
}

int SphereTree::build(std::vector<Eigen::Vector4d>& spheres, int first, int count) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (int i = first; i < first + count; ++i) {
    const Eigen::Vector4d& s = spheres[std::size_t(i)];
    lo = lo.cwiseMin(s.head<3>() - Eigen::Vector3d::Constant(s[3]));
    hi = hi.cwiseMax(s.head<3>() + Eigen::Vector3d::Constant(s[3]));
  }
  Node node{0.5 * (lo + hi), 0.0, first, count};
  for (int i = first; i < first + count; ++i) {
    const Eigen::Vector4d& s = spheres[std::size_t(i)];
    node.radius = std::max(node.radius, (s.head<3>() - node.centre).norm() + s[3]);
  }
  const int index = static_cast<int>(nodes_.size());
  nodes_.push_back(node);
  if (count <= kLeafSize) return index;
  int axis = 0;
  (hi - lo).maxCoeff(&axis);
  const auto begin = spheres.begin() + first;
  std::nth_element(begin, begin + count / 2, begin + count,
                   [axis](const Eigen::Vector4d& a, const Eigen::Vector4d& b) { return a[axis] < b[axis]; });
  const int left = build(spheres, first, count / 2);
  const int right = build(spheres, first + count / 2, count - count / 2);
  nodes_[std::size_t(index)].left = left;
  nodes_[std::size_t(index)].right = right;
  return index;
}

}  // namespace varplan::spheres
