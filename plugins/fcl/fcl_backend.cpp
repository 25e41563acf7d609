#include "fcl_backend.h"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/convex.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/detail/convexity_based_algorithm/minkowski_diff.h>
#include <fcl/narrowphase/distance.h>

#include <array>
#include <cmath>
#include <limits>
#include <optional>

#include "convex_hull.h"
#include "fcl_kept_hull.h"
#include "mesh_loader.h"
#include "mesh_slabs.h"
#include "slab_cache.h"
#include "varplan/kit/spatial/penetration_depth.h"

namespace varplan::fcl_backend {
namespace {

using Geometry = std::shared_ptr<fcl::CollisionGeometry<double>>;

Geometry triangleModel(const std::vector<Eigen::Vector3d>& vertices,
                       const std::vector<std::array<int, 3>>& triangles) {
  auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  std::vector<fcl::Triangle> faces;
  faces.reserve(triangles.size());
  for (const auto& t : triangles) faces.emplace_back(t[0], t[1], t[2]);
  model->beginModel();
  model->addSubModel(vertices, faces);
  model->endModel();
  return model;
}

Geometry convexModel(const std::vector<Eigen::Vector3d>& points,
                     const std::vector<std::array<int, 3>>& triangles) {
  auto vertices = std::make_shared<std::vector<Eigen::Vector3d>>(points);
  auto faces = std::make_shared<std::vector<int>>();
  for (const auto& t : triangles) faces->insert(faces->end(), {3, t[0], t[1], t[2]});
  return std::make_shared<fcl::Convexd>(vertices, static_cast<int>(triangles.size()), faces);
}

std::string meshKey(const Mesh& mesh) {
  return mesh.file.string() + " " + std::to_string(mesh.scale.x()) + " " + std::to_string(mesh.scale.y()) +
         " " + std::to_string(mesh.scale.z());
}

/** The volume and area of the points' hull by qhull (0 where it has none). */
mesh::HullMeasure qhullMeasure(const std::vector<Eigen::Vector3d>& points) {
  mesh::HullMeasure measure;
  const std::optional<ConvexHull> hull = convexHull(points);
  if (!hull) return measure;
  for (const auto& t : hull->triangles) {  // outward triangles: the divergence theorem
    const Eigen::Vector3d &a = hull->vertices[std::size_t(t[0])], &b = hull->vertices[std::size_t(t[1])],
                          &c = hull->vertices[std::size_t(t[2])];
    measure.volume += a.dot(b.cross(c)) / 6.0;
    measure.area += 0.5 * (b - a).cross(c - a).norm();
  }
  return measure;
}

/** The mesh's hull by qhull, or nothing for a flat mesh. qhull on a heavy mesh (the UR5's
 *  115,000-vertex sensor) costs a second: kept between runs. */
std::optional<mesh::TriangleMesh> meshHull(const mesh::TriangleMesh& triangles) {
  static const std::string derivation = std::string("fcl convex hull 1, qhull ") + qhullVersion();
  return mesh::cachedDerivedMesh(derivation, triangles.vertices,
                                 [](const std::vector<Eigen::Vector3d>& points) {
                                   std::optional<mesh::TriangleMesh> out;
                                   if (auto computed = convexHull(points))
                                     out = mesh::TriangleMesh{computed->vertices, computed->triangles};
                                   return out;
                                 });
}

/** The hulls of the mesh's slabs (mesh::planSlabs); one slab, the whole hull, when the mesh
 *  stays one hull or a slab has no solid hull. Kept between runs. */
std::vector<ConvexPrism> slabHulls(const mesh::TriangleMesh& triangles, const mesh::TriangleMesh& whole) {
  static const std::string derivation = std::string("fcl slab hulls 2, qhull ") + qhullVersion();
  const auto cut = [&] {
    const mesh::SlabPlan plan = mesh::planSlabs(triangles, qhullMeasure(whole.vertices), qhullMeasure);
    std::vector<mesh::TriangleMesh> slabs;
    for (const std::vector<Eigen::Vector3d>& points : mesh::slabPoints(triangles, plan.axis, plan.slabs)) {
      if (plan.slabs == 1 || points.empty()) continue;
      const std::optional<ConvexHull> hull = convexHull(points);
      if (!hull) return std::vector<mesh::TriangleMesh>{whole};  // a flat slab: the whole hull instead
      slabs.push_back({hull->vertices, hull->triangles});
    }
    if (slabs.empty()) slabs.push_back(whole);
    return slabs;
  };
  std::vector<ConvexPrism> out;
  for (mesh::TriangleMesh& slab : mesh::cachedPieces(derivation, triangles, true, cut))
    out.push_back({std::move(slab.vertices), std::move(slab.triangles)});
  return out;
}

}  // namespace

FclBackend::FclBackend(const RobotModel& robot, const World& world, const CollisionOptions& options)
    : PartBackend(robot, world, options) {
  const ParameterSet& p = options.parameters;
  hull_meshes_ = !p.has("mesh_model") || p.getString("mesh_model") == kConvexHull;
  coarse_tolerance_ = p.has("coarse_tolerance") ? p.getDouble("coarse_tolerance") : kDefaultCoarseTolerance;
  buildParts();
}

FclBackend::~FclBackend() = default;

std::string FclBackend::approximationOf(const BodyRef& body, const Shape& shape) const {
  const auto* mesh = std::get_if<Mesh>(&shape);
  const auto slabs = slabs_.find({int(body.kind), body.index, body.body});
  if (mesh && slabs != slabs_.end())
    return "convex hulls of the mesh's " + std::to_string(slabs->second) + " slabs";
  return mesh && hulled_files_.count(meshKey(*mesh)) ? "convex hull of the mesh" : "";
}

std::vector<SolidPart> FclBackend::modelledParts(const SolidPart& part, const BodyRef& owner) {
  const auto* m = std::get_if<Mesh>(&part.shape);
  if (!m || !hull_meshes_) return {part};
  const auto triangles = mesh::loadMesh(m->file, m->scale);
  const std::optional<mesh::TriangleMesh> whole = meshHull(*triangles);
  if (!whole) return {part};  // a flat mesh keeps its triangles
  const std::vector<ConvexPrism> slabs = slabHulls(*triangles, *whole);
  if (slabs.size() <= 1) return {part};
  slabs_[{int(owner.kind), owner.index, owner.body}] = int(slabs.size());
  std::vector<SolidPart> parts;
  for (const ConvexPrism& slab : slabs) parts.push_back({slab, part.pose});
  return parts;
}

Geometry FclBackend::meshGeometry(const Mesh& mesh, Aabb& box, Coarse& coarse) {
  const auto triangles = mesh::loadMesh(mesh.file, mesh.scale);
  for (const Eigen::Vector3d& v : triangles->vertices) box.extend(v);
  const std::optional<mesh::TriangleMesh> hull = meshHull(*triangles);
  if (hull) coarse = coarseHull(hull->vertices);  // holds the mesh either way
  if (hull && hull_meshes_) {
    hulled_files_.insert(meshKey(mesh));
    for (const Eigen::Vector3d& v : hull->vertices) box.extend(v);  // grown by roundoff
    return convexModel(hull->vertices, hull->triangles);
  }
  return triangleModel(triangles->vertices, triangles->triangles);
}

FclBackend::Coarse FclBackend::coarseHull(const std::vector<Eigen::Vector3d>& hull) const {
  const ReducedHull reduced = reduceHull(hull, coarse_tolerance_);
  // Worth a second query only where it leaves most of the vertices out.
  if (2 * reduced.vertices.size() > hull.size()) return {};
  return {convexModel(reduced.vertices, {}), reduced.reach};  // GJK needs only the vertices
}

Aabb FclBackend::addGeometry(const SolidShape& shape) {
  Aabb box;
  Geometry geometry;
  bool mesh = false;
  Coarse coarse;
  if (const auto* b = std::get_if<Box>(&shape)) {
    geometry = std::make_shared<fcl::Boxd>(b->size);
  } else if (const auto* s = std::get_if<Sphere>(&shape)) {
    geometry = std::make_shared<fcl::Sphered>(s->radius);
  } else if (const auto* c = std::get_if<Cylinder>(&shape)) {
    geometry = std::make_shared<fcl::Cylinderd>(c->radius, c->length);
  } else if (const auto* c = std::get_if<Capsule>(&shape)) {
    geometry = std::make_shared<fcl::Capsuled>(c->radius, c->length);
  } else if (const auto* m = std::get_if<Mesh>(&shape)) {
    geometry = meshGeometry(*m, box, coarse);
    has_coarse_ = has_coarse_ || coarse.shape != nullptr;
    mesh = geometry->getNodeType() != fcl::GEOM_CONVEX;
  } else {
    const auto& prism = std::get<ConvexPrism>(shape);
    geometry = convexModel(prism.vertices, prism.triangles);
    for (const Eigen::Vector3d& v : prism.vertices) box.extend(v);
  }
  if (!std::holds_alternative<Mesh>(shape) && !std::holds_alternative<ConvexPrism>(shape)) {
    std::visit(
        [&box](const auto& s) {
          using T = std::decay_t<decltype(s)>;
          if constexpr (!std::is_same_v<T, ConvexPrism>) box = *primitiveBounds(Shape{s});
        },
        shape);
  }
  geometries_.push_back(std::move(geometry));
  is_mesh_.push_back(mesh);
  coarse_.push_back(std::move(coarse));
  return box;
}

namespace {

// How far below FCL's distance the gap along its witnesses' direction may lie before core's
// GJK is asked too: relative to the distance.
constexpr double kGjkSlack = 0.01;

/** An FCL convex shape posed in the world as core's GJK/EPA takes it: spheres and capsules
 *  as their centre point and axis segment with the radius. */
ConvexSolid convexSolid(const fcl::CollisionGeometryd* geometry, const Eigen::Isometry3d& pose) {
  if (const auto* sphere = dynamic_cast<const fcl::Sphered*>(geometry)) {
    const Eigen::Vector3d centre = pose.translation();
    return {[centre](const Eigen::Vector3d&) { return centre; }, sphere->radius};
  }
  if (const auto* capsule = dynamic_cast<const fcl::Capsuled*>(geometry)) {
    const Eigen::Vector3d axis = pose.linear().col(2) * (capsule->lz / 2.0), centre = pose.translation();
    return {[axis, centre](const Eigen::Vector3d& d) {
              return Eigen::Vector3d(centre + (d.dot(axis) >= 0.0 ? axis : -axis));
            },
            capsule->radius};
  }
  const auto* shape = static_cast<const fcl::ShapeBased*>(geometry);
  return {[shape, pose](const Eigen::Vector3d& d) {
            return Eigen::Vector3d(
                pose * fcl::detail::getSupport(shape, Eigen::Vector3d(pose.linear().transpose() * d)));
          },
          0.0};
}

/** The depth of two overlapping convex FCL shapes. Core's EPA, not FCL's libccd one: that
 *  one iterates hash sets of pointers, so its last digits followed the heap's addresses
 *  (the same query gave -0.0706462159 and -0.0706462362) and FCL's own EPA fails on spheres. */
std::optional<PairDistance> convexPenetration(const fcl::CollisionGeometryd* a,
                                              const Eigen::Isometry3d& pose_a,
                                              const fcl::CollisionGeometryd* b,
                                              const Eigen::Isometry3d& pose_b) {
  const std::optional<Penetration> found = penetration(convexSolid(a, pose_a), convexSolid(b, pose_b));
  if (!found) return std::nullopt;
  PairDistance out;
  out.distance = -found->depth;
  out.point_a = found->point_a;
  out.point_b = found->point_b;
  out.normal = found->normal;
  return out;
}

PairDistance contactWithoutDepth(const fcl::CollisionGeometryd* a, const Eigen::Isometry3d& pose_a,
                                 const fcl::CollisionGeometryd* b, const Eigen::Isometry3d& pose_b) {
  // FCL 0.7 has no depth for BVH (mesh) pairs: report the contact.
  PairDistance out;
  out.distance = 0.0;
  out.depth_known = false;
  fcl::CollisionRequestd contact_request(1, true);
  fcl::CollisionResultd contact_result;
  fcl::collide(a, pose_a, b, pose_b, contact_request, contact_result);
  if (contact_result.numContacts() > 0) {
    out.point_a = out.point_b = contact_result.getContact(0).pos;
  }
  return out;
}

/** How far apart two convex shapes are along `normal` (from b to a): a lower bound of their
 *  distance whatever the direction, equal to it along the true normal. GJK stops short on
 *  some hull pairs and overstates the distance (1.3e-7 m seen on two Panda link hulls). */
double gapAlong(const fcl::CollisionGeometryd* a, const Eigen::Isometry3d& pose_a,
                const fcl::CollisionGeometryd* b, const Eigen::Isometry3d& pose_b,
                const Eigen::Vector3d& normal) {
  const auto* shape_a = static_cast<const fcl::ShapeBased*>(a);
  const auto* shape_b = static_cast<const fcl::ShapeBased*>(b);
  const Eigen::Vector3d low_a =
      pose_a * fcl::detail::getSupport(shape_a, Eigen::Vector3d(pose_a.linear().transpose() * -normal));
  const Eigen::Vector3d high_b =
      pose_b * fcl::detail::getSupport(shape_b, Eigen::Vector3d(pose_b.linear().transpose() * normal));
  return normal.dot(low_a - high_b);
}

/** FCL's GJK stops short on some hull pairs, with witnesses whose direction is far from the
 *  normal: a UR5 wrist's hull against a shelf read 0.0131 m with a gap of -0.00025 along it,
 *  where bullet measures 0.00965 (tests/plugins/fcl_hull_test.cpp). Core's GJK for a second
 *  opinion; the larger of the two lower bounds is kept, with its witnesses. */
void takeCoreGjkIfBetter(const fcl::CollisionGeometryd* a, const Eigen::Isometry3d& pose_a,
                         const fcl::CollisionGeometryd* b, const Eigen::Isometry3d& pose_b,
                         PairDistance& out) {
  const std::optional<Separation> core = convexSeparation(convexSolid(a, pose_a), convexSolid(b, pose_b));
  if (!core) return;
  const double lower = std::min(core->distance, gapAlong(a, pose_a, b, pose_b, core->normal));
  if (!(lower > out.distance)) return;
  out.distance = lower;
  out.point_a = core->point_a;
  out.point_b = core->point_b;
  out.normal = core->normal;
}

/** The distance of two FCL geometries that are apart, or nothing where they touch or
 *  overlap; `triangles`: either is a triangle BVH. */
std::optional<PairDistance> separation(const fcl::CollisionGeometryd* a, const Eigen::Isometry3d& pose_a,
                                       const fcl::CollisionGeometryd* b, const Eigen::Isometry3d& pose_b,
                                       bool triangles) {
  fcl::DistanceRequestd request;
  request.enable_nearest_points = true;
  request.gjk_solver_type = fcl::GST_INDEP;
  request.distance_tolerance = 1e-10;  // GJK's default 1e-6 overstates cylinder distances by ~1e-6
  fcl::DistanceResultd result;
  fcl::distance(a, pose_a, b, pose_b, request, result);
  if (!(result.min_distance > 0.0)) return std::nullopt;
  PairDistance out;
  out.distance = result.min_distance;
  out.point_a = result.nearest_points[0];
  out.point_b = result.nearest_points[1];
  // FCL 0.7 returns some mesh-primitive witnesses (mesh-sphere, seen here) in each
  // object's own frame rather than the world's: keep whichever reading matches the distance.
  const Eigen::Vector3d local_a = pose_a * out.point_a, local_b = pose_b * out.point_b;
  const double tolerance = 1e-9 + 1e-6 * result.min_distance;
  if (std::abs((out.point_a - out.point_b).norm() - result.min_distance) > tolerance &&
      std::abs((local_a - local_b).norm() - result.min_distance) <= tolerance) {
    out.point_a = local_a;
    out.point_b = local_b;
  }
  const Eigen::Vector3d gap = out.point_a - out.point_b;
  if (gap.norm() > 0.0) out.normal = gap.normalized();
  if (!triangles && gap.norm() > 0.0) {
    out.distance = std::min(out.distance, gapAlong(a, pose_a, b, pose_b, out.normal));
    if (result.min_distance - out.distance > kGjkSlack * result.min_distance)
      takeCoreGjkIfBetter(a, pose_a, b, pose_b, out);
  }
  return out;
}

/** The distance of two FCL geometries; `triangles`: either is a triangle BVH (no depth). */
PairDistance geometryDistance(const fcl::CollisionGeometryd* a, const Eigen::Isometry3d& pose_a,
                              const fcl::CollisionGeometryd* b, const Eigen::Isometry3d& pose_b,
                              bool triangles) {
  if (std::optional<PairDistance> apart = separation(a, pose_a, b, pose_b, triangles)) return *apart;
  if (!triangles) {
    if (std::optional<PairDistance> overlap = convexPenetration(a, pose_a, b, pose_b)) return *overlap;
  }
  return contactWithoutDepth(a, pose_a, b, pose_b);
}

}  // namespace

PairDistance FclBackend::pairDistance(int geometry_a, const Eigen::Isometry3d& pose_a, int geometry_b,
                                      const Eigen::Isometry3d& pose_b) const {
  const auto ia = std::size_t(geometry_a), ib = std::size_t(geometry_b);
  return geometryDistance(geometries_[ia].get(), pose_a, geometries_[ib].get(), pose_b,
                          is_mesh_[ia] || is_mesh_[ib]);
}

double FclBackend::pairLowerBound(int geometry_a, const Eigen::Isometry3d& pose_a, int geometry_b,
                                  const Eigen::Isometry3d& pose_b) const {
  const auto ia = std::size_t(geometry_a), ib = std::size_t(geometry_b);
  const Coarse &a = coarse_[ia], &b = coarse_[ib];
  if (!a.shape && !b.shape) return -std::numeric_limits<double>::infinity();
  const bool triangles = (!a.shape && is_mesh_[ia]) || (!b.shape && is_mesh_[ib]);
  const std::optional<PairDistance> apart =
      separation(a.shape ? a.shape.get() : geometries_[ia].get(), pose_a,
                 b.shape ? b.shape.get() : geometries_[ib].get(), pose_b, triangles);
  // Overlapping coarse hulls say nothing of the depth: no bound then.
  return apart ? apart->distance - a.reach - b.reach : -std::numeric_limits<double>::infinity();
}

bool FclBackend::pairCollides(int geometry_a, const Eigen::Isometry3d& pose_a, int geometry_b,
                              const Eigen::Isometry3d& pose_b) const {
  fcl::CollisionRequestd request;
  request.gjk_solver_type = fcl::GST_INDEP;
  fcl::CollisionResultd result;
  fcl::collide(geometries_[std::size_t(geometry_a)].get(), pose_a, geometries_[std::size_t(geometry_b)].get(),
               pose_b, request, result);
  return result.isCollision();
}

}  // namespace varplan::fcl_backend
