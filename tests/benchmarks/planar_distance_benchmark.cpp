// Cost of one planar distance query: a 12-link chain among 4 obstacles (the paper's
// largest case), at random configurations, with and without the gradient.
#include <benchmark/benchmark.h>

#include <random>

#include "support/planar_fixtures.h"

namespace varplan::test {
namespace {

struct Scene12 {
  std::unique_ptr<planar_chain::PlanarChainModel> chain =
      makeChain({8, 8, 7, 7, 6, 6, 6, 6, 5, 5, 4, 4}, 2.0);
  World world;
  std::unique_ptr<planar_polygon::PlanarPolygonBackend> backend;
  std::vector<Eigen::VectorXd> configurations;

  Scene12() {
    world.obstacles.push_back(square(30, 20, 8));
    world.obstacles.push_back(polygonBody({{-40, 10}, {-28, 14}, {-34, 26}}));
    world.obstacles.push_back(
        polygonBody({{10, -45}, {25, -45}, {25, -30}, {17, -38}, {10, -30}}));  // concave
    world.obstacles.push_back(square(-20, -40, 10));
    world.bounds = PlanarBounds{{-80, -80}, {80, 80}};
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

}  // namespace
}  // namespace varplan::test

BENCHMARK_MAIN();
