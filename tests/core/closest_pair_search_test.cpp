// closestPair, the pair loop of the 3D backends: its answer is the least exact distance over the
// pairs, and neither the queue's hint from an earlier search (which splits the queue) nor
// refinement changes which pairs it asks or what it returns.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <set>
#include <tuple>

#include "varplan/kit/spatial/closest_pair_search.h"

namespace varplan {
namespace {

Aabb randomBox(std::mt19937& rng) {
  std::uniform_real_distribution<double> corner(-1.0, 1.0), size(0.01, 0.3);
  Aabb box;
  box.lo = Eigen::Vector3d(corner(rng), corner(rng), corner(rng));
  box.hi = box.lo + Eigen::Vector3d(size(rng), size(rng), size(rng));
  return box;
}

/** Boxes and a made-up exact distance per pair: its box gap plus a fixed extra, so that box
 *  bounds hold and pairs whose boxes meet have distances of either sign. */
struct Scene {
  std::vector<Aabb> robot, obstacles;
  std::vector<std::pair<int, int>> self_pairs;
  double overlap_shift = 0.0;  ///< how far pairs whose boxes meet may come below 0
  double extra(const CandidatePair& pair) const {
    const double x = std::sin(12.9898 * pair.a + 78.233 * pair.b + (pair.self ? 3.0 : 0.0)) * 43758.5453;
    return 0.05 * (x - std::floor(x)) - (gapOf(pair) > 0.0 ? 0.0 : overlap_shift);
  }
  double gapOf(const CandidatePair& pair) const {
    return gap(robot[std::size_t(pair.a)],
               pair.self ? robot[std::size_t(pair.b)] : obstacles[std::size_t(pair.b)]);
  }
};

Scene randomScene(unsigned seed) {
  std::mt19937 rng(seed);
  Scene scene;
  scene.overlap_shift = seed % 2 == 0 ? 0.0 : 0.02;
  for (int i = 0; i < 30; ++i) scene.robot.push_back(randomBox(rng));
  for (int i = 0; i < 12; ++i) scene.obstacles.push_back(randomBox(rng));
  for (int a = 0; a < 30; ++a) {
    for (int b = a + 2; b < 30; b += 3) scene.self_pairs.emplace_back(a, b);
  }
  return scene;
}

struct Outcome {
  double distance;
  int a, b;
  std::vector<std::tuple<bool, int, int>> asked;  ///< the exact queries, in order
};

Outcome search(const Scene& scene, PairQueue& queue, double padding, double stop_at, double ignore_above,
               bool refined) {
  Outcome out{};
  auto exact = [&](const CandidatePair& pair, double) {
    out.asked.emplace_back(pair.self, pair.a, pair.b);
    DistanceResult result;
    result.distance = scene.gapOf(pair) + scene.extra(pair) - (pair.self ? 2.0 : 1.0) * padding;
    result.body_a.index = pair.a;
    result.body_b.index = pair.b;
    return result;
  };
  auto refine = [&](const CandidatePair& pair, double) {
    return scene.gapOf(pair) + scene.extra(pair) - 0.001 -
           (pair.self ? 2.0 : 1.0) * padding;  // below exact()
  };
  const DistanceResult best = refined ? closestPair(scene.robot, scene.obstacles, scene.self_pairs, padding,
                                                    exact, queue, stop_at, ignore_above, refine)
                                      : closestPair(scene.robot, scene.obstacles, scene.self_pairs, padding,
                                                    exact, queue, stop_at, ignore_above);
  out.distance = best.distance;
  out.a = best.body_a.index;
  out.b = best.body_b.index;
  return out;
}

double bruteForce(const Scene& scene, double padding) {
  double least = std::numeric_limits<double>::infinity();
  for (int a = 0; a < int(scene.robot.size()); ++a) {
    for (int o = 0; o < int(scene.obstacles.size()); ++o) {
      const CandidatePair pair{a, o, false};
      least = std::min(least, scene.gapOf(pair) + scene.extra(pair) - padding);
    }
  }
  for (const auto& [a, b] : scene.self_pairs) {
    const CandidatePair pair{a, b, true};
    least = std::min(least, scene.gapOf(pair) + scene.extra(pair) - 2.0 * padding);
  }
  return least;
}

TEST(ClosestPairSearchTest, FindsTheLeastExactDistanceOverEveryPair) {
  for (unsigned seed = 0; seed < 50; ++seed) {
    const Scene scene = randomScene(seed);
    for (bool refined : {false, true}) {
      PairQueue queue;
      const Outcome found = search(scene, queue, 0.01, -std::numeric_limits<double>::infinity(),
                                   std::numeric_limits<double>::infinity(), refined);
      EXPECT_DOUBLE_EQ(found.distance, bruteForce(scene, 0.01)) << "seed " << seed << " refined " << refined;
      const std::set<std::tuple<bool, int, int>> distinct(found.asked.begin(), found.asked.end());
      EXPECT_EQ(distinct.size(), found.asked.size()) << "a pair was asked twice";
      EXPECT_LT(found.asked.size(), scene.robot.size() * scene.obstacles.size() + scene.self_pairs.size());
    }
  }
}

TEST(ClosestPairSearchTest, AnEarlierSearchsHintChangesNeitherTheAnswerNorThePairsAsked) {
  const double inf = std::numeric_limits<double>::infinity();
  for (unsigned seed = 0; seed < 50; ++seed) {
    const Scene scene = randomScene(seed);
    for (bool refined : {false, true}) {
      for (const auto& [stop_at, ignore_above] :
           {std::pair(-inf, inf), std::pair(0.0, inf), std::pair(-inf, 0.05)}) {
        PairQueue fresh;
        const Outcome reference = search(scene, fresh, 0.01, stop_at, ignore_above, refined);
        for (double hint : {-0.5, 0.0, 1e-4, 0.02, 0.1, 1.0, inf}) {
          PairQueue warm;
          warm.last_best = hint;
          const Outcome found = search(scene, warm, 0.01, stop_at, ignore_above, refined);
          EXPECT_EQ(found.distance, reference.distance) << "seed " << seed << " hint " << hint;
          EXPECT_EQ(found.a, reference.a);
          EXPECT_EQ(found.b, reference.b);
          EXPECT_EQ(found.asked, reference.asked) << "seed " << seed << " hint " << hint;
        }
      }
    }
  }
}

}  // namespace
}  // namespace varplan
