// Every BVP-solver plugin, through the public solve(): a problem with a known solution,
// refused iterates never returned, limits kept (project), and the stops it owns: time limit,
// cancellation, iteration limit.
#include "conformance/conformance.h"
#include "varplan/kit/solver/finite_difference_equations.h"
#include "varplan/plugin/path_utils.h"

namespace varplan::test {
namespace {

/** q'' = -q, q(0) = 0, q(1) = sin 1: the solution is q = sin u, Y = cos u. */
class HarmonicBvp final : public BoundaryValueProblem {
 public:
  /** \param refuse_slope_above iterates whose slope Y(0) exceeds it are refused. */
  explicit HarmonicBvp(int points, double refuse_slope_above = 1e9)
      : mesh_(uniformParameters(static_cast<std::size_t>(points))), refuse_above_(refuse_slope_above) {}
  int stateSize() const override { return 2; }
  const Eigen::VectorXd& mesh() const override { return mesh_; }
  Eigen::VectorXd rhs(const Eigen::VectorXd& z) const override { return Eigen::Vector2d(z[1], -z[0]); }
  Eigen::MatrixXd rhsJacobian(const Eigen::VectorXd&) const override {
    return (Eigen::Matrix2d() << 0, 1, -1, 0).finished();
  }
  std::vector<int> fixedAtStart() const override { return {0}; }
  std::vector<int> fixedAtEnd() const override { return {0}; }
  bool admissible(const Eigen::MatrixXd& Z) const override { return Z(1, 0) <= refuse_above_; }
  Eigen::MatrixXd initial() const {
    Eigen::MatrixXd Z = Eigen::MatrixXd::Zero(2, mesh_.size());
    for (Eigen::Index k = 0; k < mesh_.size(); ++k) Z(0, k) = std::sin(1.0) * mesh_[k];  // the chord
    return Z;
  }

 private:
  Eigen::VectorXd mesh_;
  double refuse_above_;
};

/** The harmonic problem with the slope Y held in [-0.5, 0.5] by project(). */
class ClampedHarmonicBvp final : public BoundaryValueProblem {
 public:
  explicit ClampedHarmonicBvp(int points) : inner_(points) {}
  int stateSize() const override { return inner_.stateSize(); }
  const Eigen::VectorXd& mesh() const override { return inner_.mesh(); }
  Eigen::VectorXd rhs(const Eigen::VectorXd& z) const override { return inner_.rhs(z); }
  Eigen::MatrixXd rhsJacobian(const Eigen::VectorXd& z) const override { return inner_.rhsJacobian(z); }
  std::vector<int> fixedAtStart() const override { return {0}; }
  std::vector<int> fixedAtEnd() const override { return {0}; }
  void project(Eigen::MatrixXd& Z) const override { Z.row(1) = Z.row(1).cwiseMax(-0.5).cwiseMin(0.5); }
  Eigen::MatrixXd initial() const { return inner_.initial(); }

 private:
  HarmonicBvp inner_;
};

class BvpSolverConformance : public ::testing::TestWithParam<std::string> {
 protected:
  static BvpResult solve(const BoundaryValueProblem& problem, const Eigen::MatrixXd& initial,
                         double time_limit = 0.0, const CancelToken* cancel = nullptr,
                         int max_iterations = 50) {
    const PluginRegistry& registry = installedPlugins();
    auto solver = registry.createBvpSolver(GetParam());
    ParameterSet parameters(registry.info(PluginKind::BvpSolver, GetParam(), "test").parameters);
    parameters.set("time_limit", time_limit, "test");
    BvpOptions options;
    options.max_iterations = max_iterations;
    options.tolerance = 1e-10;
    options.termination = Termination(0.0, cancel);
    return solver->solve(problem, initial, options, parameters);
  }
};

TEST_P(BvpSolverConformance, SolvesAProblemWithAKnownSolution) {
  const HarmonicBvp problem(41);
  const BvpResult result = solve(problem, problem.initial());
  EXPECT_EQ(result.stopped_by, BvpStop::Converged) << result.message;
  for (Eigen::Index k = 0; k < problem.mesh().size(); ++k) {
    const double u = problem.mesh()[k];
    // The midpoint rule is second order: with h = 1/40 the error is about h^2/12 ~ 5e-5.
    EXPECT_NEAR(result.Z(0, k), std::sin(u), 2e-4);
    EXPECT_NEAR(result.Z(1, k), std::cos(u), 2e-4);
  }
  EXPECT_EQ(result.Z(0, 0), 0.0);  // boundary values are never corrected
  EXPECT_EQ(result.Z(0, 40), std::sin(1.0));
}

TEST_P(BvpSolverConformance, NeverReturnsARefusedIterate) {
  // Refuse any iterate whose slope at u = 0 exceeds 0.9: the solution (cos 0 = 1) is out of reach.
  const HarmonicBvp problem(21, 0.9);
  const BvpResult result = solve(problem, problem.initial());
  EXPECT_TRUE(problem.admissible(result.Z));
  EXPECT_GT(result.refused_steps, 0);
  EXPECT_NE(result.stopped_by, BvpStop::Converged);
}

TEST_P(BvpSolverConformance, EveryIterateStaysWithinTheProjectedBounds) {
  const ClampedHarmonicBvp problem(21);
  const BvpResult result = solve(problem, problem.initial());
  EXPECT_LE(result.Z.row(1).cwiseAbs().maxCoeff(), 0.5);
  EXPECT_GT(result.iterations, 0);
}

TEST_P(BvpSolverConformance, StopsAtItsTimeLimit) {
  const HarmonicBvp problem(41);
  const BvpResult result = solve(problem, problem.initial(), 1e-9);  // already past when checked
  EXPECT_EQ(result.stopped_by, BvpStop::TimeLimit);
  EXPECT_EQ(result.iterations, 0);
}

TEST_P(BvpSolverConformance, StopsWhenCancelledAndAtTheIterationLimit) {
  const HarmonicBvp problem(41);
  CancelToken cancel;
  cancel.cancel();
  EXPECT_EQ(solve(problem, problem.initial(), 0.0, &cancel).stopped_by, BvpStop::Cancelled);
  const BvpResult one = solve(problem, problem.initial(), 0.0, nullptr, 1);
  EXPECT_EQ(one.stopped_by, BvpStop::MaxIterations);
  EXPECT_EQ(one.iterations, 1);
}

/** Two coupled nonlinear joints: q'' = -A q - q^3 (elementwise), q(0) = 0, q(1) = (1, -0.5),
 *  A = [2 1; 1 2]: each joint's block of the Jacobian misses the coupling A12, so the
 *  Krylov solver's preconditioner is not its inverse. */
class CoupledBvp final : public BoundaryValueProblem {
 public:
  explicit CoupledBvp(int points) : mesh_(uniformParameters(static_cast<std::size_t>(points))) {}
  int stateSize() const override { return 4; }
  const Eigen::VectorXd& mesh() const override { return mesh_; }
  Eigen::VectorXd rhs(const Eigen::VectorXd& z) const override {
    const Eigen::Vector2d q = z.head<2>();
    Eigen::VectorXd out(4);
    out << z.tail<2>(), -(a_ * q) - q.cwiseProduct(q).cwiseProduct(q);
    return out;
  }
  Eigen::MatrixXd rhsJacobian(const Eigen::VectorXd& z) const override {
    Eigen::MatrixXd g = Eigen::MatrixXd::Zero(4, 4);
    g.topRightCorner<2, 2>().setIdentity();
    g.bottomLeftCorner<2, 2>() = -a_;
    g(2, 0) -= 3 * z[0] * z[0];
    g(3, 1) -= 3 * z[1] * z[1];
    return g;
  }
  std::vector<int> fixedAtStart() const override { return {0, 1}; }
  std::vector<int> fixedAtEnd() const override { return {0, 1}; }
  Eigen::MatrixXd initial() const {
    Eigen::MatrixXd Z = Eigen::MatrixXd::Zero(4, mesh_.size());
    Z.row(0) = mesh_.transpose();
    Z.row(1) = -0.5 * mesh_.transpose();
    return Z;
  }

 private:
  Eigen::VectorXd mesh_;
  Eigen::Matrix2d a_ = (Eigen::Matrix2d() << 2, 1, 1, 2).finished();
};

TEST(KinsolLinearSolvers, KrylovAndDenseReachTheBandSolution) {
  const PluginRegistry& registry = installedPlugins();
  const CoupledBvp problem(61);
  auto solve = [&](const std::string& linear) {
    auto solver = registry.createBvpSolver("kinsol");
    ParameterSet parameters(registry.info(PluginKind::BvpSolver, "kinsol", "test").parameters);
    parameters.set("linear_solver", linear, "test");
    BvpOptions options;
    options.max_iterations = 50;
    options.tolerance = 1e-8;
    return solver->solve(problem, problem.initial(), options, parameters);
  };
  const BvpResult band = solve("band");
  ASSERT_EQ(band.stopped_by, BvpStop::Converged) << band.message;
  ASSERT_GT(band.iterations, 1);  // nonlinear: more than one Newton step
  for (const std::string linear : {"dense", "krylov"}) {
    SCOPED_TRACE(linear);
    const BvpResult other = solve(linear);
    EXPECT_EQ(other.stopped_by, BvpStop::Converged) << other.message;
    EXPECT_LT((other.Z - band.Z).cwiseAbs().maxCoeff(), 1e-8);
  }
}

INSTANTIATE_TEST_SUITE_P(Installed, BvpSolverConformance,
                         ::testing::ValuesIn(pluginsOfKind(PluginKind::BvpSolver)), paramName);

}  // namespace
}  // namespace varplan::test
