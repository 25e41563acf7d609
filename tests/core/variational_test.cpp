// The variational BVP: the potential's derivatives, the finite-difference residual by
// hand, its Jacobian against finite differences, and every BVP solver plugin on a
// problem with a known solution and on one whose iterates are refused.
#include "varplan/pipeline/variational.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "support/finite_difference.h"
#include "support/planar_fixtures.h"
#include "varplan/kit/solver/finite_difference_equations.h"
#include "varplan/plugin/path_utils.h"
#include "varplan/plugin/plugin_registry.h"

#include "support/installed_plugins.h"

namespace varplan::test {
namespace {

TEST(PaperPotential, DerivativesMatchFiniteDifferences) {
  constexpr double c1 = 1e30, c2 = 1.0, d0 = 0.1, h = 1e-7;
  for (double d : {0.02, 0.07, 0.15, 0.3, 0.6}) {
    const PotentialValue p = paperPotential(d, c1, c2, d0);
    EXPECT_NEAR(p.value, c1 * std::exp(-(d / d0) * (d / d0)), 1e-12 * c1);
    const double first =
        centralDerivative([&](double x) { return paperPotential(x, c1, c2, d0).value; }, d, h);
    const double second =
        centralDerivative([&](double x) { return paperPotential(x, c1, c2, d0).first; }, d, h);
    EXPECT_NEAR(p.first, first, 1e-6 * std::abs(first) + 1e-300);  // relative: O(h^2 P''') / P'
    EXPECT_NEAR(p.second, second, 1e-5 * std::abs(second) + 1e-300);
  }
  const PotentialValue inside = paperPotential(-0.1, c1, c2, d0);
  EXPECT_EQ(inside.value, c1);  // eq. (6): c1 in collision, with zero gradient
  EXPECT_EQ(inside.first, 0.0);
  EXPECT_NEAR(peakForceDistance(c2, d0), 0.1 / std::sqrt(2.0), 1e-15);
}

/** One link of length 10 and width 2 beside a wall whose face is at x = 10.05. */
struct OneLinkWall {
  std::unique_ptr<planar_chain::PlanarChainModel> chain = makeChain({10});
  World world;
  std::unique_ptr<planar_polygon::PlanarPolygonBackend> backend;
  std::unique_ptr<PathChecker> checker;
  OneLinkWall() {
    world.obstacles.push_back(polygonBody({{10.05, -5}, {12, -5}, {12, 5}, {10.05, 5}}));
    backend = std::make_unique<planar_polygon::PlanarPolygonBackend>(*chain, world, CollisionOptions{});
    checker = std::make_unique<PathChecker>(*chain, *backend);
  }
};

TEST(VariationalResidual, OneJointByHand) {
  OneLinkWall scene;
  VariationalSettings settings;
  settings.c1 = 1.0;  // small enough to read the numbers
  settings.weights = Eigen::VectorXd::Constant(1, 2.0);
  const Eigen::Vector3d mesh(0.0, 0.5, 1.0);
  const VariationalBvp paper(*scene.checker, settings, mesh);
  // Z columns (q, Y): the midpoint of points 1 and 2 is q = 0.01.
  Eigen::MatrixXd Z(2, 3);
  Z << 0.0, 0.005, 0.015, 0.3, 0.2, 0.4;
  const Eigen::VectorXd residual = fdeResidual(paper, Z);
  ASSERT_EQ(residual.size(), 4);
  // dP/dq by hand: for small q > 0 the link corner (10, -1) is nearest to the wall face, so
  // d = 10.05 - 10 cos q - sin q and dd/dq = 10 sin q - cos q.
  auto force = [&](double q) {
    const double d = 10.05 - 10 * std::cos(q) - std::sin(q);
    const double dd = 10 * std::sin(q) - std::cos(q);
    return paperPotential(d, 1.0, 1.0, 0.1).first * dd;
  };
  // Eq. (15): q_k - q_{k-1} - h (Y_k + Y_{k-1}) / 2.
  EXPECT_NEAR(residual[0], 0.005 - 0.5 * 0.25, 1e-15);
  EXPECT_NEAR(residual[2], 0.010 - 0.5 * 0.30, 1e-15);
  // Eq. (16) with W = 2: Y_k - Y_{k-1} + h W^-1 dP/dq at the midpoint (paper sign).
  EXPECT_NEAR(residual[1], -0.1 + 0.5 * 0.5 * force(0.0025), 1e-9);
  EXPECT_NEAR(residual[3], 0.2 + 0.5 * 0.5 * force(0.01), 1e-9);
  // The penalty formulation flips the sign of the force term only.
  settings.formulation = Formulation::Penalty;
  const VariationalBvp penalty(*scene.checker, settings, mesh);
  const Eigen::VectorXd flipped = fdeResidual(penalty, Z);
  EXPECT_NEAR(flipped[3], 0.2 - 0.5 * 0.5 * force(0.01), 1e-9);
  EXPECT_NEAR(flipped[2], residual[2], 1e-15);
}

TEST(VariationalResidual, HessianFormsByHand) {
  // One joint beside the wall: d = 10.05 - 10 cos q - sin q, d' = 10 sin q - cos q and
  // d'' = 10 cos q + sin q, so dg/dq = -s W^-1 (P'' d'^2 + P' d'') (paper sign s = +1);
  // gauss_newton keeps P'' d'^2 alone.
  OneLinkWall scene;
  VariationalSettings settings;
  settings.c1 = 1.0;
  settings.weights = Eigen::VectorXd::Constant(1, 2.0);
  const double q = 0.01, d = 10.05 - 10 * std::cos(q) - std::sin(q);
  const double slope = 10 * std::sin(q) - std::cos(q), curvature = 10 * std::cos(q) + std::sin(q);
  const PotentialValue p = paperPotential(d, 1.0, 1.0, 0.1);
  const Eigen::Vector2d z(q, 0.3);
  const Eigen::Vector3d mesh(0.0, 0.5, 1.0);
  const VariationalBvp exact(*scene.checker, settings, mesh);
  EXPECT_NEAR(exact.rhsJacobian(z)(1, 0), -(p.second * slope * slope + p.first * curvature) / 2.0,
              1e-6 * std::abs(p.first * curvature));
  settings.hessian = HessianKind::GaussNewton;
  const VariationalBvp gauss_newton(*scene.checker, settings, mesh);
  const Eigen::MatrixXd G = gauss_newton.rhsJacobian(z);
  EXPECT_NEAR(G(1, 0), -p.second * slope * slope / 2.0, 1e-9 * std::abs(p.second * slope * slope));
  EXPECT_EQ(G(0, 1), 1.0);  // dq/du = Y is untouched
  EXPECT_EQ(G(1, 1), 0.0);
}

TEST(VariationalResidual, TwoJointsByHandAwayFromObstacles) {
  // Far from the only obstacle the force vanishes (exp(-(d/d0)^2) underflows), so eq. (16)
  // reduces to Y_k - Y_{k-1} = 0 and eq. (15) couples q and Y; W does not enter.
  auto chain = makeChain({3, 2});
  World world;
  world.obstacles.push_back(square(40, 40, 1));
  planar_polygon::PlanarPolygonBackend backend(*chain, world, {});
  PathChecker checker(*chain, backend);
  VariationalSettings settings;
  settings.weights = Eigen::Vector2d(1.0, 4.0);
  const Eigen::Vector3d mesh(0.0, 0.25, 1.0);  // uneven: h = 0.25, then 0.75
  const VariationalBvp problem(checker, settings, mesh);
  Eigen::MatrixXd Z(4, 3);
  Z << 0.0, 0.1, 0.4,  //
      0.5, 0.4, 0.2,   //
      1.0, 1.2, 0.9,   //
      -0.3, -0.1, 0.3;
  const Eigen::VectorXd r = fdeResidual(problem, Z);
  ASSERT_EQ(r.size(), 8);
  const Eigen::VectorXd expected = (Eigen::VectorXd(8) << 0.1 - 0.25 * 1.1, 0.4 - 0.5 - 0.25 * (-0.2), 0.2,
                                    0.2, 0.3 - 0.75 * 1.05, 0.2 - 0.4 - 0.75 * 0.1, -0.3, 0.4)
                                       .finished();
  EXPECT_LT((r - expected).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(VariationalResidual, JacobianMatchesFiniteDifferences) {
  // A 3-link arm near two obstacles, paper constants; rows scaled as the solvers scale them.
  auto chain = makeChain({6, 5, 4});
  World world;
  world.obstacles.push_back(square(16, -1, 2));
  world.obstacles.push_back(polygonBody({{-2, 14}, {2, 14}, {0, 18}}));
  planar_polygon::PlanarPolygonBackend backend(*chain, world, {});
  PathChecker checker(*chain, backend);
  VariationalSettings settings;
  settings.c1 = 1e6;  // strong enough to matter at these distances, finite-difference friendly
  settings.d0 = 1.0;
  settings.weights = Eigen::Vector3d(1.0, 2.0, 0.5);
  const int m = 6;
  const VariationalBvp problem(checker, settings, uniformParameters(m));
  const FdeLayout layout(problem);
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> noise(-0.05, 0.05);
  Eigen::MatrixXd Z(6, m);
  for (int k = 0; k < m; ++k) {
    const double t = static_cast<double>(k) / (m - 1);
    Z.col(k) << 0.2 + 0.8 * t + noise(rng), 0.3 - 0.4 * t + noise(rng), 0.1 + noise(rng), 0.8, -0.4, 0.0;
  }
  ASSERT_GT(checker.pathDistance(problem.pathOf(Z)).lower_bound, 0.0);
  const Eigen::MatrixXd analytic = Eigen::MatrixXd(fdeJacobian(problem, layout, Z));
  const Eigen::VectorXd x = layout.pack(Z);
  const Eigen::MatrixXd numeric = centralJacobian(
      [&](const Eigen::VectorXd& y) -> Eigen::VectorXd { return fdeResidual(problem, layout.unpack(y, Z)); },
      x, 1e-6);
  for (int j = 0; j < layout.unknowns(); ++j) {
    // The Hessian of d inside is itself a central difference (step 1e-6): allow 1e-4 relative.
    EXPECT_LT((numeric.col(j) - analytic.col(j)).norm(), 1e-4 * std::max(1.0, numeric.col(j).norm()))
        << "unknown " << j;
  }
  EXPECT_EQ(layout.unknowns(), 2 * 3 * (m - 1));  // 2N(M-1): every value but q at both ends
  EXPECT_EQ(layout.equations(), layout.unknowns());
  EXPECT_EQ(layout.lowerBandwidth(), 3 * 3 - 1);  // 3N - 1: the band the KINSOL plugin uses
}

}  // namespace
}  // namespace varplan::test
