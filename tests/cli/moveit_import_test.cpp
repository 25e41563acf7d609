// import-moveit: object poses composed as pose * primitive_pose (w-last quaternions),
// MoveIt's cylinder [height, radius], start and goal matched by joint name.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "varplan/moveit_import.h"
#include "varplan/pipeline/problem.h"
#include "varplan/plugin/errors.h"

#include "support/installed_plugins.h"

namespace varplan::test {
namespace {

namespace fs = std::filesystem;
const std::string kData = VARPLAN_SOURCE_DIR;

const PluginRegistry& registry() {
  return installedPlugins();
}

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("varplan_import_" + name);
  fs::create_directories(dir);
  return dir;
}

void write(const fs::path& file, const std::string& text) {
  std::ofstream(file) << text;
}

TEST(MoveItImport, ComposesObjectPosesAndMatchesJointsByName) {
  const std::string folder = kData + "/problems/mbm/ur5/table_pick_ur5/";
  RobotSource source;
  source.file = kData + "/robots/ur5_robotiq85/ur5.urdf";
  const auto robot = registry().createRobotModel("urdf", source);
  const fs::path out = scratch("ur5") / "table_pick_0001.yaml";
  const MoveItImport imported =
      importMoveIt({folder + "scene0001.yaml", folder + "request0001.yaml", source.file, {}, out}, *robot);
  write(out, imported.problem_yaml);
  write(imported.world_file, imported.world_yaml);
  EXPECT_GT(imported.allowed_pairs, 0);

  const World world = loadWorld(imported.world_file);
  const auto can = std::find_if(world.obstacles.begin(), world.obstacles.end(),
                                [](const Body& b) { return b.name == "Can1"; });
  ASSERT_NE(can, world.obstacles.end());
  // By hand: yaw of the object pose (w last), then the primitive's offset in that frame.
  const double yaw = 2.0 * std::atan2(0.9972514405491772, 0.07409159414259425);
  const Eigen::Vector3d expected(-0.06371788662107358 + 0.85 * std::cos(yaw),
                                 -0.1102475820769556 + 0.85 * std::sin(yaw), 0.08705641176758652 + 0.8);
  EXPECT_TRUE(can->pose.translation().isApprox(expected, 1e-12)) << can->pose.translation().transpose();
  EXPECT_TRUE(can->pose.linear().isApprox(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix(),
                                          1e-12));
  const auto* cylinder = std::get_if<Cylinder>(&can->shape);
  ASSERT_NE(cylinder, nullptr);
  EXPECT_EQ(cylinder->radius, 0.03);  // dimensions [height, radius] = [0.12, 0.03]
  EXPECT_EQ(cylinder->length, 0.12);

  const Problem problem = loadProblem(out);
  EXPECT_EQ(problem.angle_unit, AngleUnit::Radians);
  ASSERT_EQ(problem.start.size(), 6u);
  // The request's start, by name: shoulder_pan_joint 1.57 ... wrist_3_joint 3.14.
  EXPECT_EQ(problem.start.front(), 1.57);
  EXPECT_EQ(problem.start.back(), 3.14);
}

TEST(MoveItImport, AMissingJointIsAnErrorNamingTheRequest) {
  const std::string folder = kData + "/problems/mbm/panda/cage_panda/";
  std::ifstream in(folder + "request0001.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto at = text.find("panda_joint4");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 12, "panda_jointX");  // the start state no longer names joint 4
  const fs::path dir = scratch("broken");
  write(dir / "request.yaml", text);
  RobotSource source;
  source.file = kData + "/robots/panda/panda.urdf";
  const auto robot = registry().createRobotModel("urdf", source);
  try {
    importMoveIt({folder + "scene0001.yaml", dir / "request.yaml", source.file, {}, dir / "p.yaml"}, *robot);
    FAIL() << "expected an InputError";
  } catch (const InputError& error) {
    EXPECT_NE(error.where().find("request.yaml:"), std::string::npos) << error.what();
    EXPECT_NE(error.message().find("panda_joint4"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace varplan::test
