// varplan goal-pose: the pose a link reaches at a problem's goal configuration, as the problem's
// goal_pose section; with -o, the problem rewritten as a pose problem (so joint-goal problems,
// MotionBenchMaker's for example, can be planned as pose problems).
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <memory>

#include "varplan/cli_support.h"
#include "varplan/command.h"
#include "varplan/guarded.h"
#include "varplan/kit/loading/yaml_fields.h"
#include "varplan/pipeline/inverse_kinematics.h"
#include "varplan/pipeline/planner.h"
#include "varplan/plugin/errors.h"

namespace varplan::cli {
namespace fs = std::filesystem;
namespace {

struct GoalPoseArguments {
  std::string problem;
  std::string link;
  std::string output;
};

YAML::Node poseNode(const std::string& link, const Eigen::Isometry3d& pose) {
  const Eigen::Quaterniond q(pose.linear());
  YAML::Node node(YAML::NodeType::Map);
  node["link"] = link;
  node["position"] =
      std::vector<double>{pose.translation().x(), pose.translation().y(), pose.translation().z()};
  node["position"].SetStyle(YAML::EmitterStyle::Flow);
  node["orientation"] = std::vector<double>{q.x(), q.y(), q.z(), q.w()};
  node["orientation"].SetStyle(YAML::EmitterStyle::Flow);
  return node;
}

/** The problem file's own YAML with goal replaced by goal_pose and its file names made
 *  relative to the output's folder. */
std::string rewrittenProblem(const GoalPoseArguments& args, const YAML::Node& pose) {
  YAML::Node root = detail::loadYamlFile(args.problem);
  const fs::path from = fs::absolute(fs::path(args.problem)).parent_path();
  const fs::path to = fs::absolute(fs::path(args.output)).parent_path();
  for (const char* key : {"robot", "world", "srdf"}) {
    if (!root[key]) continue;
    const fs::path file(root[key].as<std::string>());
    root[key] = (file.is_absolute() ? file : fs::relative(from / file, to)).string();
  }
  root.remove("goal");
  root["goal_pose"] = pose;
  YAML::Emitter text;
  text.SetDoublePrecision(17);
  text << root;
  return "# written by varplan goal-pose from " + args.problem + " (link " + args.link + ")\n" +
         text.c_str() + "\n";
}

int runGoalPose(const GoalPoseArguments& args, std::ostream& out, std::ostream& err) {
  return guarded(err, [&] {
    const PluginRegistry registry = loadRegistry();
    const Problem problem = loadProblem(args.problem);
    if (problem.goal_pose)
      throw InputError(problem.where("goal_pose"), "the problem already has a goal_pose");
    const Scene scene = buildScene(problem, registry);
    const int link = findLink(*scene.robot, args.link);
    if (link < 0) throw InputError("--link " + args.link, "the robot has no link named '" + args.link + "'");
    const Configuration goal = toInternal(problem, *scene.robot, problem.goal, "goal");
    const YAML::Node pose = poseNode(args.link, scene.robot->linkPoses(goal).at(std::size_t(link)));
    if (args.output.empty()) {
      YAML::Emitter text;
      text.SetDoublePrecision(17);
      YAML::Node wrapper;
      wrapper["goal_pose"] = pose;
      text << wrapper;
      out << text.c_str() << '\n';
    } else {
      writeFile(args.output, rewrittenProblem(args, pose), "-o");
      out << args.output << ": goal_pose of link " << args.link << '\n';
    }
    return 0;
  });
}

}  // namespace

Command addGoalPoseCommand(CLI::App& app) {
  auto args = std::make_shared<GoalPoseArguments>();
  CLI::App* cmd =
      app.add_subcommand("goal-pose", "the pose a link reaches at a problem's goal, as goal_pose");
  cmd->add_option("problem", args->problem, "problem YAML file with a joint goal")->required();
  cmd->add_option("--link", args->link, "the link whose pose is the goal")->required();
  cmd->add_option("-o,--output", args->output, "write the problem with goal replaced by this goal_pose");
  return {cmd, [args](std::ostream& out, std::ostream& err) { return runGoalPose(*args, out, err); }};
}

}  // namespace varplan::cli
