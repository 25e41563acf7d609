// Loading plugins by name from the build tree, and refusing broken ones with reasons.
#include "varplan/plugin/plugin_registry.h"

#include <gtest/gtest.h>

#include "varplan/pipeline/planner.h"
#include "varplan/plugin/errors.h"

namespace varplan {
namespace {

PluginRegistry defaultRegistry() {
  PluginRegistry registry;
  registry.loadFrom(PluginRegistry::defaultSearchPath());
  return registry;
}

TEST(PluginRegistry, FindsTheBuiltPluginsBesideTheCoreLibrary) {
  const PluginRegistry registry = defaultRegistry();
  EXPECT_TRUE(registry.has(PluginKind::RobotModel, "planar_chain"));
  EXPECT_TRUE(registry.has(PluginKind::CollisionBackend, "planar_polygon"));
  EXPECT_TRUE(registry.has(PluginKind::SeedPlanner, "straight_line"));
  for (const PluginInfo& info : registry.plugins()) {
    EXPECT_TRUE(std::filesystem::exists(info.library)) << info.name;
  }
}

TEST(PluginRegistry, EveryPluginLoadsByNameThroughAProblem) {
  const PluginRegistry registry = defaultRegistry();
  Problem problem = loadProblem(VARPLAN_TEST_DATA_DIR "/good/free_move.yaml",
                                {"plugins.robot=planar_chain", "plugins.collision=planar_polygon"});
  const Scene scene = buildScene(problem, registry);
  EXPECT_EQ(scene.robot->dof(), 2);
  EXPECT_EQ(scene.backend->name(), "planar_polygon");
  EXPECT_NE(registry.createSeedPlanner("straight_line"), nullptr);
}

TEST(PluginRegistry, MisspelledPluginNamesItAndListsTheAvailable) {
  const PluginRegistry registry = defaultRegistry();
  try {
    registry.createSeedPlanner("straigth_line", "problem.yaml:7:9");
    FAIL() << "no error";
  } catch (const InputError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("problem.yaml:7:9"), std::string::npos);
    EXPECT_NE(message.find("'straigth_line'"), std::string::npos);
    EXPECT_NE(message.find("available: ompl, sbl, straight_line"), std::string::npos);
    EXPECT_NE(message.find("searched:"), std::string::npos);
  }
}

TEST(PluginRegistry, RefusesBrokenLibrariesWithAReason) {
  PluginRegistry registry;
  registry.loadFrom({VARPLAN_TEST_BROKEN_PLUGIN_DIR});
  EXPECT_TRUE(registry.plugins().empty());
  std::map<std::string, std::string> reasons;
  for (const BrokenPlugin& broken : registry.brokenPlugins())
    reasons[broken.library.filename().string()] = broken.reason;
  ASSERT_EQ(reasons.size(), 3u);
  EXPECT_NE(reasons["varplan_plugin_broken_abi.so"].find("ABI version 999"), std::string::npos);
  EXPECT_NE(reasons["varplan_plugin_not_a_plugin.so"].find("not a varplan plugin"), std::string::npos);
  EXPECT_NE(reasons["varplan_plugin_throwing.so"].find("registration failed on purpose"), std::string::npos);
  // The failed loads are named when a plugin is then not found.
  try {
    registry.createSeedPlanner("anything");
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("ABI version 999"), std::string::npos);
  }
}

TEST(PluginRegistry, MissingDirectoryIsSearchedButEmpty) {
  PluginRegistry registry;
  registry.loadFrom({"/nonexistent/varplan/plugins"});
  EXPECT_TRUE(registry.plugins().empty());
  EXPECT_EQ(registry.searchedDirectories().size(), 1u);
}

}  // namespace
}  // namespace varplan
