// Cost of one planar distance query: a 12-link chain among 4 obstacles (the paper's
// largest case), at random configurations, with and without the gradient; and a chain of
// N links of the same total reach in that world against N, for the query's growth.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <random>

#include "support/planar_fixtures.h"

namespace varplan::test {
namespace {

World fourObstacles() {
  World world;
  world.obstacles.push_back(square(30, 20, 8));
  world.obstacles.push_back(polygonBody({{-40, 10}, {-28, 14}, {-34, 26}}));
  world.obstacles.push_back(polygonBody({{10, -45}, {25, -45}, {25, -30}, {17, -38}, {10, -30}}));  // concave
  world.obstacles.push_back(square(-20, -40, 10));
  world.bounds = PlanarBounds{{-80, -80}, {80, 80}};
  return world;
}

struct Scene12 {
  std::unique_ptr<planar_chain::PlanarChainModel> chain =
      makeChain({8, 8, 7, 7, 6, 6, 6, 6, 5, 5, 4, 4}, 2.0);
  World world = fourObstacles();
  std::unique_ptr<planar_polygon::PlanarPolygonBackend> backend;
  std::vector<Eigen::VectorXd> configurations;

  Scene12() {
    backend = std::make_unique<planar_polygon::PlanarPolygonBackend>(*chain, world, CollisionOptions{});
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> angle(-0.6, 0.6);  // mostly unfolded, like planning poses
    for (int k = 0; k < 256; ++k) {
      Eigen::VectorXd q(12);
      for (int j = 0; j < 12; ++j) q[j] = angle(rng);
      configurations.push_back(q);
    }
  }
};

void BM_PlanarDistance12Link4Obstacles(benchmark::State& state) {
  static const Scene12 scene;
  const bool gradient = state.range(0) != 0;
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        scene.backend->distance(scene.configurations[k++ % scene.configurations.size()], gradient));
  }
}
BENCHMARK(BM_PlanarDistance12Link4Obstacles)->Arg(0)->Arg(1)->ArgNames({"gradient"});

void BM_PlanarInCollision12Link4Obstacles(benchmark::State& state) {
  static const Scene12 scene;
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        scene.backend->inCollision(scene.configurations[k++ % scene.configurations.size()]));
  }
}
BENCHMARK(BM_PlanarInCollision12Link4Obstacles);

/** N links of total reach 60 and width 0.3 of a link (at most 2), bent by random angles whose
 *  spread falls as 1/N, so the chain keeps its overall shape as N grows. */
void BM_PlanarDistanceVersusLinks(benchmark::State& state) {
  const int links = static_cast<int>(state.range(0));
  const double length = 60.0 / links;
  const auto chain =
      makeChain(std::vector<double>(static_cast<std::size_t>(links), length), std::min(2.0, 0.3 * length));
  const World world = fourObstacles();
  const planar_polygon::PlanarPolygonBackend backend(*chain, world, CollisionOptions{});
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> angle(-7.2 / links, 7.2 / links);
  std::vector<Eigen::VectorXd> configurations;
  for (int k = 0; k < 64; ++k) {
    Eigen::VectorXd q(links);
    for (int j = 0; j < links; ++j) q[j] = angle(rng);
    configurations.push_back(q);
  }
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(backend.distance(configurations[k++ % configurations.size()], true));
  }
}
BENCHMARK(BM_PlanarDistanceVersusLinks)->RangeMultiplier(2)->Range(4, 256)->ArgNames({"links"});

}  // namespace
}  // namespace varplan::test

BENCHMARK_MAIN();
