// The parts of one relaxation iteration against DOF, each timed alone on the swing scene
// (support/swing_scene.h) with a potential every midpoint feels (d0 = 200, c1 = 1), so that
// the growth of each can be fitted: the residual (a distance and its gradient at every
// midpoint), the Jacobian (the potential's second derivative in Gauss-Newton form, the
// default, or by finite differences, and the sparse assembly), the band LU that KINSOL
// factorises (SUNDIALS, the same sizes and bandwidths), and the certified admissibility
// check of the iterate (the whole continuous path above the relaxation's floor: at the path's
// own clearance, as the paper's pipeline sets it, or 10 % below it, as the default pipeline
// does when it keeps a clearance).
#include <benchmark/benchmark.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_band.h>
#include <sunmatrix/sunmatrix_band.h>

#include <memory>

#include "support/swing_scene.h"
#include "varplan/kit/solver/finite_difference_equations.h"
#include "varplan/pipeline/variational.h"

namespace varplan::test {
namespace {

/** The scene's relaxation problem at its seed, as optimizePath() poses it. */
struct PartsScene {
  SwingScene scene;
  std::unique_ptr<VariationalBvp> problem;
  Eigen::MatrixXd Z;

  PartsScene(int dof, int points, HessianKind hessian, double floor_slack = 0.0) : scene(dof, points) {
    VariationalSettings settings;
    settings.weights = Eigen::VectorXd::Ones(dof);
    settings.d0 = 200.0;
    settings.c1 = 1.0;
    settings.hessian = hessian;
    // The floor optimizePath() sets: the seed's clearance (the peak-force distance is far above),
    // less the slack.
    const double clearance = scene.checker->pathDistance(scene.seed).lower_bound;
    const double floor = (1.0 - floor_slack) * clearance - PathChecker::kAbsTolerance;
    problem = std::make_unique<VariationalBvp>(*scene.checker, settings, uniformParameters(scene.seed.size()),
                                               floor);
    Z = problem->meshSolution(scene.seed);
  }
};

constexpr int kPoints = 100;

void BM_Residual(benchmark::State& state) {
  const PartsScene parts(static_cast<int>(state.range(0)), kPoints, HessianKind::GaussNewton);
  for (auto _ : state) benchmark::DoNotOptimize(fdeResidual(*parts.problem, parts.Z).data());
}

void jacobian(benchmark::State& state, HessianKind hessian) {
  const PartsScene parts(static_cast<int>(state.range(0)), kPoints, hessian);
  const FdeLayout layout(*parts.problem);
  for (auto _ : state) benchmark::DoNotOptimize(fdeJacobian(*parts.problem, layout, parts.Z).nonZeros());
}
void BM_JacobianGaussNewton(benchmark::State& state) {
  jacobian(state, HessianKind::GaussNewton);
}
void BM_JacobianFiniteDifferences(benchmark::State& state) {
  jacobian(state, HessianKind::FiniteDifferences);
}

/** SUNDIALS' band LU of the iteration's Jacobian, as the kinsol plugin sets it up. */
void BM_BandFactorisation(benchmark::State& state) {
  const PartsScene parts(static_cast<int>(state.range(0)), kPoints, HessianKind::GaussNewton);
  const FdeLayout layout(*parts.problem);
  const Eigen::SparseMatrix<double> jac = fdeJacobian(*parts.problem, layout, parts.Z);
  SUNContext context = nullptr;
  SUNContext_Create(nullptr, &context);
  const sunindextype n = layout.unknowns();
  N_Vector x = N_VNew_Serial(n, context);
  SUNMatrix assembled = SUNBandMatrix(n, layout.upperBandwidth(), layout.lowerBandwidth(), context);
  SUNMatrix work = SUNBandMatrix(n, layout.upperBandwidth(), layout.lowerBandwidth(), context);
  SUNLinearSolver solver = SUNLinSol_Band(x, work, context);
  SUNMatZero(assembled);
  for (int column = 0; column < jac.outerSize(); ++column) {
    for (Eigen::SparseMatrix<double>::InnerIterator it(jac, column); it; ++it) {
      SM_ELEMENT_B(assembled, it.row(), column) = it.value();
    }
  }
  SUNLinSolInitialize(solver);
  for (auto _ : state) {
    state.PauseTiming();
    SUNMatCopy(assembled, work);  // the LU works in place
    state.ResumeTiming();
    if (SUNLinSolSetup(solver, work) != 0) state.SkipWithError("singular Jacobian");
  }
  state.counters["unknowns"] = static_cast<double>(n);
  SUNLinSolFree(solver);
  SUNMatDestroy(work);
  SUNMatDestroy(assembled);
  N_VDestroy(x);
  SUNContext_Free(&context);
}

void admissible(benchmark::State& state, double floor_slack) {
  const PartsScene parts(static_cast<int>(state.range(0)), kPoints, HessianKind::GaussNewton, floor_slack);
  for (auto _ : state) {
    if (!parts.problem->admissible(parts.Z)) state.SkipWithError("the seed is not admissible");
  }
}
void BM_AdmissibleAtClearance(benchmark::State& state) {
  admissible(state, 0.0);
}
void BM_AdmissibleBelowClearance(benchmark::State& state) {
  admissible(state, 0.1);  // kFloorSlack of variational.cpp
}

void versusDof(benchmark::internal::Benchmark* b) {
  for (int dof : {2, 4, 8, 16, 32, 64}) b->Arg(dof);
  b->ArgNames({"dof"})->Unit(benchmark::kMillisecond);
}

BENCHMARK(BM_Residual)->Apply(versusDof)->Name("Part/residual");
BENCHMARK(BM_JacobianGaussNewton)->Apply(versusDof)->Name("Part/jacobian/gauss_newton");
BENCHMARK(BM_JacobianFiniteDifferences)->Apply(versusDof)->Name("Part/jacobian/finite_differences");
BENCHMARK(BM_BandFactorisation)->Apply(versusDof)->Name("Part/band_factorisation");
BENCHMARK(BM_AdmissibleAtClearance)->Apply(versusDof)->Name("Part/admissible/at_clearance");
BENCHMARK(BM_AdmissibleBelowClearance)->Apply(versusDof)->Name("Part/admissible/below_clearance");

}  // namespace
}  // namespace varplan::test

BENCHMARK_MAIN();
