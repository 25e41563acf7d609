// Problem files: defaults, --set overrides, and errors that name file, line and key.
#include "varplan/pipeline/problem.h"

#include <gtest/gtest.h>

#include "support/installed_plugins.h"
#include "varplan/pipeline/planner.h"
#include "varplan/plugin/errors.h"

namespace varplan {
namespace {

const std::string kGood = VARPLAN_TEST_DATA_DIR "/good/free_move.yaml";

std::string errorOf(const std::string& file, const std::vector<std::string>& sets = {}) {
  try {
    loadProblem(file, sets);
  } catch (const InputError& error) {
    return error.what();
  }
  return "no error";
}

TEST(ProblemLoader, ReadsTheFileAndAppliesDefaults) {
  const Problem problem = loadProblem(kGood);
  EXPECT_TRUE(problem.plugins.robot.empty());  // chosen from the robot file by the registry
  const PluginSelection selected = selectPlugins(problem, test::installedPlugins());
  EXPECT_EQ(selected.robot, "planar_chain");        // it reads .yaml robot files
  EXPECT_EQ(selected.collision, "planar_polygon");  // and names this backend as its default
  EXPECT_EQ(problem.plugins.seed, "straight_line");
  EXPECT_EQ(problem.angle_unit, AngleUnit::Degrees);
  EXPECT_EQ(problem.start, (std::vector<double>{-90, 0}));
  EXPECT_EQ(problem.world.obstacles.size(), 1u);
  ASSERT_TRUE(problem.world.bounds.has_value());
  EXPECT_FALSE(problem.variational.c1.has_value());  // derived from the clearance when planning
  EXPECT_FALSE(problem.clearance.has_value());
  EXPECT_EQ(problem.pipeline, PipelinePreset::Default);
  EXPECT_EQ(problem.variational.formulation, Formulation::Penalty);
  EXPECT_EQ(problem.variational.hessian, HessianKind::GaussNewton);
}

TEST(ProblemLoader, ThePaperPipelineSetsSblAndNoShortenerUnlessKeysSay) {
  const Problem paper = loadProblem(kGood, {"pipeline=paper", "plugins.seed=sbl"});
  EXPECT_EQ(paper.pipeline, PipelinePreset::Paper);
  EXPECT_EQ(paper.plugins.shortener, "none");
  EXPECT_EQ(paper.variational.hessian, HessianKind::FiniteDifferences);  // the paper's full Newton
  EXPECT_EQ(loadProblem(kGood, {"pipeline=paper", "variational.hessian=gauss_newton"}).variational.hessian,
            HessianKind::GaussNewton);
  const Problem mixed = loadProblem(kGood, {"pipeline=paper", "plugins.shortener=shortcut"});
  EXPECT_EQ(mixed.plugins.shortener, "shortcut");  // a single key overrides the preset
  EXPECT_EQ(errorOf(kGood, {"pipeline=fast"}),
            "--set pipeline=fast: pipeline: must be 'default' or 'paper', got 'fast'");
  EXPECT_EQ(errorOf(kGood, {"variational.hessian=exact"}),
            "--set variational.hessian=exact: variational.hessian: must be 'finite_differences' or "
            "'gauss_newton', got 'exact'");
  EXPECT_EQ(errorOf(kGood, {"clearance=-0.1"}),
            "--set clearance=-0.1: clearance: must be a finite length >= 0 (world units)");
}

TEST(ProblemLoader, OverridesReachAnyDepth) {
  const Problem problem = loadProblem(kGood, {"variational.c1=1e15", "goal=[-10, 25]",
                                              "seed_planner.straight_line.points=7", "angle_unit=rad"});
  EXPECT_DOUBLE_EQ(problem.variational.c1.value_or(0.0), 1e15);
  EXPECT_EQ(problem.goal, (std::vector<double>{-10, 25}));
  EXPECT_EQ(problem.seed_planner_sections.at("straight_line").at("points").yaml, "7");
  EXPECT_EQ(problem.angle_unit, AngleUnit::Radians);
}

TEST(ProblemLoader, ErrorsNameTheOverride) {
  EXPECT_EQ(errorOf(kGood, {"variational.c2=-1"}),
            "--set variational.c2=-1: variational.c2: must be positive");
  EXPECT_EQ(errorOf(kGood, {"variational.colour=1"}).rfind("--set variational.colour=1: unknown key", 0), 0u);
  EXPECT_EQ(errorOf(kGood, {"start.x=1"}).rfind("--set start.x=1: 'start' is not a map", 0), 0u);
  EXPECT_EQ(errorOf(kGood, {"novalue"}), "--set novalue: expected section.key=value");
  EXPECT_EQ(errorOf(kGood, {"a..b=1"}), "--set a..b=1: 'a..b' is not a dotted key path");
}

TEST(ProblemLoader, ErrorsNameFileLineAndKey) {
  EXPECT_NE(errorOf(VARPLAN_TEST_DATA_DIR "/bad_input/unknown_key.yaml")
                .find("unknown_key.yaml:5:1: unknown key 'strat'"),
            std::string::npos);
  const std::string missing = errorOf(VARPLAN_TEST_DATA_DIR "/no_such_problem.yaml");
  EXPECT_NE(missing.find("no_such_problem.yaml: file not found"), std::string::npos);
}

TEST(ProblemLoader, PluginSectionKeysAreCheckedAgainstThePlugin) {
  PluginRegistry registry;
  registry.loadFrom(PluginRegistry::defaultSearchPath());
  const Problem problem = loadProblem(VARPLAN_TEST_DATA_DIR "/bad_input/unknown_plugin_key.yaml");
  try {
    resolvePlugins(problem, registry);
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what())
                  .find("unknown_plugin_key.yaml:11:5: unknown key "
                        "'seed_planner.straight_line.pionts' (straight_line takes: points)"),
              std::string::npos);
  }
}

TEST(ProblemLoader, SectionsOfPluginsNotInstalledOnlyWarn) {
  PluginRegistry registry;
  registry.loadFrom(PluginRegistry::defaultSearchPath());
  const Problem problem = loadProblem(kGood, {"seed_planner.some_future_planner.depth=3"});
  const ResolvedPlugins resolved = resolvePlugins(problem, registry);
  ASSERT_EQ(resolved.warnings.size(), 1u);
  EXPECT_NE(resolved.warnings[0].find("seed_planner.some_future_planner"), std::string::npos);
}

TEST(WorldLoader, ReadsSpatialObjects) {
  const World world = loadWorld(VARPLAN_TEST_DATA_DIR "/good/spatial_world.yaml");
  ASSERT_EQ(world.obstacles.size(), 4u);
  EXPECT_EQ(world.obstacles[0].name, "table");
  EXPECT_TRUE(std::holds_alternative<Box>(world.obstacles[0].shape));
  EXPECT_NEAR(world.obstacles[0].pose.translation().x(), 0.6, 1e-15);
  EXPECT_TRUE(std::holds_alternative<Capsule>(world.obstacles[3].shape));
  // rpy = [pi/2, 0, 0] turns local z onto -y.
  EXPECT_NEAR((world.obstacles[3].pose.linear() * Eigen::Vector3d::UnitZ()).y(), -1.0, 1e-12);
}

}  // namespace
}  // namespace varplan
