// The viewer's data: frames, traces and clearance computed here with the problem's robot and
// backend, so that the page only places what it is given.
#include "varplan/view_data.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>

#include "varplan/kit/loading/input_file.h"
#include "varplan/kit/loading/mesh_uri.h"
#include "varplan/plugin/errors.h"
#include "varplan/result_json.h"

namespace varplan::cli {
namespace {

constexpr int kFrames = 240;  // animation frames along the path (and every path point)
constexpr std::size_t kMaxEmbeddedBytes = std::size_t(64) << 20;  // meshes embedded in one page

std::string base64(const std::string& bytes) {
  static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t k = 0; k < bytes.size(); k += 3) {
    unsigned value = static_cast<unsigned char>(bytes[k]) << 16;
    if (k + 1 < bytes.size()) value |= static_cast<unsigned char>(bytes[k + 1]) << 8;
    if (k + 2 < bytes.size()) value |= static_cast<unsigned char>(bytes[k + 2]);
    for (std::size_t d = 0; d < 4; ++d) {
      out += k + d <= bytes.size() ? digits[(value >> (18 - 6 * d)) & 63] : '=';
    }
  }
  return out;
}

/** The path (problem units, in the document under `key`) in internal units. */
Path documentPath(const Problem& problem, const RobotModel& robot, const nlohmann::json& result,
                  const std::string& key) {
  Path path;
  if (!result.contains(key) || !result[key].is_array()) return path;
  for (const Configuration& q : pathFromJson(result[key], "result " + key)) {
    path.push_back(toInternal(problem, robot, std::vector<double>(q.data(), q.data() + q.size()), key));
  }
  return path;
}

/** Every path point, and between them steps in proportion to their joint-space length. */
Path frames(const Path& path) {
  double total = 0.0;
  for (std::size_t k = 1; k < path.size(); ++k) total += (path[k] - path[k - 1]).norm();
  Path out{path.front()};
  for (std::size_t k = 1; k < path.size(); ++k) {
    const double length = (path[k] - path[k - 1]).norm();
    const int steps = total > 0.0 ? std::max(1, int(std::lround(kFrames * length / total))) : 1;
    for (int s = 1; s <= steps; ++s)
      out.push_back(path[k - 1] + (path[k] - path[k - 1]) * (double(s) / steps));
  }
  return out;
}

int tipLink(const Problem& problem, const RobotModel& robot) {
  for (int l = 0; l < robot.linkCount() && !problem.robot.tip_links.empty(); ++l) {
    if (robot.linkName(l) == problem.robot.tip_links.front()) return l;
  }
  return robot.linkCount() - 1;
}

/** The end of a planar chain's last link, or the origin of a spatial robot's tip link. */
Eigen::Vector3d tipPoint(const RobotModel& robot, int link, const std::vector<Eigen::Isometry3d>& poses) {
  const std::vector<Body>& bodies = robot.linkBodies(link);
  if (!bodies.empty()) {
    if (const auto* rectangle = std::get_if<Rectangle>(&bodies.front().shape))
      return poses[std::size_t(link)] * bodies.front().pose *
             Eigen::Vector3d(0.5 * rectangle->size.x(), 0, 0);
  }
  return poses[std::size_t(link)].translation();
}

nlohmann::json poseJson(const Eigen::Isometry3d& pose) {
  const Eigen::Quaterniond q(pose.linear());
  const Eigen::Vector3d& t = pose.translation();
  return {t.x(), t.y(), t.z(), q.x(), q.y(), q.z(), q.w()};
}

nlohmann::json traceJson(const Problem& problem, const RobotModel& robot, const Path& path) {
  nlohmann::json out = nlohmann::json::array();
  const int tip = tipLink(problem, robot);
  for (const Configuration& q : path) {
    const Eigen::Vector3d p = tipPoint(robot, tip, robot.linkPoses(q));
    out.push_back({p.x(), p.y(), p.z()});
  }
  return out;
}

std::string fileBytes(const std::filesystem::path& file, std::size_t& embedded) {
  std::string bytes = detail::readInputText(file, kMaxEmbeddedBytes);
  embedded += bytes.size();
  if (embedded > kMaxEmbeddedBytes)
    throw InputError(file.string(),
                     "the meshes to embed exceed " + std::to_string(kMaxEmbeddedBytes >> 20) + " MB");
  return bytes;
}

/** One `filename="..."` (or '...') attribute of an XML text: where it starts and ends and
 *  its value; found = false when there is none from `from` on. */
struct FilenameAttribute {
  bool found = false;
  std::size_t begin = 0, end = 0;
  std::string value;
};

FilenameAttribute nextFilename(const std::string& text, std::size_t from) {
  const std::string key = "filename";
  for (std::size_t at = text.find(key, from); at != std::string::npos; at = text.find(key, at + 1)) {
    std::size_t k = at + key.size();
    while (k < text.size() && std::isspace(static_cast<unsigned char>(text[k]))) ++k;
    if (k >= text.size() || text[k] != '=') continue;
    ++k;
    while (k < text.size() && std::isspace(static_cast<unsigned char>(text[k]))) ++k;
    if (k >= text.size() || (text[k] != '"' && text[k] != '\'')) continue;
    const std::size_t close = text.find(text[k], k + 1);
    if (close == std::string::npos) break;
    return {true, at, close + 1, text.substr(k + 1, close - k - 1)};
  }
  return {};
}

/** The URDF with each mesh filename replaced by a key of `meshes`, the file embedded there. */
void addUrdf(const Problem& problem, nlohmann::json& data, std::size_t& embedded) {
  const std::string text =
      problem.robot.text.empty() ? detail::readInputText(problem.robot.file) : problem.robot.text;
  std::string rewritten;
  nlohmann::json meshes = nlohmann::json::object();
  std::map<std::string, std::string> keys;  // one key per distinct filename
  std::size_t last = 0;
  for (FilenameAttribute a = nextFilename(text, 0); a.found; a = nextFilename(text, a.end)) {
    if (!keys.count(a.value)) {
      const std::filesystem::path file = detail::resolveMeshUri(a.value, problem.robot.file.parent_path());
      keys[a.value] = "mesh" + std::to_string(keys.size()) + file.extension().string();
      meshes[keys[a.value]] = base64(fileBytes(file, embedded));
    }
    rewritten.append(text, last, a.begin - last).append("filename=\"" + keys[a.value] + "\"");
    last = a.end;
  }
  rewritten.append(text, last, std::string::npos);
  data["urdf"] = rewritten;
  data["meshes"] = meshes;
}

/** A planar chain: each link's box size, and per frame each link's [x, y, angle]. */
void addPlanarLinks(const RobotModel& robot, const Path& path, nlohmann::json& data) {
  nlohmann::json sizes = nlohmann::json::array(), poses = nlohmann::json::array();
  double width = 0.0;
  for (int l = 0; l < robot.linkCount(); ++l) {
    const auto* rectangle = std::get_if<Rectangle>(&robot.linkBodies(l).front().shape);
    if (!rectangle) throw InputError("view", "a planar robot's links must be rectangles");
    sizes.push_back({rectangle->size.x(), rectangle->size.y()});
    width = std::max(width, rectangle->size.y());
  }
  for (const Configuration& q : path) {
    const std::vector<Eigen::Isometry3d> links = robot.linkPoses(q);
    nlohmann::json frame = nlohmann::json::array();
    for (int l = 0; l < robot.linkCount(); ++l) {
      const Eigen::Isometry3d pose = links[std::size_t(l)] * robot.linkBodies(l).front().pose;
      frame.push_back({pose.translation().x(), pose.translation().y(),
                       std::atan2(pose.linear()(1, 0), pose.linear()(0, 0))});
    }
    poses.push_back(frame);
  }
  data["planar_links"] = sizes;
  data["planar_poses"] = poses;
  data["extrude"] = width;
}

nlohmann::json obstacleJson(const Body& body, double extrude, std::size_t& embedded) {
  nlohmann::json out{{"name", body.name}, {"pose", poseJson(body.pose)}};
  std::visit(
      [&](const auto& s) {
        using S = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<S, Box>) {
          out.update({{"type", "box"}, {"size", {s.size.x(), s.size.y(), s.size.z()}}});
        } else if constexpr (std::is_same_v<S, Rectangle>) {
          out.update({{"type", "box"}, {"size", {s.size.x(), s.size.y(), extrude}}});
        } else if constexpr (std::is_same_v<S, Sphere>) {
          out.update({{"type", "sphere"}, {"radius", s.radius}});
        } else if constexpr (std::is_same_v<S, Cylinder> || std::is_same_v<S, Capsule>) {
          out.update({{"type", std::is_same_v<S, Cylinder> ? "cylinder" : "capsule"},
                      {"radius", s.radius},
                      {"length", s.length}});
        } else if constexpr (std::is_same_v<S, Polygon>) {
          nlohmann::json points = nlohmann::json::array();
          for (const Eigen::Vector2d& v : s.vertices) points.push_back({v.x(), v.y()});
          out.update({{"type", "polygon"}, {"points", points}});
        } else {
          out.update({{"type", "mesh"},
                      {"file", s.file.filename().string()},
                      {"scale", {s.scale.x(), s.scale.y(), s.scale.z()}},
                      {"data", base64(fileBytes(s.file, embedded))}});
        }
      },
      body.shape);
  return out;
}

/** Where the camera looks and how far: the middle and size of what the traces and obstacles span. */
void addExtent(const Problem& problem, const nlohmann::json& trace, nlohmann::json& data) {
  Eigen::AlignedBox3d box;
  for (const auto& p : trace)
    box.extend(Eigen::Vector3d(p[0].get<double>(), p[1].get<double>(), p[2].get<double>()));
  box.extend(Eigen::Vector3d::Zero());  // the robot's base
  if (problem.world.bounds) {
    box.extend(Eigen::Vector3d(problem.world.bounds->min.x(), problem.world.bounds->min.y(), 0.0));
    box.extend(Eigen::Vector3d(problem.world.bounds->max.x(), problem.world.bounds->max.y(), 0.0));
  }
  const Eigen::Vector3d centre = box.center();
  data["centre"] = {centre.x(), centre.y(), centre.z()};
  data["scale"] = std::max(0.5 * box.diagonal().norm(), 1e-3);
}

}  // namespace

nlohmann::json viewData(const Problem& problem, const Scene& scene, const nlohmann::json& result) {
  const RobotModel& robot = *scene.robot;
  const Path path = documentPath(problem, robot, result, "path");
  if (path.empty())
    throw InputError("result",
                     "it has no path to show (status " + result.value("status", std::string("?")) + ")");
  const Path shown = frames(path);
  nlohmann::json data{{"joint_names", robot.jointNames()}, {"frames", nlohmann::json::array()}};
  nlohmann::json clearance = nlohmann::json::array();
  for (const Configuration& q : shown) {
    data["frames"].push_back(std::vector<double>(q.data(), q.data() + q.size()));
    clearance.push_back(scene.backend->distance(q).distance);
  }
  data["clearance"] = clearance;
  data["clearance_target"] = result.contains("clearance") ? result["clearance"].value("target", 0.0) : 0.0;
  data["trace"] = traceJson(problem, robot, shown);
  data["seed_trace"] = traceJson(problem, robot, documentPath(problem, robot, result, "seed_path"));
  std::size_t embedded = 0;
  data["urdf"] = nullptr;
  data["extrude"] = 0.0;
  if (robot.isPlanar()) {
    addPlanarLinks(robot, shown, data);
  } else {
    addUrdf(problem, data, embedded);
  }
  data["obstacles"] = nlohmann::json::array();
  for (const Body& body : problem.world.obstacles)
    data["obstacles"].push_back(obstacleJson(body, data["extrude"].get<double>(), embedded));
  if (problem.world.bounds) {
    const PlanarBounds& b = *problem.world.bounds;
    data["obstacles"].push_back(
        {{"type", "bounds"}, {"rectangle", {b.min.x(), b.min.y(), b.max.x(), b.max.y()}}});
  }
  addExtent(problem, data["trace"], data);
  return data;
}

}  // namespace varplan::cli
