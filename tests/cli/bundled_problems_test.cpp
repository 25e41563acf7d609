// Every bundled planar problem plans to `success`, and the returned path passes an
// independent dense check: exact end points, joint limits, no collision anywhere.
#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>
#include <numbers>

#include "planar_chain_model.h"
#include "support/independent_check.h"
#include "varplan/pipeline/planner.h"

namespace varplan::test {
namespace {

std::vector<std::string> bundledProblems() {
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(VARPLAN_PROBLEMS_DIR "/planar")) {
    if (entry.path().extension() == ".yaml") files.push_back(entry.path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

class BundledProblem : public ::testing::TestWithParam<std::string> {};

TEST_P(BundledProblem, PlansACertifiedPathThatAnIndependentCheckAccepts) {
  PluginRegistry registry;
  registry.loadFrom(PluginRegistry::defaultSearchPath());
  const Problem problem = loadProblem(GetParam());
  const PlanResult result = plan(problem, registry);
  ASSERT_EQ(result.status, PlanStatus::Success) << result.message;
  ASSERT_GE(result.path.size(), 2u);
  // Exactly the values of the file, bit for bit.
  for (std::size_t j = 0; j < problem.start.size(); ++j) {
    EXPECT_EQ(result.path.front()[static_cast<Eigen::Index>(j)], problem.start[j]);
    EXPECT_EQ(result.path.back()[static_cast<Eigen::Index>(j)], problem.goal[j]);
  }
  auto robot = planar_chain::loadPlanarChain(problem.robot);
  const auto& chain = dynamic_cast<const planar_chain::PlanarChainModel&>(*robot);
  Path internal;
  for (const Configuration& q : result.path) {
    internal.push_back(
        toInternal(problem, *robot, std::vector<double>(q.data(), q.data() + q.size()), "path"));
    EXPECT_TRUE(robot->withinLimits(internal.back()));
  }
  constexpr double kDenseStep = 0.05 * std::numbers::pi / 180.0;  // 0.05 degree per joint between samples
  EXPECT_FALSE(pathCollidesIndependently(chain.spec(), problem.world, internal, kDenseStep));
  EXPECT_GT(result.seed->min_distance, 0.0);
  if (result.optimized.ran) {
    // The functional trades length for clearance (the paper's 2-DOF, 6-obstacle row grew
    // 321 to 327), so at most 5 % longer; from 6 DOF up the seed's wandering must go.
    EXPECT_LE(result.optimized.path.path_length, 1.05 * result.seed->path_length);
    if (result.dof >= 6) {
      EXPECT_LT(result.optimized.path.path_length, result.seed->path_length);
    }
    EXPECT_GT(result.optimized.path.min_distance, 0.0);
    std::cout << std::filesystem::path(GetParam()).stem().string() << ": seed " << result.seed->path_length
              << " -> optimised " << result.optimized.path.path_length << " (" << result.optimized.iterations
              << " iterations, " << result.optimized.stopped_by << ")\n";
  }
}

INSTANTIATE_TEST_SUITE_P(Planar, BundledProblem, ::testing::ValuesIn(bundledProblems()),
                         [](const auto& info) {
                           std::string name = std::filesystem::path(info.param).stem().string();
                           std::replace_if(
                               name.begin(), name.end(), [](char c) { return !std::isalnum(c); }, '_');
                           return name;
                         });

}  // namespace
}  // namespace varplan::test

namespace varplan::test {
namespace {

/** A small, pinned version of the paper reproduction (tools/reproduce-paper): seed 1 of
 *  the 2- and 6-DOF cases. Thresholds sit between the measured values and the paper's so
 *  that a regression in path quality fails: measured 2-DOF/1 ratio 1.00 (the seed is
 *  returned: the optimised path was longer at the same clearance), 2-DOF/6 0.89 with
 *  clearance 0.029, 6-DOF 0.29 (939 -> 271 deg) with clearance 0.82. */
struct PinnedCase {
  const char* file;
  double max_ratio;      ///< optimised / seed path length
  double min_clearance;  ///< of the returned path
};

class PaperReproduction : public ::testing::TestWithParam<PinnedCase> {};

void PrintTo(const PinnedCase& pinned, std::ostream* os) {
  *os << pinned.file;
}

TEST_P(PaperReproduction, KeepsItsMeasuredQuality) {
  PluginRegistry registry;
  registry.loadFrom(PluginRegistry::defaultSearchPath());
  // The paper's pipeline with the settings tools/reproduce-paper gives it (PAPER_SETTINGS).
  const Problem problem =
      loadProblem(std::string(VARPLAN_PROBLEMS_DIR "/planar/") + GetParam().file,
                  {"pipeline=paper", "seed_planner.sbl.rho=30", "seed_planner.sbl.max_milestones=20000",
                   "seed_planner.sbl.connect=rho", "variational.mesh_points=200"});
  const PlanResult result = plan(problem, registry);
  ASSERT_EQ(result.status, PlanStatus::Success) << result.message;
  ASSERT_TRUE(result.optimized.ran);
  EXPECT_FALSE(result.shortened.has_value());
  EXPECT_LE(result.optimized.path.path_length / result.seed->path_length, GetParam().max_ratio);
  EXPECT_GE(result.optimized.path.min_distance, GetParam().min_clearance);
  // The admissibility floor: min(seed clearance, peak-force distance d0/sqrt(2) = 0.0707) less
  // 1e-4; both clearances are certified lower bounds within 1e-4 of the truth, hence 2e-4.
  EXPECT_GE(result.optimized.path.min_distance, std::min(result.seed->min_distance, 0.0707) - 2e-4);
}

INSTANTIATE_TEST_SUITE_P(Pinned, PaperReproduction,
                         ::testing::Values(PinnedCase{"two_link_one_obstacle.yaml", 1.0, 0.02},
                                           PinnedCase{"two_link_six_obstacles.yaml", 0.95, 0.02},
                                           PinnedCase{"six_link_five_obstacles.yaml", 0.40, 0.5}));

}  // namespace
}  // namespace varplan::test

namespace varplan::test {
namespace {

/** SBL's shared-cell bridges (connect: rho_or_cell) against the paper's rule alone, on a
 *  generated 10-joint problem with a 5000-milestone budget: the trees never come within rho
 *  in all ten joints, while bridges through a shared grid cell join them. */
TEST(SblConnection, SharedCellBridgesSolveWhatThePapersRuleAloneDoesNot) {
  PluginRegistry registry;
  registry.loadFrom(PluginRegistry::defaultSearchPath());
  const std::string file = VARPLAN_PROBLEMS_DIR "/benchmark/planar/problems/p000.yaml";
  auto seedOnly = [&](const std::string& connect) {
    return plan(
        loadProblem(file, {"plugins.seed=sbl", "plugins.shortener=none", "plugins.solver=none",
                           "seed_planner.sbl.max_milestones=5000", "seed_planner.sbl.connect=" + connect}),
        registry);
  };
  const PlanResult paper = seedOnly("rho");
  EXPECT_EQ(paper.status, PlanStatus::NoSeed);
  EXPECT_EQ(paper.seed_milestones, 5000u);
  const PlanResult cells = seedOnly("rho_or_cell");
  ASSERT_EQ(cells.status, PlanStatus::Success) << cells.message;
  EXPECT_GT(cells.seed->min_distance, 0.0);
  EXPECT_LT(cells.seed_milestones, 5000u);
}

}  // namespace
}  // namespace varplan::test
