#include "varplan/kit/broad_phase/self_pair_tree.h"

#include <algorithm>
#include <stdexcept>

namespace varplan {

template <int Dim>
SelfPairTree<Dim>::SelfPairTree(int parts, const std::vector<std::pair<int, int>>& allowed) : parts_(parts) {
  if (parts < 0) throw std::invalid_argument("SelfPairTree: negative part count");
  const auto side = static_cast<std::size_t>(parts) + 1;
  std::vector<std::uint8_t> matrix(static_cast<std::size_t>(parts) * static_cast<std::size_t>(parts), 0);
  for (auto [a, b] : allowed) {
    if (a > b) std::swap(a, b);
    if (a < 0 || b >= parts || a == b) throw std::invalid_argument("SelfPairTree: pair out of range");
    matrix[static_cast<std::size_t>(a) * static_cast<std::size_t>(parts) + static_cast<std::size_t>(b)] = 1;
  }
  // prefix_[i * side + j]: allowed pairs (a, b) with a < i and b < j.
  prefix_.assign(side * side, 0);
  for (std::size_t i = 1; i < side; ++i) {
    for (std::size_t j = 1; j < side; ++j) {
      prefix_[i * side + j] = matrix[(i - 1) * static_cast<std::size_t>(parts) + (j - 1)] +
                              prefix_[(i - 1) * side + j] + prefix_[i * side + j - 1] -
                              prefix_[(i - 1) * side + j - 1];
    }
  }
  if (direct()) {
    for (int a = 0; a < parts; ++a) {
      for (int b = a + 1; b < parts; ++b) {
        if (matrix[static_cast<std::size_t>(a) * static_cast<std::size_t>(parts) +
                   static_cast<std::size_t>(b)])
          pairs_.emplace_back(a, b);
      }
    }
  }
  if (parts > 0) root_ = build(0, parts);
}

template <int Dim>
int SelfPairTree<Dim>::build(int first, int last) {
  Node node{first, last, -1, -1};
  if (last - first > kLeafParts) {
    const int middle = first + (last - first) / 2;
    node.left = build(first, middle);
    node.right = build(middle, last);
  }
  nodes_.push_back(node);
  return static_cast<int>(nodes_.size()) - 1;
}

template <int Dim>
std::int64_t SelfPairTree<Dim>::countIn(int a0, int a1, int b0, int b1) const {
  const auto side = static_cast<std::size_t>(parts_) + 1;
  auto at = [&](int i, int j) {
    return static_cast<std::int64_t>(
        prefix_[static_cast<std::size_t>(i) * side + static_cast<std::size_t>(j)]);
  };
  return at(a1, b1) - at(a0, b1) - at(a1, b0) + at(a0, b0);
}

template <int Dim>
bool SelfPairTree<Dim>::holdsPairs(int a, int b) const {
  const Node& na = nodes_[static_cast<std::size_t>(a)];
  const Node& nb = nodes_[static_cast<std::size_t>(b)];
  return countIn(na.first, na.last, nb.first, nb.last) > 0;
}

template <int Dim>
void SelfPairTree<Dim>::setBoxes(const std::vector<Vector>& part_lo, const std::vector<Vector>& part_hi,
                                 Boxes& boxes) const {
  boxes.part_lo = part_lo;
  boxes.part_hi = part_hi;
  setBoxes(boxes);
}

template <int Dim>
void SelfPairTree<Dim>::setBoxes(Boxes& boxes) const {
  const std::vector<Vector>& part_lo = boxes.part_lo;
  const std::vector<Vector>& part_hi = boxes.part_hi;
  if (part_lo.size() != static_cast<std::size_t>(parts_) || part_hi.size() != part_lo.size()) {
    throw std::invalid_argument("SelfPairTree::setBoxes: one box per part");
  }
  if (direct()) return;  // the plain loop reads the parts' boxes only
  boxes.lo.resize(nodes_.size());
  boxes.hi.resize(nodes_.size());
  for (std::size_t k = 0; k < nodes_.size(); ++k) {  // children come before their parents
    const Node& node = nodes_[k];
    if (node.left < 0) {
      const auto first = static_cast<std::size_t>(node.first);
      boxes.lo[k] = part_lo[first];
      boxes.hi[k] = part_hi[first];
      for (auto p = first + 1; p < static_cast<std::size_t>(node.last); ++p) {
        boxes.lo[k] = boxes.lo[k].cwiseMin(part_lo[p]);
        boxes.hi[k] = boxes.hi[k].cwiseMax(part_hi[p]);
      }
    } else {
      const auto l = static_cast<std::size_t>(node.left), r = static_cast<std::size_t>(node.right);
      boxes.lo[k] = boxes.lo[l].cwiseMin(boxes.lo[r]);
      boxes.hi[k] = boxes.hi[l].cwiseMax(boxes.hi[r]);
    }
  }
}

template <int Dim>
double SelfPairTree<Dim>::gap(const Boxes& boxes, int a, int b) const {
  const auto i = static_cast<std::size_t>(a), j = static_cast<std::size_t>(b);
  return gap(boxes.lo[i], boxes.hi[i], boxes.lo[j], boxes.hi[j]);
}

template <int Dim>
void SelfPairTree<Dim>::split(Boxes& boxes, int a, int b) const {
  const Node& na = nodes_[static_cast<std::size_t>(a)];
  const Node& nb = nodes_[static_cast<std::size_t>(b)];
  if (a == b) {  // the pairs within a node: within each half, and across them
    boxes.stack.emplace_back(na.right, na.right);
    boxes.stack.emplace_back(na.left, na.left);
    boxes.stack.emplace_back(na.left, na.right);
    return;
  }
  // Split the larger node (a precedes b, so each child pair keeps that order).
  const bool split_b = na.left < 0 || (nb.left >= 0 && nb.last - nb.first >= na.last - na.first);
  std::pair<int, int> one = split_b ? std::pair{a, nb.left} : std::pair{na.left, b};
  std::pair<int, int> two = split_b ? std::pair{a, nb.right} : std::pair{na.right, b};
  if (gap(boxes, one.first, one.second) < gap(boxes, two.first, two.second)) std::swap(one, two);
  boxes.stack.push_back(one);  // the farther first: the nearer is visited next
  boxes.stack.push_back(two);
}

template class SelfPairTree<2>;
template class SelfPairTree<3>;

}  // namespace varplan
