// A plugin's faults end as clear errors, never as a success: a seed planner whose path misses
// its ends, a collision backend that returns NaN, a BVP solver that returns garbage.
#include <gtest/gtest.h>

#include <cmath>

#include "support/installed_plugins.h"
#include "varplan/pipeline/planner.h"
#include "varplan/pipeline/variational.h"
#include "varplan/plugin/path_utils.h"

namespace varplan {
namespace {

Scene freeMoveScene() {
  const Problem problem = loadProblem(VARPLAN_TEST_DATA_DIR "/good/free_move.yaml", {});
  return buildScene(problem, test::installedPlugins());
}

const Configuration kStart = Configuration{{-M_PI / 2, 0.0}};  // free_move.yaml's ends, in radians
const Configuration kGoal = Configuration{{-M_PI / 18, M_PI / 9}};

/** Returns start-to-goal with one fault planted. */
class FaultyPlanner final : public SeedPlanner {
 public:
  explicit FaultyPlanner(int fault) : fault_(fault) {}

 protected:
  SeedResult doPlan(const SeedPlannerRequest& request) override {
    SeedResult result;
    result.status = SeedStatus::Found;
    result.path = {request.start, request.goal};
    if (fault_ == 0) result.path.front()[0] += 1e-9;
    if (fault_ == 1) result.path.back()[1] += 1e-9;
    if (fault_ == 2) result.path.insert(result.path.begin() + 1, Configuration{{NAN, 0.0}});
    if (fault_ == 3) result.path.pop_back();
    return result;
  }

 private:
  int fault_;
};

TEST(PluginFaults, ASeedPathThatMissesItsEndsIsAPlannerFailure) {
  const Scene scene = freeMoveScene();
  const char* expected[] = {"does not start at the start", "does not end at the goal", "not finite",
                            "fewer than 2 points"};
  for (int fault = 0; fault < 4; ++fault) {
    FaultyPlanner planner(fault);
    const SeedResult result = planner.plan({*scene.checker, kStart, kGoal, {}, 1, Termination()});
    EXPECT_EQ(result.status, SeedStatus::PlannerFailure) << fault;
    EXPECT_NE(result.message.find(expected[fault]), std::string::npos) << result.message;
    EXPECT_TRUE(result.path.empty());
  }
  FaultyPlanner honest(-1);
  EXPECT_EQ(honest.plan({*scene.checker, kStart, kGoal, {}, 1, Termination()}).status, SeedStatus::Found);
}

class NanBackend final : public CollisionBackend {
 public:
  explicit NanBackend(const RobotModel& robot) : CollisionBackend(robot, World{}, {}) {}
  std::string name() const override { return "nan_backend"; }

 protected:
  DistanceResult doDistance(const std::vector<Eigen::Isometry3d>&) const override {
    DistanceResult result;
    result.distance = NAN;
    return result;
  }
};

TEST(PluginFaults, ABackendReturningNanIsAnErrorNamingIt) {
  const Scene scene = freeMoveScene();
  const NanBackend backend(*scene.robot);
  try {
    backend.distance(kStart);
    FAIL() << "no error";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("collision backend 'nan_backend' returned"), std::string::npos);
  }
}

class GarbageSolver final : public BvpSolver {
 protected:
  BvpResult doSolve(const BoundaryValueProblem&, const Eigen::MatrixXd& initial, const BvpOptions&,
                    const ParameterSet&) override {
    BvpResult result;
    result.Z = initial.leftCols(initial.cols() - 1);  // one mesh point short
    return result;
  }
};

TEST(PluginFaults, ASolverReturningTheWrongShapeIsAnError) {
  const Scene scene = freeMoveScene();
  const VariationalBvp problem(*scene.checker, VariationalSettings{}, uniformParameters(5));
  GarbageSolver solver;
  EXPECT_THROW(solver.solve(problem, problem.meshSolution(straightPath(kStart, kGoal, 5)), {}, {}),
               std::runtime_error);
}

}  // namespace
}  // namespace varplan
