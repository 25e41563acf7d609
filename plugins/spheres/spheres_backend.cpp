#include "spheres_backend.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "mesh_loader.h"
#include "sphere_cache.h"
#include "sphere_cover.h"
#include "varplan/plugin/errors.h"
#include "voxel_grid.h"

namespace varplan::spheres {
namespace {

/** The derived max_overestimate: this fraction of the robot's reach (about 1 cm on the Panda),
 *  and for a solid smaller than ten times that, this fraction of its own size (a fingertip's
 *  spheres then stay within millimetres of it: grasp goals lie that close to their objects). */
constexpr double kReachFraction = 0.01;
constexpr double kSizeFraction = 0.1;
/** Voxels one cover may use (about 10 bytes each while it is built). */
constexpr std::size_t kMaxVoxels = std::size_t(1) << 23;
/** A derived budget too fine for kMaxVoxels grows by this factor until the grid fits. */
constexpr double kBudgetGrowth = 1.25;
/** Sides of the prism that replaces a cylinder: it circumscribes the cylinder. */
constexpr int kCylinderSides = 32;

struct Triangles {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> triangles;
};

Triangles boxSurface(const Eigen::Vector3d& size) {
  Triangles t;
  for (int i = 0; i < 8; ++i) {
    t.vertices.push_back(0.5 * Eigen::Vector3d((i & 1 ? 1 : -1) * size.x(), (i & 2 ? 1 : -1) * size.y(),
                                               (i & 4 ? 1 : -1) * size.z()));
  }
  // Two triangles per face; orientation does not matter to the cover.
  t.triangles = {{0, 1, 3}, {0, 3, 2}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
                 {2, 3, 7}, {2, 7, 6}, {0, 2, 6}, {0, 6, 4}, {1, 3, 7}, {1, 7, 5}};
  return t;
}

/** A prism around the cylinder; its vertices lie radius / cos(pi / sides) from the axis. */
Triangles cylinderSurface(const Cylinder& c) {
  Triangles t;
  const double rim = c.radius / std::cos(M_PI / kCylinderSides);
  for (int side = 0; side < 2; ++side) {
    const double z = (side == 0 ? -0.5 : 0.5) * c.length;
    t.vertices.emplace_back(0.0, 0.0, z);
    for (int i = 0; i < kCylinderSides; ++i) {
      const double angle = 2.0 * M_PI * i / kCylinderSides;
      t.vertices.emplace_back(rim * std::cos(angle), rim * std::sin(angle), z);
    }
  }
  const int top = kCylinderSides + 1;
  for (int i = 0; i < kCylinderSides; ++i) {
    const int a = 1 + i, b = 1 + (i + 1) % kCylinderSides;
    t.triangles.push_back({0, a, b});
    t.triangles.push_back({top, top + a, top + b});
    t.triangles.push_back({a, b, top + b});
    t.triangles.push_back({a, top + b, top + a});
  }
  return t;
}

/** The triangle surface a cover of a box, cylinder, mesh or prism covers (it contains the
 *  solid), and how far at most it lies outside it. */
std::pair<Triangles, double> surfaceOf(const SolidShape& shape) {
  if (const auto* b = std::get_if<Box>(&shape)) return {boxSurface(b->size), 0.0};
  if (const auto* c = std::get_if<Cylinder>(&shape))
    return {cylinderSurface(*c), c->radius / std::cos(M_PI / kCylinderSides) - c->radius};
  if (const auto* m = std::get_if<Mesh>(&shape)) {
    const auto mesh = mesh::loadMesh(m->file, m->scale);
    return {Triangles{mesh->vertices, mesh->triangles}, 0.0};
  }
  const auto& prism = std::get<ConvexPrism>(shape);
  return {Triangles{prism.vertices, prism.triangles}, 0.0};
}

double diagonal(const Triangles& surface) {
  Aabb box;
  for (const Eigen::Vector3d& v : surface.vertices) box.extend(v);
  return (box.hi - box.lo).norm();
}

SphereTree toSet(const SphereCover& cover) {
  SphereTree set(cover.spheres);
  set.overestimate = cover.overestimate;
  return set;
}

/** Largest distance from the base frame to a link's geometry at the middle of the joint ranges. */
double robotReach(const RobotModel& robot) {
  Configuration middle(robot.dof());
  for (int j = 0; j < robot.dof(); ++j) {
    const JointLimit limit = robot.jointLimit(j);
    middle[j] =
        std::isfinite(limit.lower) && std::isfinite(limit.upper) ? 0.5 * (limit.lower + limit.upper) : 0.0;
  }
  const std::vector<Eigen::Isometry3d> poses = robot.linkPoses(middle);
  double reach = 0.0;
  for (int link = 0; link < robot.linkCount(); ++link) {
    for (const Body& body : robot.linkBodies(link)) {
      std::optional<Aabb> box = primitiveBounds(body.shape);
      if (const auto* mesh = std::get_if<Mesh>(&body.shape)) {
        box = Aabb{};
        for (const Eigen::Vector3d& v : mesh::loadMesh(mesh->file, mesh->scale)->vertices) box->extend(v);
      }
      if (box) reach = std::max(reach, box->transformed(poses[std::size_t(link)] * body.pose).maxNorm());
    }
  }
  return reach;
}

Aabb boundsOf(const SphereTree& set) {
  Aabb box;
  for (std::size_t i = 0; i < set.size(); ++i) {
    const Eigen::Vector3d c(set.x[i], set.y[i], set.z[i]);
    box.extend(c - Eigen::Vector3d::Constant(set.r[i]));
    box.extend(c + Eigen::Vector3d::Constant(set.r[i]));
  }
  return box;
}

}  // namespace

SpheresBackend::SpheresBackend(const RobotModel& robot, const World& world, const CollisionOptions& options)
    : PartBackend(robot, world, options) {
  const ParameterSet& p = options.parameters;
  max_overestimate_ = p.has("max_overestimate") ? p.getDouble("max_overestimate") : 0.0;
  derived_ = max_overestimate_ == 0.0;
  if (derived_) max_overestimate_ = kReachFraction * robotReach(robot);
  if (!(max_overestimate_ > 0.0)) {
    throw InputError(p.has("max_overestimate") ? p.where("max_overestimate") : "collision_backend.spheres",
                     "the robot has no collision geometry to derive max_overestimate from; give it");
  }
  if (!p.has("cache") || p.getBool("cache")) cache_ = cacheDirectory();
  where_ = p.has("max_overestimate") ? p.where("max_overestimate") : "collision_backend.spheres";
  if (p.has("sphere_file") && !p.getString("sphere_file").empty()) readSphereFileParameter(p);
  buildParts();
}

void SpheresBackend::readSphereFileParameter(const ParameterSet& p) {
  sphere_file_ = p.getString("sphere_file");
  if (!std::filesystem::is_regular_file(sphere_file_))
    throw InputError(p.where("sphere_file"),
                     "collision_backend.spheres.sphere_file: no such file '" + sphere_file_ + "'");
  for (auto& [name, spheres] : readSphereFile(sphere_file_)) {
    int link = 0;
    while (link < robot().linkCount() && robot().linkName(link) != name) ++link;
    if (link == robot().linkCount())
      throw InputError(spheres.where, "link '" + name + "' is not a link of the robot");
    if (robot().linkBodies(link).empty())  // nothing to check them against: refused, not ignored
      throw InputError(spheres.where, "link '" + name + "' has no collision geometry in the robot");
    file_spheres_.emplace(link, std::move(spheres));
  }
}

SphereTree SpheresBackend::fileCoverOf(const SolidShape& shape, const BodyRef& owner) {
  const FileSpheres& given = file_spheres_.at(owner.index);
  const std::vector<Body>& bodies = robot().linkBodies(owner.index);
  const bool round = std::holds_alternative<Sphere>(shape) || std::holds_alternative<Capsule>(shape);
  if (bodies.size() != 1 || round || file_added_.count(owner.index) != 0) {
    throw InputError(given.where, "link '" + robot().linkName(owner.index) +
                                      "': a sphere file covers links of one mesh, box or cylinder only");
  }
  const Eigen::Isometry3d to_part = bodies.front().pose.inverse();  // parts are posed as their body
  std::vector<Eigen::Vector4d> spheres;
  for (const Eigen::Vector4d& s : given.spheres) {
    const Eigen::Vector3d c = to_part * Eigen::Vector3d(s.head<3>());
    spheres.emplace_back(c.x(), c.y(), c.z(), s.w());
  }
  SphereTree set = coverOf(shape, spheres);
  file_added_[owner.index] = set.size() - spheres.size();
  return set;
}

double SpheresBackend::budgetFor(double size) const {
  return derived_ ? std::min(max_overestimate_, kSizeFraction * size) : max_overestimate_;
}

SphereTree SpheresBackend::coverOf(const SolidShape& shape, const std::vector<Eigen::Vector4d>& given) const {
  if (const auto* s = std::get_if<Sphere>(&shape)) return toSet({{Eigen::Vector4d(0, 0, 0, s->radius)}, 0.0});
  if (const auto* c = std::get_if<Capsule>(&shape))
    return toSet(coverCapsule(c->radius, c->length, 0.5 * budgetFor(2.0 * c->radius + c->length)));
  const auto [surface, extra] = surfaceOf(shape);  // extra: how far the surface lies outside the shape
  double budget = budgetFor(diagonal(surface));
  while (true) {
    try {
      SphereTree set = toSet(
          cachedSurfaceCover(surface.vertices, surface.triangles, budget - extra, kMaxVoxels, cache_, given));
      set.overestimate += extra;
      return set;
    } catch (const TooManyVoxels&) {
      // A derived budget serves any robot: a solid too large for the grid at it (Baxter's
      // torso) gets the least larger one that fits, stated by approximationOf(). A budget the
      // problem gave is its own: refused, with the reason.
      if (!derived_) throw;
      budget *= kBudgetGrowth;
    }
  }
}

Aabb SpheresBackend::addRobotGeometry(const SolidShape& shape, const BodyRef& owner) {
  SphereTree set;
  try {
    set = file_spheres_.count(owner.index) != 0 ? fileCoverOf(shape, owner) : coverOf(shape);
  } catch (
      const TooManyVoxels& e) {  // the budget's or the file's fault: named there (a mesh's own errors pass)
    const auto given = file_spheres_.find(owner.index);
    throw InputError(given == file_spheres_.end() ? where_ : given->second.where,
                     "link '" + robot().linkName(owner.index) + "': " + e.what() +
                         (given == file_spheres_.end() ? "" : " (the grid spans its spheres too)"));
  }
  const Aabb box = boundsOf(set);
  link_parts_[{owner.index, owner.body}].push_back(static_cast<int>(geometries_.size()));
  geometries_.emplace_back(std::move(set));
  return box;
}

Aabb SpheresBackend::addGeometry(const SolidShape& shape) {
  Aabb box;
  if (const auto* prism = std::get_if<ConvexPrism>(&shape)) {
    for (const Eigen::Vector3d& v : prism->vertices) box.extend(v);
    geometries_.emplace_back(ObstacleSolid(makePolytope(*prism)));
  } else if (const auto* m = std::get_if<Mesh>(&shape)) {
    const auto mesh = mesh::loadMesh(m->file, m->scale);
    for (const Eigen::Vector3d& v : mesh->vertices) box.extend(v);
    geometries_.emplace_back(
        ObstacleSolid(std::make_shared<const TriangleTree>(mesh->vertices, mesh->triangles)));
  } else {
    std::visit(
        [&](const auto& primitive) {
          using T = std::decay_t<decltype(primitive)>;
          if constexpr (!std::is_same_v<T, ConvexPrism> && !std::is_same_v<T, Mesh>) {
            box = *primitiveBounds(Shape(primitive));
            geometries_.emplace_back(ObstacleSolid(primitive));
          }
        },
        shape);
  }
  return box;
}

std::string SpheresBackend::approximationOf(const BodyRef& body, const Shape& shape) const {
  const auto parts = link_parts_.find({body.index, body.body});
  if (body.kind != BodyRef::Kind::RobotLink || parts == link_parts_.end() ||
      std::holds_alternative<Sphere>(shape))
    return "";
  std::size_t count = 0;
  double overestimate = 0.0;
  for (int geometry : parts->second) {
    const auto& set = std::get<SphereTree>(geometries_[std::size_t(geometry)]);
    count += set.size();
    overestimate = std::max(overestimate, set.overestimate);
  }
  std::ostringstream text;
  text << count << " spheres containing the " << shapeKindName(shape);
  if (const auto added = file_added_.find(body.index); added != file_added_.end())
    text << " (" << count - added->second << " from " << sphere_file_ << ", " << added->second
         << " added where they left it uncovered)";
  text << " (reaching at most " << overestimate << " beyond it)";
  return text.str();
}

double SpheresBackend::largestOverestimate() const {
  double largest = 0.0;
  for (const auto& geometry : geometries_) {
    if (const auto* set = std::get_if<SphereTree>(&geometry)) largest = std::max(largest, set->overestimate);
  }
  return largest;
}

}  // namespace varplan::spheres
