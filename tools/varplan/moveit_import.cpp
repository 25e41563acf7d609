#include "varplan/moveit_import.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "varplan/kit/loading/yaml_fields.h"
#include "varplan/plugin/errors.h"

namespace varplan {
namespace {

namespace fs = std::filesystem;

std::string at(const fs::path& file, const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  if (mark.line < 0) return file.string();
  return file.string() + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
}

YAML::Node need(const fs::path& file, const YAML::Node& parent, const std::string& key) {
  if (!parent.IsMap() || !parent[key]) throw InputError(at(file, parent), "missing key '" + key + "'");
  return parent[key];
}

std::vector<double> numbers(const fs::path& file, const YAML::Node& node, std::size_t count) {
  const std::vector<double> values = detail::toNumbers(node, at(file, node));
  if (count != 0 && values.size() != count) {
    throw InputError(at(file, node), "expected " + std::to_string(count) + " numbers");
  }
  return values;
}

/** A primitive's dimensions: `count` sizes, each positive (a negative or zero size is no solid). */
std::vector<double> dimensions(const fs::path& file, const YAML::Node& node, std::size_t count) {
  const std::vector<double> values = numbers(file, node, count);
  for (double value : values) {
    if (!(value > 0.0)) throw InputError(at(file, node), "primitive dimensions must be positive");
  }
  return values;
}

Eigen::Isometry3d readPose(const fs::path& file, const YAML::Node& pose) {
  const std::vector<double> p = numbers(file, need(file, pose, "position"), 3);
  const std::vector<double> q = numbers(file, need(file, pose, "orientation"), 4);  // x, y, z, w
  const Eigen::Quaterniond rotation(q[3], q[0], q[1], q[2]);
  if (!(rotation.norm() > 1e-9)) throw InputError(at(file, pose), "orientation is a zero quaternion");
  Eigen::Isometry3d result = Eigen::Isometry3d::Identity();
  result.linear() = rotation.normalized().toRotationMatrix();
  result.translation() = Eigen::Vector3d(p[0], p[1], p[2]);
  return result;
}

std::string number(double value) {
  std::ostringstream out;
  out.precision(17);
  out << value;
  return out.str();
}

std::string list(const std::vector<double>& values) {
  std::string text = "[";
  for (std::size_t i = 0; i < values.size(); ++i) text += (i ? ", " : "") + number(values[i]);
  return text + "]";
}

/** URDF roll-pitch-yaw of R = Rz(yaw) Ry(pitch) Rx(roll). */
std::vector<double> rpy(const Eigen::Matrix3d& r) {
  const double pitch = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
  double roll, yaw;
  if (std::abs(std::cos(pitch)) > 1e-9) {
    roll = std::atan2(r(2, 1), r(2, 2));
    yaw = std::atan2(r(1, 0), r(0, 0));
  } else {  // gimbal lock: put the whole turn in yaw
    roll = 0.0;
    yaw = std::atan2(-r(0, 1), r(1, 1));
  }
  return {roll, pitch, yaw};
}

std::string objectLine(const fs::path& file, const std::string& name, const YAML::Node& primitive,
                       const Eigen::Isometry3d& pose) {
  const std::string type = need(file, primitive, "type").as<std::string>();
  const YAML::Node dims = need(file, primitive, "dimensions");
  std::string line = "  - {name: " + YAML::Dump(YAML::Node(name)) + ", shape: ";
  if (type == "box") {
    line += "box, size: " + list(dimensions(file, dims, 3));
  } else if (type == "cylinder") {
    const std::vector<double> d = dimensions(file, dims, 2);  // [height, radius]
    line += "cylinder, radius: " + number(d[1]) + ", length: " + number(d[0]);
  } else if (type == "sphere") {
    line += "sphere, radius: " + number(dimensions(file, dims, 1)[0]);
  } else {
    throw InputError(at(file, primitive),
                     "primitive type '" + type + "' is not supported (box, cylinder, sphere)");
  }
  const Eigen::Vector3d t = pose.translation();
  line += ", xyz: " + list({t.x(), t.y(), t.z()}) + ", rpy: " + list(rpy(pose.linear())) + "}\n";
  return line;
}

std::map<std::string, double> jointValues(const fs::path& file, const YAML::Node& names,
                                          const YAML::Node& positions) {
  if (!names.IsSequence() || !positions.IsSequence() || names.size() != positions.size()) {
    throw InputError(at(file, names), "joint names and positions must be lists of one length");
  }
  std::map<std::string, double> values;
  for (std::size_t i = 0; i < names.size(); ++i) {
    values[names[i].as<std::string>()] = detail::toNumber(positions[i], at(file, positions[i]));
  }
  return values;
}

std::vector<double> forRobot(const fs::path& file, const YAML::Node& where,
                             const std::map<std::string, double>& values, const RobotModel& robot,
                             const std::string& what) {
  std::vector<double> q;
  for (int j = 0; j < robot.dof(); ++j) {
    const auto found = values.find(robot.jointName(j));
    if (found == values.end()) {
      throw InputError(at(file, where), what + " gives no value for joint '" + robot.jointName(j) + "'");
    }
    q.push_back(found->second);
  }
  return q;
}

std::string relativePath(const fs::path& target, const fs::path& from_folder) {
  std::error_code error;  // the overload that cannot throw; on an error the path stays absolute
  const fs::path relative = fs::relative(fs::absolute(target), fs::absolute(from_folder), error);
  return error || relative.empty() ? fs::absolute(target).string() : relative.string();
}

/** One world line per primitive, poses composed; counts them in out.objects. */
std::string worldObjects(const fs::path& file, const YAML::Node& scene, MoveItImport& out) {
  std::string objects;
  const YAML::Node list = need(file, scene, "world")["collision_objects"];
  if (!list) return objects;
  for (const YAML::Node& object : list) {
    const std::string id = need(file, object, "id").as<std::string>();
    const Eigen::Isometry3d base =
        object["pose"] ? readPose(file, object["pose"]) : Eigen::Isometry3d::Identity();
    if (object["meshes"] && object["meshes"].size() > 0) {
      throw InputError(at(file, object["meshes"]), "object '" + id + "': meshes are not supported");
    }
    const YAML::Node primitives = object["primitives"];
    const YAML::Node poses = object["primitive_poses"];
    if (!primitives) continue;
    if (!poses || poses.size() != primitives.size()) {
      throw InputError(at(file, object), "object '" + id + "': one primitive_pose per primitive");
    }
    for (std::size_t k = 0; k < primitives.size(); ++k) {
      const std::string name = primitives.size() == 1 ? id : id + "_" + std::to_string(k);
      objects += objectLine(file, name, primitives[k], base * readPose(file, poses[k]));
      ++out.objects;
    }
  }
  return objects;
}

/** The allowed pairs of the collision matrix among the robot's links, as YAML list lines. */
std::string allowedPairs(const fs::path& file, const YAML::Node& scene, const RobotModel& robot,
                         MoveItImport& out) {
  std::set<std::string> links;
  for (int l = 0; l < robot.linkCount(); ++l) links.insert(robot.linkName(l));
  std::string allowed;
  const YAML::Node acm = scene["allowed_collision_matrix"];
  if (!acm) return allowed;
  const YAML::Node names = need(file, acm, "entry_names");
  const YAML::Node rows = need(file, acm, "entry_values");
  if (rows.size() != names.size()) throw InputError(at(file, rows), "one row per entry name");
  for (std::size_t i = 0; i < names.size(); ++i) {
    const YAML::Node row = rows[i]["enabled"] ? rows[i]["enabled"] : rows[i];
    if (row.size() != names.size()) throw InputError(at(file, row), "one value per entry name");
    for (std::size_t j = i + 1; j < names.size(); ++j) {
      const std::string a = names[i].as<std::string>(), b = names[j].as<std::string>();
      if (row[j].as<bool>() && links.count(a) && links.count(b)) {
        allowed += "  - [" + a + ", " + b + "]\n";
        ++out.allowed_pairs;
      }
    }
  }
  return allowed;
}

/** Start (from the start state) and goal (from the one joint goal constraint), by joint name. */
std::pair<std::vector<double>, std::vector<double>> startAndGoal(const fs::path& file, const YAML::Node& plan,
                                                                 const RobotModel& robot) {
  const YAML::Node joint_state = need(file, need(file, plan, "start_state"), "joint_state");
  const std::vector<double> start =
      forRobot(file, joint_state,
               jointValues(file, need(file, joint_state, "name"), need(file, joint_state, "position")), robot,
               "start_state");
  const YAML::Node goals = need(file, plan, "goal_constraints");
  if (!goals.IsSequence() || goals.size() != 1)
    throw InputError(at(file, goals), "expected exactly one goal constraint");
  std::map<std::string, double> goal_values;
  for (const YAML::Node& c : need(file, goals[0], "joint_constraints")) {
    goal_values[need(file, c, "joint_name").as<std::string>()] =
        detail::toNumber(need(file, c, "position"), at(file, c));
  }
  return {start, forRobot(file, goals[0], goal_values, robot, "goal_constraints")};
}

}  // namespace

MoveItImport importMoveIt(const MoveItImportRequest& request, const RobotModel& robot) {
  const YAML::Node scene = detail::loadYamlFile(request.scene);
  const YAML::Node plan = detail::loadYamlFile(request.request);
  MoveItImport out;
  try {
    const std::string objects = worldObjects(request.scene, scene, out);
    out.world_file = request.output.parent_path() / (request.output.stem().string() + ".world.yaml");
    out.world_yaml = "# imported by varplan import-moveit from " + request.scene.filename().string() +
                     "\nframe: world\nobjects:\n" + (objects.empty() ? "  []\n" : objects);
    if (objects.empty()) out.world_yaml = "frame: world\nobjects: []\n";
    const std::string allowed = allowedPairs(request.scene, scene, robot, out);
    const auto [start, goal] = startAndGoal(request.request, plan, robot);
    const fs::path folder =
        request.output.parent_path().empty() ? fs::path(".") : request.output.parent_path();
    std::string problem = "# imported by varplan import-moveit from " + request.scene.filename().string() +
                          " and " + request.request.filename().string() + "\nformat_version: 1\n";
    problem += "robot: " + relativePath(request.robot, folder) + "\n";
    if (!request.srdf.empty()) problem += "srdf: " + relativePath(request.srdf, folder) + "\n";
    problem += "world: " + out.world_file.filename().string() + "\nangle_unit: rad\n";
    problem += "start: " + list(start) + "\ngoal: " + list(goal) + "\n";
    if (!allowed.empty()) problem += "allowed_collisions:\n" + allowed;
    out.problem_yaml = problem;
  } catch (const YAML::Exception& error) {
    throw InputError(request.scene.string() + " / " + request.request.string(),
                     "unexpected structure: " + error.msg);
  }
  return out;
}

}  // namespace varplan
