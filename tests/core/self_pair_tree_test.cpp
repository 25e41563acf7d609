// The self-pair broad phase against brute force: with no bound it visits every allowed pair
// exactly once and nothing else; searching for the least box gap with a falling bound it finds
// the brute-force least; and it visits far fewer pairs than there are on a chain. Sizes up to
// kDirectParts take the plain loop, larger ones the tree: the cases cover both.
#include <gtest/gtest.h>

#include <random>
#include <set>

#include "varplan/kit/broad_phase/self_pair_tree.h"

namespace varplan {
namespace {

using Tree = SelfPairTree<2>;
using Vector = Tree::Vector;

double boxGap(const Vector& alo, const Vector& ahi, const Vector& blo, const Vector& bhi) {
  return (blo - ahi).cwiseMax(alo - bhi).cwiseMax(0.0).norm();
}

struct RandomScene {
  std::vector<Vector> lo, hi;
  std::vector<std::pair<int, int>> allowed;
  RandomScene(int parts, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> centre(-10.0, 10.0), size(0.1, 2.0), coin(0.0, 1.0);
    for (int k = 0; k < parts; ++k) {
      const Vector c(centre(rng), centre(rng)), h(size(rng), size(rng));
      lo.push_back(c - h);
      hi.push_back(c + h);
    }
    for (int a = 0; a < parts; ++a) {
      for (int b = a + 1; b < parts; ++b) {
        if (coin(rng) < 0.6) allowed.emplace_back(coin(rng) < 0.5 ? std::pair{a, b} : std::pair{b, a});
      }
    }
  }
};

TEST(SelfPairTree, UnboundedSearchVisitsEveryAllowedPairOnce) {
  for (int parts : {0, 1, 2, 3, 7, 16, 33, 57, 100}) {
    const RandomScene scene(parts, 7u + static_cast<unsigned>(parts));
    const Tree tree(parts, scene.allowed);
    Tree::Boxes boxes;
    tree.setBoxes(scene.lo, scene.hi, boxes);
    std::multiset<std::pair<int, int>> visited;
    const double infinity = std::numeric_limits<double>::infinity();
    tree.search(
        boxes, 0.0, [&] { return infinity; },
        [&](int a, int b) {
          visited.emplace(a, b);
          return false;
        });
    std::multiset<std::pair<int, int>> expected;
    for (auto [a, b] : scene.allowed) expected.emplace(std::min(a, b), std::max(a, b));
    EXPECT_EQ(visited, expected) << parts << " parts";
    EXPECT_EQ(tree.pairCount(), static_cast<std::int64_t>(expected.size()));
  }
}

TEST(SelfPairTree, FindsTheLeastGapOfTheAllowedPairs) {
  for (unsigned seed = 1; seed <= 50; ++seed) {
    const int parts = seed % 2 == 0 ? 24 : 80;  // the plain loop and the tree
    const RandomScene scene(parts, seed);
    const Tree tree(parts, scene.allowed);
    Tree::Boxes boxes;
    tree.setBoxes(scene.lo, scene.hi, boxes);
    double brute = std::numeric_limits<double>::infinity();
    for (auto [a, b] : scene.allowed) {
      brute = std::min(brute, boxGap(scene.lo[a], scene.hi[a], scene.lo[b], scene.hi[b]) + 0.5);
    }
    double best = std::numeric_limits<double>::infinity();
    const double offset = 0.3;  // the gap less it must beat best (a padding, say)
    tree.search(
        boxes, offset, [&] { return best; },
        [&](int a, int b) {
          best = std::min(best, boxGap(scene.lo[a], scene.hi[a], scene.lo[b], scene.hi[b]) + 0.5);
          return false;
        });
    EXPECT_EQ(best, brute) << "seed " << seed;
  }
}

TEST(SelfPairTree, VisitsOverlappingBoxesWhateverTheBound) {
  // Parts 0 and 2 overlap, the others lie apart along x: with a bound below every gap (a
  // penetration found already, say) only the overlapping pair can be deeper.
  for (int parts : {4, 40}) {
    std::vector<Vector> lo, hi;
    std::vector<std::pair<int, int>> allowed;
    for (int k = 0; k < parts; ++k) {
      lo.emplace_back(10.0 * k, 0.0);
      hi.emplace_back(10.0 * k + 1.0, 1.0);
      for (int j = k + 1; j < parts; ++j) allowed.emplace_back(k, j);
    }
    lo[2] = Vector(0.5, 0.5);
    hi[2] = Vector(2.0, 2.0);
    const Tree tree(parts, allowed);
    Tree::Boxes boxes;
    tree.setBoxes(lo, hi, boxes);
    std::vector<std::pair<int, int>> visited;
    tree.search(
        boxes, 0.0, [] { return -1.0; },
        [&](int a, int b) {
          visited.emplace_back(a, b);
          return false;
        });
    EXPECT_EQ(visited, (std::vector<std::pair<int, int>>{{0, 2}})) << parts << " parts";
  }
}

TEST(SelfPairTree, StopsWhenAPairSaysSo) {
  for (int parts : {16, 48}) {
    const RandomScene scene(parts, 3);
    const Tree tree(parts, scene.allowed);
    Tree::Boxes boxes;
    tree.setBoxes(scene.lo, scene.hi, boxes);
    int calls = 0;
    tree.search(
        boxes, 0.0, [] { return std::numeric_limits<double>::infinity(); },
        [&](int, int) { return ++calls == 3; });
    EXPECT_EQ(calls, 3) << parts << " parts";
  }
}

TEST(SelfPairTree, AStraightChainVisitsFewPairs) {
  // 128 unit links along x, every pair but neighbours allowed: the nearest allowed pairs are one
  // link apart, so a search for the least gap need not look at links further away.
  const int parts = 128;
  std::vector<Vector> lo, hi;
  std::vector<std::pair<int, int>> allowed;
  for (int k = 0; k < parts; ++k) {
    lo.emplace_back(k, -0.1);
    hi.emplace_back(k + 1.0, 0.1);
    for (int j = k + 2; j < parts; ++j) allowed.emplace_back(k, j);
  }
  const Tree tree(parts, allowed);
  Tree::Boxes boxes;
  tree.setBoxes(lo, hi, boxes);
  double best = std::numeric_limits<double>::infinity();
  int visits = 0;
  tree.search(
      boxes, 0.0, [&] { return best; },
      [&](int a, int b) {
        ++visits;
        best = std::min(best, boxGap(lo[a], hi[a], lo[b], hi[b]));
        return false;
      });
  EXPECT_DOUBLE_EQ(best, 1.0);
  EXPECT_LT(visits, parts * 4) << "of " << allowed.size() << " pairs";
}

TEST(SelfPairTree, RefusesPairsOutOfRange) {
  EXPECT_THROW(Tree(3, {{0, 3}}), std::invalid_argument);
  EXPECT_THROW(Tree(3, {{1, 1}}), std::invalid_argument);
  const Tree tree(3, {{0, 2}});
  Tree::Boxes boxes;
  EXPECT_THROW(tree.setBoxes({Vector::Zero()}, {Vector::Zero()}, boxes), std::invalid_argument);
}

}  // namespace
}  // namespace varplan
