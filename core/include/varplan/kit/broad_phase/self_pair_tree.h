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
 * a chain whose far links are far apart then visits O(N log N) node pairs, not N^2 / 2. Leaves
 * hold up to kLeafParts parts, whose pairs are tested box by box. A robot of at most
 * kDirectParts parts is searched by the plain loop over its allowed pairs, which is as fast
 * as the tree there (measured: docs/benchmarks.md) and cheaper below.
 */
#include <Eigen/Core>
#include <algorithm>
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
    std::vector<Vector> part_lo, part_hi;
    std::vector<Vector> lo, hi;              ///< per node
    std::vector<std::pair<int, int>> stack;  ///< node pairs still to visit
  };

  /** \param allowed the part pairs a query may ask (either order; repeats ignored). */
  SelfPairTree(int parts, const std::vector<std::pair<int, int>>& allowed);

  int parts() const { return parts_; }
  /** \brief The number of allowed pairs. */
  std::int64_t pairCount() const { return parts_ == 0 ? 0 : countIn(0, parts_, 0, parts_); }

  /** \brief Sets every node's box from the parts' boxes (size parts()). */
  void setBoxes(const std::vector<Vector>& part_lo, const std::vector<Vector>& part_hi, Boxes& boxes) const;
  /** \brief The same from the parts' boxes the caller wrote into boxes.part_lo and part_hi. */
  void setBoxes(Boxes& boxes) const;

  /** \brief Calls pair(a, b) (a < b) for each allowed pair whose boxes overlap or whose box gap
   *  less `gap_offset` is below `bound()` (the tree's nearest nodes first; a robot of at most
   *  kDirectParts parts in index order), until pair() returns true.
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
  static constexpr int kLeafParts = 8;
  static constexpr int kDirectParts = 32;
  bool direct() const { return parts_ <= kDirectParts; }
  /** The plain loop: every allowed pair, box culled, in index order. */
  template <class Bound, class Pair>
  void searchDirect(const Boxes& boxes, double gap_offset, Bound& bound, Pair& pair) const;
  static bool skips(double box_gap, double gap_offset, double bound) {
    return box_gap > 0.0 && box_gap - gap_offset >= bound;
  }
  static double gap(const Vector& alo, const Vector& ahi, const Vector& blo, const Vector& bhi) {
    return (blo - ahi).cwiseMax(alo - bhi).cwiseMax(0.0).norm();
  }
  double gap(const Boxes& boxes, int a, int b) const;
  /** Whether parts i and j, by their own boxes, cannot beat the bound. */
  static bool partsSkip(const Boxes& boxes, int i, int j, double gap_offset, double bound) {
    const auto u = static_cast<std::size_t>(i), v = static_cast<std::size_t>(j);
    return skips(gap(boxes.part_lo[u], boxes.part_hi[u], boxes.part_lo[v], boxes.part_hi[v]), gap_offset,
                 bound);
  }
  /** The allowed part pairs of two leaves (or of one leaf); true when pair() said stop. */
  template <class Bound, class Pair>
  bool leafPairs(const Boxes& boxes, const Node& na, const Node& nb, double gap_offset, Bound& bound,
                 Pair& pair) const;
  /** Pushes the node pairs that split (a, b), the nearer last so it is visited first. */
  void split(Boxes& boxes, int a, int b) const;

  int parts_;
  int root_ = -1;
  std::vector<Node> nodes_;                 ///< children before parents
  std::vector<std::uint32_t> prefix_;       ///< (parts + 1)^2 sums of the upper-triangle pair matrix
  std::vector<std::pair<int, int>> pairs_;  ///< the allowed pairs, a < b, sorted; direct() only
};

template <int Dim>
template <class Bound, class Pair>
void SelfPairTree<Dim>::search(Boxes& boxes, double gap_offset, Bound bound, Pair pair) const {
  if (direct()) {
    searchDirect(boxes, gap_offset, bound, pair);
    return;
  }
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
      if (leafPairs(boxes, na, nb, gap_offset, bound, pair)) return;
      continue;
    }
    split(boxes, a, b);
  }
}

template <int Dim>
template <class Bound, class Pair>
void SelfPairTree<Dim>::searchDirect(const Boxes& boxes, double gap_offset, Bound& bound, Pair& pair) const {
  for (const auto& [i, j] : pairs_) {
    if (partsSkip(boxes, i, j, gap_offset, bound())) continue;
    if (pair(i, j)) return;
  }
}

template <int Dim>
template <class Bound, class Pair>
bool SelfPairTree<Dim>::leafPairs(const Boxes& boxes, const Node& na, const Node& nb, double gap_offset,
                                  Bound& bound, Pair& pair) const {
  for (int i = na.first; i < na.last; ++i) {
    for (int j = std::max(nb.first, i + 1); j < nb.last; ++j) {
      if (countIn(i, i + 1, j, j + 1) == 0 || partsSkip(boxes, i, j, gap_offset, bound())) continue;
      if (pair(i, j)) return true;
    }
  }
  return false;
}

extern template class SelfPairTree<2>;
extern template class SelfPairTree<3>;

}  // namespace varplan
