// Cost of one distance query per 3D backend: the Panda (meshes) in a MotionBenchMaker
// bookshelf scene (4 boxes, 3 cylinders), at collision-free random configurations. Backend 3
// is spheres with VAMP's spherized Panda as its sphere file (completed where it leaves a mesh
// uncovered); backend 4 is bullet with coarse hulls (coarse_tolerance 0.01, its default until
// session 17 of wave 2; backend 1 has none, the default now); backend 5 is
// fcl on the meshes' triangles (mesh_model: triangles; backend 0 models them by their hulls).
#include <benchmark/benchmark.h>

#include <random>

#include "support/mbm_scene.h"

namespace varplan::test {
namespace {

const char* const kBackends[] = {"fcl", "bullet", "spheres"};

struct PandaScene {
  PluginRegistry registry;
  std::unique_ptr<RobotModel> robot;
  World world;
  std::vector<std::unique_ptr<CollisionBackend>> backends;
  std::vector<Eigen::VectorXd> configurations;

  PandaScene() {
    registry.loadFrom(PluginRegistry::defaultSearchPath());
    MbmScene scene = loadMbmScene(registry, "panda", "bookshelf_small_panda", "0001");
    robot = std::move(scene.robot);
    world = std::move(scene.world);
    for (const char* name : kBackends)
      backends.push_back(registry.createCollisionBackend(name, *robot, world, {}));
    CollisionOptions with_file;
    with_file.parameters =
        ParameterSet({ParameterSpec{"sphere_file", std::string(), ""}}, "collision_backend.spheres");
    with_file.parameters.set("sphere_file",
                             std::string(VARPLAN_SOURCE_DIR "/robots/panda/panda_spherized.urdf"), "");
    backends.push_back(registry.createCollisionBackend("spheres", *robot, world, with_file));
    CollisionOptions coarse_hulls;
    coarse_hulls.parameters =
        ParameterSet({ParameterSpec{"coarse_tolerance", 0.0, ""}}, "collision_backend.bullet");
    coarse_hulls.parameters.set("coarse_tolerance", 0.01, "");  // coarse hulls, as until session 17
    backends.push_back(registry.createCollisionBackend("bullet", *robot, world, coarse_hulls));
    CollisionOptions triangles;
    triangles.parameters =
        ParameterSet({ParameterSpec{"mesh_model", std::string(), ""}}, "collision_backend.fcl");
    triangles.parameters.set("mesh_model", std::string("triangles"), "");
    backends.push_back(registry.createCollisionBackend("fcl", *robot, world, triangles));
    std::mt19937 rng(1);
    while (configurations.size() < 256) {
      Eigen::VectorXd q(robot->dof());
      for (int j = 0; j < q.size(); ++j) {
        q[j] = std::uniform_real_distribution<double>(robot->jointLimit(j).lower,
                                                      robot->jointLimit(j).upper)(rng);
      }
      if (!backends.back()->inCollision(q)) configurations.push_back(q);  // free for the true meshes
    }
  }
};

const PandaScene& scene() {
  static const PandaScene instance;
  return instance;
}

void BM_PandaDistance(benchmark::State& state) {
  const CollisionBackend& backend = *scene().backends[std::size_t(state.range(0))];
  const bool gradient = state.range(1) != 0;
  state.SetLabel(backend.name());
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(backend.distance(scene().configurations[k++ % 256], gradient));
  }
}
BENCHMARK(BM_PandaDistance)->ArgsProduct({{0, 1, 2, 3, 4, 5}, {0, 1}})->ArgNames({"backend", "gradient"});

void BM_PandaInCollision(benchmark::State& state) {
  const CollisionBackend& backend = *scene().backends[std::size_t(state.range(0))];
  state.SetLabel(backend.name());
  std::size_t k = 0;
  for (auto _ : state) benchmark::DoNotOptimize(backend.inCollision(scene().configurations[k++ % 256]));
}
BENCHMARK(BM_PandaInCollision)->Arg(0)->Arg(1)->Arg(2)->Arg(3)->Arg(4)->Arg(5)->ArgNames({"backend"});

}  // namespace
}  // namespace varplan::test

BENCHMARK_MAIN();
