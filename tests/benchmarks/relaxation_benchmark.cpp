// Cost of the variational relaxation versus degrees of freedom and mesh points: one
// solver iteration, and a whole optimisation, with each BVP solver plugin. The chain
// (total reach 60) swings a quarter turn along a wavy seed that the relaxation
// straightens; the one obstacle is far away, so every iteration does the same work
// (distances and gradients at every midpoint, the Jacobian, the factorisation and the
// certified admissibility check) and the times compare across sizes. The "felt" variants
// reach the obstacle with the potential, so the Jacobian pays for its second derivative:
// 2N more distance queries per midpoint (finite_differences) or none (gauss_newton); its
// krylov variant solves the Newton step by GMRES instead of the band LU.
#include <benchmark/benchmark.h>

#include "support/swing_scene.h"
#include "varplan/pipeline/variational.h"
#include "varplan/plugin/plugin_registry.h"

namespace varplan::test {
namespace {

PluginRegistry& registry() {
  static PluginRegistry instance = [] {
    PluginRegistry r;
    r.loadFrom(PluginRegistry::defaultSearchPath());
    return r;
  }();
  return instance;
}

/** How far the potential reaches: with the paper's constants the far obstacle exerts no force
 *  (the potential's Hessian is skipped); with d0 = 200 and a gentle c1 = 1 every midpoint feels
 *  it and the relaxation still straightens, so the Jacobian takes the potential's second
 *  derivative in the selected form. */
struct Potential {
  double d0 = 0.1;
  double c1 = 1.0e30;
  HessianKind hessian = HessianKind::FiniteDifferences;
  /** variational.clearance: with one the floor sits kFloorSlack below the path's clearance, as in
   *  the default pipeline; with none at it, as in the paper's. */
  double clearance = 0.0;
};

void relaxation(benchmark::State& state, const std::string& solver_name, int iterations,
                Potential potential = {}, const std::string& linear_solver = "band") {
  const int dof = static_cast<int>(state.range(0));
  const int points = static_cast<int>(state.range(1));
  const SwingScene scene(dof, points);
  auto solver = registry().createBvpSolver(solver_name);
  ParameterSet parameters(registry().info(PluginKind::BvpSolver, solver_name, "bench").parameters);
  if (solver_name == "kinsol") parameters.set("linear_solver", linear_solver, "bench");
  VariationalSettings settings;
  settings.weights = Eigen::VectorXd::Ones(dof);
  settings.d0 = potential.d0;
  settings.c1 = potential.c1;
  settings.hessian = potential.hessian;
  settings.clearance = potential.clearance;
  BvpOptions options;
  options.max_iterations = iterations;
  int done = 0;
  for (auto _ : state) {
    const OptimizationOutcome outcome =
        optimizePath(*scene.checker, scene.seed, settings, *solver, parameters, options);
    done = outcome.solver.iterations;
    benchmark::DoNotOptimize(outcome.path.data());
  }
  state.counters["iterations"] = done;
  state.SetComplexityN(points);
}

void BM_OneIterationKinsol(benchmark::State& state) {
  relaxation(state, "kinsol", 1);
}
void BM_OneIterationNewton(benchmark::State& state) {
  relaxation(state, "newton", 1);
}
void BM_OneIterationFeltFiniteDifferences(benchmark::State& state) {
  relaxation(state, "kinsol", 1, {200.0, 1.0, HessianKind::FiniteDifferences});
}
void BM_OneIterationFeltGaussNewton(benchmark::State& state) {
  relaxation(state, "kinsol", 1, {200.0, 1.0, HessianKind::GaussNewton});
}
void BM_OneIterationFeltGaussNewtonKrylov(benchmark::State& state) {
  relaxation(state, "kinsol", 1, {200.0, 1.0, HessianKind::GaussNewton}, "krylov");
}
// A clearance of 1 (1.7 % of the reach; the Panda's default 2 cm is 2 % of its).
void BM_OneIterationClearanceBand(benchmark::State& state) {
  relaxation(state, "kinsol", 1, {200.0, 1.0, HessianKind::GaussNewton, 1.0}, "band");
}
void BM_OneIterationClearanceKrylov(benchmark::State& state) {
  relaxation(state, "kinsol", 1, {200.0, 1.0, HessianKind::GaussNewton, 1.0}, "krylov");
}
void BM_FullOptimizationKinsol(benchmark::State& state) {
  relaxation(state, "kinsol", 100);
}
void BM_FullOptimizationNewton(benchmark::State& state) {
  relaxation(state, "newton", 100);
}

void versusDof(benchmark::internal::Benchmark* b) {
  for (int dof : {2, 4, 8, 16, 32}) b->Args({dof, 100});
  b->Unit(benchmark::kMillisecond);
}
/** Up to 64 DOF, where the band LU's O(M N^3) shows. */
void versusWideDof(benchmark::internal::Benchmark* b) {
  for (int dof : {2, 4, 8, 16, 32, 64}) b->Args({dof, 100});
  b->Unit(benchmark::kMillisecond);
}
void versusMesh(benchmark::internal::Benchmark* b) {
  for (int points : {25, 50, 100, 200, 400, 800}) b->Args({8, points});
  b->Unit(benchmark::kMillisecond)->Complexity();
}

BENCHMARK(BM_OneIterationKinsol)->Apply(versusDof)->Name("OneIteration/kinsol/dof");
BENCHMARK(BM_OneIterationNewton)->Apply(versusDof)->Name("OneIteration/newton/dof");
BENCHMARK(BM_OneIterationKinsol)->Apply(versusMesh)->Name("OneIteration/kinsol/mesh");
BENCHMARK(BM_OneIterationNewton)->Apply(versusMesh)->Name("OneIteration/newton/mesh");
BENCHMARK(BM_OneIterationFeltFiniteDifferences)
    ->Apply(versusDof)
    ->Name("OneIteration/felt/finite_differences/dof");
BENCHMARK(BM_OneIterationFeltGaussNewton)->Apply(versusWideDof)->Name("OneIteration/felt/gauss_newton/dof");
BENCHMARK(BM_OneIterationFeltGaussNewtonKrylov)
    ->Apply(versusWideDof)
    ->Name("OneIteration/felt/gauss_newton/krylov/dof");
BENCHMARK(BM_OneIterationClearanceBand)->Apply(versusDof)->Name("OneIteration/clearance/band/dof");
BENCHMARK(BM_OneIterationClearanceKrylov)->Apply(versusDof)->Name("OneIteration/clearance/krylov/dof");
BENCHMARK(BM_FullOptimizationKinsol)->Apply(versusDof)->Name("FullOptimization/kinsol/dof");
BENCHMARK(BM_FullOptimizationNewton)->Apply(versusDof)->Name("FullOptimization/newton/dof");
BENCHMARK(BM_FullOptimizationKinsol)->Apply(versusMesh)->Name("FullOptimization/kinsol/mesh");

}  // namespace
}  // namespace varplan::test

BENCHMARK_MAIN();
