#pragma once
/** \file
 * \brief A broad phase over a robot's self-collision pairs: a tree of bounding boxes over its
 *  parts in index order, searched pair of nodes against pair of nodes, so that a query does
 *  not pay for every pair when most are far apart.
 *
 * A robot's parts are numbered link by link along its chains, so neighbouring indices lie
 * near each other and a node's box (the union of a range of parts) stays small. A pair of
 * nodes is skipped as a whole when its box gap cannot beat the caller's bound or when it holds
 * no allowed pair (counted in O(1) from prefix sums over the allowed-pair matrix). A query of
 * a chain whose far links are far apart then visits O(N log N) node pairs, not N^2 / 2.
 */
#include <Eigen/Core>
#include <cstdint>
#include <utility>
#include <vector>

namespace varplan {

/** \brief The tree's shape and allowed pairs (built once per robot) and its search. */
template <int Dim>
class SelfPairTree {
 public:
  using Vector = Eigen::Matrix<double, Dim, 1>;

  /** \brief The node boxes at one configuration: working memory the caller keeps. */
  struct Boxes {
    std::vector<Vector> lo, hi;
    std::vector<std::pair<int, int>> stack;  ///< node pairs still to visit
  };

  /** \param allowed the part pairs a query may ask (either order; repeats ignored). */
  SelfPairTree(int parts, const std::vector<std::pair<int, int>>& allowed);

  int parts() const { return parts_; }
  /** \brief The number of allowed pairs. */
  std::int64_t pairCount() const { return parts_ == 0 ? 0 : countIn(0, parts_, 0, parts_); }

  /** \brief Sets every node's box from the parts' boxes (size parts()). */
  void setBoxes(const std::vector<Vector>& part_lo, const std::vector<Vector>& part_hi, Boxes& boxes) const;

  /** \brief Calls pair(a, b) (a < b) for each allowed pair whose boxes overlap or whose box gap
   *  less `gap_offset` is below `bound()`, nearest nodes first, until pair() returns true.
   *  `bound()` is asked again at every node pair, so it may fall as pairs are found; pairs of
   *  overlapping boxes are visited whatever it is (bodies in them may overlap by any depth). */
  template <class Bound, class Pair>
  void search(Boxes& boxes, double gap_offset, Bound bound, Pair pair) const;

 private:
  struct Node {
    int first, last;  ///< the parts [first, last)
    int left, right;  ///< children, -1 for a leaf
  };
  int build(int first, int last);
  /** Allowed pairs (a, b), a < b, with a in [a0, a1) and b in [b0, b1). */
  std::int64_t countIn(int a0, int a1, int b0, int b1) const;
  bool holdsPairs(int a, int b) const;
  static bool skips(double box_gap, double gap_offset, double bound) {
    return box_gap > 0.0 && box_gap - gap_offset >= bound;
  }
  double gap(const Boxes& boxes, int a, int b) const;
  /** Pushes the node pairs that split (a, b), the nearer last so it is visited first. */
  void split(Boxes& boxes, int a, int b) const;

  int parts_;
  int root_ = -1;
  std::vector<Node> nodes_;            ///< children before parents
  std::vector<std::uint32_t> prefix_;  ///< (parts + 1)^2 sums of the upper-triangle pair matrix
};

template <int Dim>
template <class Bound, class Pair>
void SelfPairTree<Dim>::search(Boxes& boxes, double gap_offset, Bound bound, Pair pair) const {
  boxes.stack.clear();
  if (root_ >= 0) boxes.stack.emplace_back(root_, root_);
  while (!boxes.stack.empty()) {
    const auto [a, b] = boxes.stack.back();
    boxes.stack.pop_back();
    if (!holdsPairs(a, b)) continue;
    if (a != b && skips(gap(boxes, a, b), gap_offset, bound())) continue;
    const Node& na = nodes_[static_cast<std::size_t>(a)];
    const Node& nb = nodes_[static_cast<std::size_t>(b)];
    if (na.left < 0 && nb.left < 0) {
      if (pair(na.first, nb.first)) return;
      continue;
    }
    split(boxes, a, b);
  }
}

extern template class SelfPairTree<2>;
extern template class SelfPairTree<3>;

}  // namespace varplan
