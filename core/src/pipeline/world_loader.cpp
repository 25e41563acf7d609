#include <cmath>

#include "varplan/kit/loading/yaml_fields.h"
#include "varplan/kit/planar/planar_geometry.h"
#include "varplan/pipeline/problem.h"
#include "varplan/plugin/errors.h"

namespace varplan {
namespace {

void loadPlanarWorld(const detail::Fields& doc, World& world) {
  doc.allowOnly({"polygons", "bounds"});
  if (doc.has("polygons")) {
    const YAML::Node polygons = doc.node("polygons");
    if (!polygons.IsSequence()) doc.fail("polygons", "expected a list of polygons");
    for (std::size_t i = 0; i < polygons.size(); ++i) {
      const std::string where = doc.where("polygons") + " (polygon " + std::to_string(i + 1) + ")";
      const YAML::Node vertices = polygons[i];
      if (!vertices.IsSequence()) throw InputError(where, "expected a list of [x, y] vertices");
      Polygon polygon;
      for (std::size_t v = 0; v < vertices.size(); ++v) {
        const std::vector<double> xy =
            detail::toNumbers(vertices[v], where + " vertex " + std::to_string(v + 1));
        if (xy.size() != 2) throw InputError(where, "vertex " + std::to_string(v + 1) + " must be [x, y]");
        polygon.vertices.emplace_back(xy[0], xy[1]);
      }
      if (auto defect = planar::simplePolygonDefect(polygon.vertices)) {
        throw InputError(where, *defect);
      }
      world.obstacles.push_back({"polygon" + std::to_string(i + 1), polygon, Eigen::Isometry3d::Identity()});
    }
  }
  if (doc.has("bounds")) {
    const std::vector<double> b = doc.numbers("bounds");
    if (b.size() != 4) doc.fail("bounds", "expected [xmin, ymin, xmax, ymax]");
    if (!(b[0] < b[2] && b[1] < b[3])) doc.fail("bounds", "needs xmin < xmax and ymin < ymax");
    world.bounds = PlanarBounds{{b[0], b[1]}, {b[2], b[3]}};
  }
}

Eigen::Isometry3d readPose(const detail::Fields& object) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  if (object.has("xyz")) {
    const std::vector<double> xyz = object.numbers("xyz");
    if (xyz.size() != 3) object.fail("xyz", "expected [x, y, z]");
    pose.translation() = Eigen::Vector3d(xyz[0], xyz[1], xyz[2]);
  }
  if (object.has("rpy")) {
    const std::vector<double> rpy = object.numbers("rpy");
    if (rpy.size() != 3) object.fail("rpy", "expected [roll, pitch, yaw]");
    // URDF convention: R = Rz(yaw) Ry(pitch) Rx(roll).
    pose.linear() = (Eigen::AngleAxisd(rpy[2], Eigen::Vector3d::UnitZ()) *
                     Eigen::AngleAxisd(rpy[1], Eigen::Vector3d::UnitY()) *
                     Eigen::AngleAxisd(rpy[0], Eigen::Vector3d::UnitX()))
                        .toRotationMatrix();
  }
  return pose;
}

double positive(const detail::Fields& object, const char* key) {
  const double value = object.number(key);
  if (!(value > 0.0)) object.fail(key, "must be positive");
  return value;
}

Shape readShape(const detail::Fields& object, const std::string& kind, const std::filesystem::path& folder) {
  if (kind == "box") {
    object.allowOnly({"name", "shape", "size", "xyz", "rpy"});
    const std::vector<double> size = object.numbers("size");
    if (size.size() != 3 || size[0] <= 0 || size[1] <= 0 || size[2] <= 0) {
      object.fail("size", "expected three positive edge lengths");
    }
    return Box{{size[0], size[1], size[2]}};
  }
  if (kind == "sphere") {
    object.allowOnly({"name", "shape", "radius", "xyz", "rpy"});
    return Sphere{positive(object, "radius")};
  }
  if (kind == "cylinder" || kind == "capsule") {
    object.allowOnly({"name", "shape", "radius", "length", "xyz", "rpy"});
    const double radius = positive(object, "radius");
    const double length = positive(object, "length");
    if (kind == "cylinder") return Cylinder{radius, length};
    return Capsule{radius, length};
  }
  if (kind == "mesh") {
    object.allowOnly({"name", "shape", "file", "scale", "xyz", "rpy"});
    Mesh mesh;
    mesh.file = folder / object.string("file");
    std::error_code error;  // the overload that cannot throw (a name too long, say)
    if (!std::filesystem::exists(mesh.file, error))
      object.fail("file", "mesh file not found: " + mesh.file.string());
    if (object.has("scale")) {
      const std::vector<double> scale = object.numbers("scale");
      if (scale.size() != 3 || scale[0] == 0 || scale[1] == 0 || scale[2] == 0) {
        object.fail("scale", "expected three non-zero factors");
      }
      mesh.scale = Eigen::Vector3d(scale[0], scale[1], scale[2]);
    }
    return mesh;
  }
  object.fail("shape", "unknown shape '" + kind + "' (box, sphere, cylinder, capsule, mesh)");
}

void loadSpatialWorld(const detail::Fields& doc, const std::filesystem::path& folder, World& world,
                      const SourceLocator& locator) {
  doc.allowOnly({"frame", "objects"});
  if (doc.has("frame")) doc.string("frame");
  if (!doc.has("objects")) return;
  const YAML::Node objects = doc.node("objects");
  if (!objects.IsSequence()) doc.fail("objects", "expected a list of objects");
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const detail::Fields object(objects[i], "objects[" + std::to_string(i) + "]", locator);
    object.requireMap();
    const std::string kind = object.string("shape");
    Body body;
    body.name = object.string("name", "object" + std::to_string(i + 1));
    body.shape = readShape(object, kind, folder);
    body.pose = readPose(object);
    world.obstacles.push_back(std::move(body));
  }
}

}  // namespace

World worldFromYaml(const YAML::Node& root, const std::filesystem::path& folder, const std::string& name) {
  const SourceLocator locator(name);
  const detail::Fields doc(root, "", locator);
  World world;
  if (root.IsNull()) return world;  // an empty file: no obstacles
  doc.requireMap();
  if (doc.has("objects") || doc.has("frame")) {
    loadSpatialWorld(doc, folder, world, locator);
  } else {
    loadPlanarWorld(doc, world);
  }
  return world;
}

World loadWorld(const std::filesystem::path& file) {
  return worldFromYaml(detail::loadYamlFile(file), file.parent_path(), file.string());
}

}  // namespace varplan
