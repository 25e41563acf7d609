// Loading plugins by name from the build tree, and refusing broken ones with reasons.
#include "varplan/plugin/plugin_registry.h"

#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <thread>

#include "varplan/pipeline/planner.h"
#include "varplan/plugin/errors.h"
#include "varplan/plugin/plugin_api.h"
#include "varplan/plugin/plugin_manifest.h"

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

TEST(PluginRegistry, LoadsOnlyTheLibrariesThatAreAskedFor) {
  const PluginRegistry registry = defaultRegistry();
  EXPECT_TRUE(registry.loadedLibraries().empty());  // every in-tree plugin has a manifest
  EXPECT_EQ(registry.robotModelForFile("chain.yaml", "robot"), "planar_chain");
  EXPECT_TRUE(registry.has(PluginKind::SeedPlanner, "sbl"));
  EXPECT_TRUE(registry.loadedLibraries().empty());  // the manifests answered both
  EXPECT_NE(registry.createSeedPlanner("straight_line"), nullptr);
  ASSERT_EQ(registry.loadedLibraries().size(), 1u);
  EXPECT_EQ(registry.loadedLibraries()[0].filename(), "varplan_plugin_straight_line.so");
  EXPECT_TRUE(registry.brokenPlugins().empty());
}

/** (kind, name, file extensions, default collision) of each plugin, for comparing. */
std::set<std::string> describe(const std::vector<ManifestEntry>& entries) {
  std::set<std::string> out;
  for (const ManifestEntry& e : entries) {
    std::string line = toString(e.kind) + " " + e.name + " " + e.robot_traits.default_collision;
    for (const std::string& extension : e.robot_traits.file_extensions) line += " " + extension;
    out.insert(line);
  }
  return out;
}

TEST(PluginRegistry, EveryManifestSaysWhatItsLibraryRegisters) {
  const std::filesystem::path directory = PluginRegistry::defaultSearchPath().back();
  int libraries = 0;
  for (const auto& file : std::filesystem::directory_iterator(directory)) {
    if (file.path().extension() != ".so") continue;
    ++libraries;
    const auto manifest = readManifestFor(file.path());
    ASSERT_TRUE(manifest.has_value()) << file.path();
    EXPECT_EQ(manifest->abi_version, kPluginAbiVersion);
    PluginRegistry loaded;
    ASSERT_TRUE(loaded.loadLibrary(file.path()));
    std::vector<ManifestEntry> registered;
    for (const PluginInfo& info : loaded.plugins())
      registered.push_back({info.kind, info.name, info.robot_traits});
    EXPECT_EQ(describe(manifest->entries), describe(registered)) << file.path();
  }
  EXPECT_GE(libraries, 11);
}

TEST(PluginRegistry, AStaleManifestIsNamedAndEveryLibraryIsTriedBeforeUnknown) {
  const std::filesystem::path directory = std::filesystem::path(testing::TempDir()) / "stale_manifest";
  std::filesystem::create_directories(directory);
  const std::filesystem::path library = directory / "varplan_plugin_straight_line.so";
  std::filesystem::copy_file(PluginRegistry::defaultSearchPath().back() / library.filename(), library,
                             std::filesystem::copy_options::overwrite_existing);
  std::ofstream(manifestPathFor(library))
      << formatManifest({kPluginAbiVersion, {{PluginKind::SeedPlanner, "bogus", {}}}});
  PluginRegistry registry;
  registry.loadFrom({directory});
  EXPECT_TRUE(registry.loadedLibraries().empty());
  EXPECT_TRUE(registry.has(PluginKind::SeedPlanner, "straight_line"));  // not offered: every library loaded
  try {
    registry.createSeedPlanner("bogus");
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_NE(
        std::string(error.what()).find("'bogus', which the library does not register: the manifest is stale"),
        std::string::npos)
        << error.what();
  }
}

TEST(PluginRegistry, ThreadsAskingForPluginsLoadEachLibraryOnce) {
  const PluginRegistry registry = defaultRegistry();
  const std::vector<std::string> seeds{"straight_line", "sbl", "straight_line", "sbl"};
  std::vector<std::thread> threads;
  std::vector<int> made(seeds.size(), 0);
  for (std::size_t i = 0; i < seeds.size(); ++i) {
    threads.emplace_back([&, i] { made[i] = registry.createSeedPlanner(seeds[i]) != nullptr; });
  }
  for (std::thread& thread : threads) thread.join();
  EXPECT_EQ(made, std::vector<int>(seeds.size(), 1));
  EXPECT_EQ(registry.loadedLibraries().size(), 2u);
}

TEST(PluginRegistry, MissingDirectoryIsSearchedButEmpty) {
  PluginRegistry registry;
  registry.loadFrom({"/nonexistent/varplan/plugins"});
  EXPECT_TRUE(registry.plugins().empty());
  EXPECT_EQ(registry.searchedDirectories().size(), 1u);
}

}  // namespace
}  // namespace varplan
