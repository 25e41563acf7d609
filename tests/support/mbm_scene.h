#pragma once
// A MotionBenchMaker scene (bundled under problems/mbm) imported for a robot, for tests and
// benchmarks: the robot model and the world as `varplan import-moveit` writes them.
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include <unistd.h>

#include "varplan/moveit_import.h"
#include "varplan/pipeline/problem.h"
#include "varplan/plugin/plugin_registry.h"

namespace varplan::test {

struct MbmScene {
  std::unique_ptr<RobotModel> robot;
  World world;
};

/** Scene `scene_kind`/scene`number`.yaml (e.g. "bookshelf_small_panda", "0001") for the bundled
 *  robot `robot`: "panda" (robots/panda/panda.urdf) or "ur5" (robots/ur5_robotiq85/ur5.urdf),
 *  each with its SRDF, as problems/mbm/README.txt pairs them. */
inline MbmScene loadMbmScene(const PluginRegistry& registry, const std::string& robot,
                             const std::string& scene_kind, const std::string& number) {
  const std::string data = VARPLAN_SOURCE_DIR;
  const std::string folder = data + "/problems/mbm/" + robot + "/" + scene_kind + "/";
  const std::string stem = data + "/robots/" + (robot == "ur5" ? "ur5_robotiq85/ur5" : robot + "/" + robot);
  RobotSource source;
  source.file = stem + ".urdf";
  source.srdf = stem + ".srdf";
  MbmScene scene;
  scene.robot = registry.createRobotModel("urdf", source);
  const auto out = std::filesystem::temp_directory_path() /
                   ("varplan_mbm_" + scene_kind + "_" + number + "_" + std::to_string(::getpid()) + ".yaml");
  const MoveItImport imported =
      importMoveIt({folder + "scene" + number + ".yaml", folder + "request" + number + ".yaml", source.file,
                    source.srdf, out},
                   *scene.robot);
  std::ofstream(imported.world_file) << imported.world_yaml;
  scene.world = loadWorld(imported.world_file);
  std::filesystem::remove(imported.world_file);
  return scene;
}

}  // namespace varplan::test
