// A plugin's faults end as clear errors, never as a success: a seed planner whose path misses
// its ends, a collision backend that returns NaN, a BVP solver that returns garbage.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <limits>
#include <memory>

#include "planar_polygon_backend.h"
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
  DistanceResult doDistance(const std::vector<Eigen::Isometry3d>&, QueryContext&) const override {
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

/** The planar polygon backend until its n-th query, which throws. */
class FailingMidwayBackend final : public CollisionBackend {
 public:
  FailingMidwayBackend(const RobotModel& robot, const World& world, const CollisionOptions& options,
                       long fail_at, std::shared_ptr<std::atomic<long>> calls)
      : CollisionBackend(robot, world, options),
        exact_(robot, world, options),
        fail_at_(fail_at),
        calls_(std::move(calls)) {}
  std::string name() const override { return "fails_midway"; }

 protected:
  DistanceResult doDistance(const std::vector<Eigen::Isometry3d>& link_poses,
                            QueryContext& context) const override {
    if (++*calls_ == fail_at_) throw std::runtime_error("lost its BVH");
    return exact_.distanceAt(link_poses, context);
  }

 private:
  planar_polygon::PlanarPolygonBackend exact_;
  long fail_at_;
  std::shared_ptr<std::atomic<long>> calls_;
};

/** The installed plugins plus fails_midway, which throws at its fail_at-th query and counts
 *  every query of every instance in `calls`. */
PluginRegistry registryFailingAt(
    long fail_at, std::shared_ptr<std::atomic<long>> calls = std::make_shared<std::atomic<long>>(0)) {
  PluginRegistry registry;
  registry.loadFrom(PluginRegistry::defaultSearchPath());
  registry.addCollisionBackend(
      "fails_midway", "throws at its n-th query", {},
      [fail_at, calls](const RobotModel& robot, const World& world, const CollisionOptions& options) {
        return std::make_unique<FailingMidwayBackend>(robot, world, options, fail_at, calls);
      });
  return registry;
}

TEST(PluginFaults, ABackendThrowingMidPlanEndsAsAnErrorNamingIt) {
  // Faults spread over the queries the default pipeline makes on this six-link problem (the
  // end checks, the seed planner, the shortener, the relaxation, the certification) are each
  // an error, never a success.
  const Problem problem = loadProblem(VARPLAN_PROBLEMS_DIR "/planar/six_link_five_obstacles.yaml",
                                      {"plugins.collision=fails_midway"});
  auto calls = std::make_shared<std::atomic<long>>(0);
  const PluginRegistry never = registryFailingAt(std::numeric_limits<long>::max(), calls);
  ASSERT_EQ(plan(problem, never).status, PlanStatus::Success);
  const long total = calls->load();
  ASSERT_GT(total, 1000);
  for (long fail_at : {1L, 2L, 10L, 100L, total / 10, total / 3, 2 * total / 3, total - 1}) {
    const PluginRegistry registry = registryFailingAt(fail_at);
    try {
      plan(problem, registry);
      ADD_FAILURE() << "no error when the backend fails at query " << fail_at;
    } catch (const std::runtime_error& error) {
      EXPECT_NE(std::string(error.what()).find("collision backend 'fails_midway' failed: lost its BVH"),
                std::string::npos)
          << error.what();
    }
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
