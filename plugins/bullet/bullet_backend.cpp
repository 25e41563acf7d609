#include "bullet_backend.h"

#include <BulletCollision/CollisionShapes/btCapsuleShape.h>
#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <BulletCollision/CollisionShapes/btCylinderShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkEpa2.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkEpaPenetrationDepthSolver.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkPairDetector.h>
#include <BulletCollision/NarrowPhaseCollision/btPointCollector.h>
#include <BulletCollision/NarrowPhaseCollision/btVoronoiSimplexSolver.h>
#include <LinearMath/btConvexHullComputer.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <optional>

#include "bullet_kept_hull.h"
#include "hull_shape.h"
#include "mesh_loader.h"
#include "mesh_slabs.h"
#include "slab_cache.h"

namespace varplan::bullet_backend {
namespace {

// Margins relative to a solid's size: large enough for EPA, and compensated exactly
// (hulls) or bounded (cylinders).
constexpr double kHullMarginFraction = 1e-3;
constexpr double kCylinderMarginFraction = 1e-6;
constexpr int kGjkStarts = 3;
constexpr double kGjkSlack = 0.01;

btVector3 toBullet(const Eigen::Vector3d& v) {
  return {v.x(), v.y(), v.z()};
}
Eigen::Vector3d toEigen(const btVector3& v) {
  return {v.x(), v.y(), v.z()};
}
btTransform toBullet(const Eigen::Isometry3d& pose) {
  const Eigen::Matrix3d& r = pose.linear();
  btMatrix3x3 basis(r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1), r(1, 2), r(2, 0), r(2, 1), r(2, 2));
  return btTransform(basis, toBullet(pose.translation()));
}

/** For each query, the nearest of the points (the first of them in their order on a tie).
 *  Sorted along x, only the points within the best distance so far along x are measured:
 *  a 50,000-vertex mesh costs a sort, not 50,000 distances per hull vertex. */
std::vector<Eigen::Vector3d> nearestPoints(const std::vector<Eigen::Vector3d>& points,
                                           const std::vector<Eigen::Vector3d>& queries) {
  std::vector<std::size_t> order(points.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return points[a].x() < points[b].x() || (points[a].x() == points[b].x() && a < b);
  });
  std::vector<Eigen::Vector3d> nearest;
  for (const Eigen::Vector3d& q : queries) {
    const auto middle = std::lower_bound(order.begin(), order.end(), q.x(),
                                         [&](std::size_t i, double x) { return points[i].x() < x; });
    std::pair<double, std::size_t> best{std::numeric_limits<double>::infinity(), 0};
    auto consider = [&](std::size_t i) { best = std::min(best, {(points[i] - q).squaredNorm(), i}); };
    auto within = [&](std::size_t i) { return std::pow(points[i].x() - q.x(), 2) <= best.first; };
    for (auto it = middle; it != order.end() && within(*it); ++it) consider(*it);
    for (auto it = middle; it != order.begin() && within(*(it - 1)); --it) consider(*(it - 1));
    nearest.push_back(points[best.second]);
  }
  return nearest;
}

/** The exact hull of the points, its vertices among them. */
std::vector<Eigen::Vector3d> hullVertices(const std::vector<Eigen::Vector3d>& points) {
  // Only the hull's vertices matter to GJK. Bullet's hull computer works on quantised
  // coordinates, so each vertex it keeps is mapped back to the nearest input point:
  // the shape is then the exact hull of the input.
  btConvexHullShape reducer;
  for (const Eigen::Vector3d& p : points) reducer.addPoint(toBullet(p), false);
  if (points.size() > 8) reducer.optimizeConvexHull();
  std::vector<Eigen::Vector3d> kept;
  for (int i = 0; i < reducer.getNumPoints(); ++i) kept.push_back(toEigen(reducer.getUnscaledPoints()[i]));
  return nearestPoints(points, kept);
}

/** A solid for the hull of `vertices` (all of `points` inside it), bounded by `box`. */
std::unique_ptr<btConvexHullShape> hullShape(const std::vector<Eigen::Vector3d>& points,
                                             const std::vector<Eigen::Vector3d>& vertices, Aabb& box,
                                             double& margin) {
  for (const Eigen::Vector3d& p : points) box.extend(p);
  std::vector<btVector3> corners;
  for (const Eigen::Vector3d& v : vertices) corners.push_back(toBullet(v));
  auto shape = std::make_unique<HullShape>(corners);
  margin = kHullMarginFraction * std::max((box.hi - box.lo).minCoeff(), 1e-9);
  shape->setMargin(margin);
  return shape;
}

std::unique_ptr<btConvexHullShape> hull(const std::vector<Eigen::Vector3d>& points, Aabb& box,
                                        double& margin) {
  return hullShape(points, hullVertices(points), box, margin);
}

/** The mesh's hull vertices, kept between runs with the mesh: the hull of a heavy mesh costs
 *  more than loading it (the UR5's 40,000-triangle gripper parts). */
std::vector<Eigen::Vector3d> meshHullVertices(const mesh::TriangleMesh& mesh) {
  static const std::string derivation = "bullet hull vertices 1, Bullet " + std::to_string(btGetVersion());
  return mesh::cachedDerivedPoints(derivation, mesh.vertices, hullVertices);
}

/** The volume and area of the points' convex hull by Bullet's hull computer (0 when flat). */
mesh::HullMeasure hullMeasure(const std::vector<Eigen::Vector3d>& points) {
  mesh::HullMeasure measure;
  if (points.size() < 4) return measure;
  btConvexHullComputer hull;
  hull.compute(points.front().data(), int(sizeof(Eigen::Vector3d)), int(points.size()), 0.0, 0.0);
  if (hull.vertices.size() < 4) return measure;
  const btVector3 centre = hull.vertices[0];
  for (int f = 0; f < hull.faces.size(); ++f) {  // each face fanned from its first vertex
    const btConvexHullComputer::Edge* first = &hull.edges[hull.faces[f]];
    const btVector3 p0 = hull.vertices[first->getSourceVertex()];
    for (const btConvexHullComputer::Edge* e = first->getNextEdgeOfFace();
         e->getTargetVertex() != first->getSourceVertex(); e = e->getNextEdgeOfFace()) {
      const btVector3 p1 = hull.vertices[e->getSourceVertex()], p2 = hull.vertices[e->getTargetVertex()];
      measure.volume += std::abs((p0 - centre).dot((p1 - centre).cross(p2 - centre))) / 6.0;
      measure.area += 0.5 * (p1 - p0).cross(p2 - p0).length();
    }
  }
  return measure;
}

/** The hull vertices of each slab of the mesh (mesh::planSlabs()); one slab, the whole hull,
 *  when the mesh stays one hull. Kept between runs. */
std::vector<std::vector<Eigen::Vector3d>> slabHulls(const mesh::TriangleMesh& mesh) {
  static const std::string derivation = "bullet slab hulls 3, Bullet " + std::to_string(btGetVersion());
  const auto cut = [&mesh] {
    const std::vector<Eigen::Vector3d> whole = meshHullVertices(mesh);
    const mesh::SlabPlan plan = mesh::planSlabs(mesh, hullMeasure(whole), hullMeasure);
    std::vector<mesh::TriangleMesh> slabs;
    if (plan.slabs == 1) slabs.push_back({whole, {}});
    for (const std::vector<Eigen::Vector3d>& points : mesh::slabPoints(mesh, plan.axis, plan.slabs)) {
      if (plan.slabs > 1 && !points.empty())
        slabs.push_back({hullVertices(points), {}});  // every point counts
    }
    return slabs;
  };
  std::vector<std::vector<Eigen::Vector3d>> out;
  for (mesh::TriangleMesh& slab : mesh::cachedPieces(derivation, mesh, false, cut))
    out.push_back(std::move(slab.vertices));
  return out;
}

/** The farthest point of a shape's margin-free core along a world direction. */
Eigen::Vector3d support(const btConvexShape& shape, const btTransform& pose,
                        const Eigen::Vector3d& direction) {
  const btVector3 local = pose.getBasis().transpose() * toBullet(direction);
  // A lower bound needs the farthest vertex itself: a hull's scan, not GJK's climb.
  if (shape.getShapeType() == CUSTOM_CONVEX_SHAPE_TYPE)
    return toEigen(pose * static_cast<const HullShape&>(shape).scannedSupport(local));
  return toEigen(pose * shape.localGetSupportingVertexWithoutMargin(local));
}

/** A distance no larger than the true one between the cores: their gap along n (pointing
 *  from b to a), which every separating direction bounds from below. Bullet's GJK stops
 *  when a support point lies within 1 cm of an earlier one (GJK_DUPLICATED_EPS is a squared
 *  length, 1e-4), which overstates mesh hulls' distances by tens of micrometres; measured on
 *  the Panda in tests/plugins/distance_property_test.cpp. */
double separationAlong(const btConvexShape& a, const btTransform& ta, const btConvexShape& b,
                       const btTransform& tb, const Eigen::Vector3d& n) {
  return n.dot(support(a, ta, -n)) - n.dot(support(b, tb, n));
}

/** GJK's witnesses between two margin-free cores, and a lower bound of their distance. */
struct CoreGap {
  Eigen::Vector3d wa, wb;
  Eigen::Vector3d normal;  ///< from b to a
  double lower = 0.0;      ///< GJK's distance is an upper bound; the gap along its direction a lower one
};

/** GJK between the cores, or nothing when it finds them overlapping. Bullet's GJK now and then
 *  stops with witnesses whose direction barely separates the cores (a gap of 2.6e-6 where
 *  fcl measured 0.0216, the Panda's hand against a box on a MotionBenchMaker table_under_pick
 *  path); started again from that direction it converges. Up to kGjkStarts runs while the two
 *  bounds differ by more than kGjkSlack of the distance; the best lower bound is kept. */
std::optional<CoreGap> coreGap(const btConvexShape& a, const btTransform& ta, const btConvexShape& b,
                               const btTransform& tb) {
  btVector3 guess = ta.getOrigin() - tb.getOrigin();
  std::optional<CoreGap> best;
  for (int start = 0; start < kGjkStarts; ++start) {
    btGjkEpaSolver2::sResults core;
    if (!btGjkEpaSolver2::Distance(&a, ta, &b, tb, guess, core)) break;
    CoreGap gap;
    gap.wa = toEigen(core.witnesses[0]);
    gap.wb = toEigen(core.witnesses[1]);
    const Eigen::Vector3d between = gap.wa - gap.wb;
    gap.normal = between.norm() > 0.0 ? Eigen::Vector3d(between.normalized()) : Eigen::Vector3d::Zero();
    gap.lower = gap.normal.isZero()
                    ? core.distance
                    : std::min<double>(core.distance, separationAlong(a, ta, b, tb, gap.normal));
    if (!best || gap.lower > best->lower) best = gap;
    if (gap.normal.isZero() || core.distance - gap.lower <= kGjkSlack * core.distance) break;
    guess = toBullet(gap.normal);
  }
  return best;
}

/** The gap along `normal` (from b to a) between true solids that reach `offset_a` and
 *  `offset_b` beyond the cores: a lower bound of their distance, with the supporting points
 *  as witnesses. */
PairDistance gapAlong(const btConvexShape& a, double offset_a, const btTransform& ta, const btConvexShape& b,
                      double offset_b, const btTransform& tb, const Eigen::Vector3d& normal) {
  PairDistance out;
  out.distance = separationAlong(a, ta, b, tb, normal) - offset_a - offset_b;
  out.normal = normal;
  out.point_a = support(a, ta, -normal) - offset_a * normal;
  out.point_b = support(b, tb, normal) + offset_b * normal;
  return out;
}

}  // namespace

BulletBackend::BulletBackend(const RobotModel& robot, const World& world, const CollisionOptions& options)
    : PartBackend(robot, world, options) {
  const ParameterSet& p = options.parameters;
  coarse_tolerance_ = p.has("coarse_tolerance") ? p.getDouble("coarse_tolerance") : kDefaultCoarseTolerance;
  buildParts();
}

BulletBackend::~BulletBackend() = default;

std::string BulletBackend::approximationOf(const BodyRef& body, const Shape& shape) const {
  if (!std::holds_alternative<Mesh>(shape)) return "";
  const auto slabs = slabs_.find({int(body.kind), body.index, body.body});
  if (slabs == slabs_.end()) return "convex hull of the mesh";
  return "convex hulls of the mesh's " + std::to_string(slabs->second) + " slabs";
}

std::vector<SolidPart> BulletBackend::modelledParts(const SolidPart& part, const BodyRef& owner) {
  const auto* m = std::get_if<Mesh>(&part.shape);
  if (!m) return {part};
  const std::vector<std::vector<Eigen::Vector3d>> slabs = slabHulls(*mesh::loadMesh(m->file, m->scale));
  if (slabs.size() <= 1) return {part};
  slabs_[{int(owner.kind), owner.index, owner.body}] = int(slabs.size());
  std::vector<SolidPart> parts;
  for (const std::vector<Eigen::Vector3d>& vertices : slabs)
    parts.push_back({ConvexPrism{vertices, {}}, part.pose});
  return parts;
}

Aabb BulletBackend::addGeometry(const SolidShape& shape) {
  Aabb box;
  Solid solid;
  if (const auto* b = std::get_if<Box>(&shape)) {
    std::vector<Eigen::Vector3d> corners;
    for (int i = 0; i < 8; ++i) {
      corners.push_back(0.5 * Eigen::Vector3d((i & 1 ? 1 : -1) * b->size.x(), (i & 2 ? 1 : -1) * b->size.y(),
                                              (i & 4 ? 1 : -1) * b->size.z()));
    }
    solid.shape = hull(corners, box, solid.outset);
  } else if (const auto* s = std::get_if<Sphere>(&shape)) {
    solid.shape = std::make_unique<btSphereShape>(s->radius);
    solid.core_offset = s->radius;  // its core is the centre
    box = *primitiveBounds(*s);
  } else if (const auto* c = std::get_if<Cylinder>(&shape)) {
    auto cylinder = std::make_unique<btCylinderShapeZ>(btVector3(c->radius, c->radius, 0.5 * c->length));
    const double margin = kCylinderMarginFraction * std::min(c->radius, 0.5 * c->length);
    cylinder->setMargin(margin);
    solid.overstate = (std::sqrt(2.0) - 1.0) * margin;
    // The core is the cylinder shrunk by the margin; the true one lies within sqrt(2) margin of it.
    solid.core_offset = std::sqrt(2.0) * margin;
    solid.shape = std::move(cylinder);
    box = *primitiveBounds(*c);
  } else if (const auto* c = std::get_if<Capsule>(&shape)) {
    solid.shape = std::make_unique<btCapsuleShapeZ>(c->radius, c->length);
    solid.core_offset = c->radius;  // its core is the segment
    box = *primitiveBounds(*c);
  } else if (const auto* m = std::get_if<Mesh>(&shape)) {
    const auto loaded = mesh::loadMesh(m->file, m->scale);
    const std::vector<Eigen::Vector3d> vertices = meshHullVertices(*loaded);
    solid.shape = hullShape(loaded->vertices, vertices, box, solid.outset);
    solid.coarse = coarseHull(vertices);
    has_coarse_ = has_coarse_ || solid.coarse != nullptr;
  } else {
    solid.shape = hull(std::get<ConvexPrism>(shape).vertices, box, solid.outset);
  }
  solids_.push_back(std::move(solid));
  return box;
}

std::unique_ptr<BulletBackend::Solid> BulletBackend::coarseHull(
    const std::vector<Eigen::Vector3d>& vertices) const {
  const ReducedHull reduced = reduceHull(vertices, coarse_tolerance_);
  // Worth a second query only where it leaves most of the vertices out.
  if (2 * reduced.vertices.size() > vertices.size()) return nullptr;
  auto coarse = std::make_unique<Solid>();
  Aabb unused;
  coarse->shape = hullShape(reduced.vertices, reduced.vertices, unused, coarse->outset);
  coarse->core_offset = reduced.reach;  // the whole hull reaches no farther beyond the kept one
  return coarse;
}

PairDistance BulletBackend::pairDistance(int geometry_a, const Eigen::Isometry3d& pose_a, int geometry_b,
                                         const Eigen::Isometry3d& pose_b) const {
  return solidDistance(solids_[std::size_t(geometry_a)], toBullet(pose_a), solids_[std::size_t(geometry_b)],
                       toBullet(pose_b));
}

double BulletBackend::pairLowerBound(int geometry_a, const Eigen::Isometry3d& pose_a, int geometry_b,
                                     const Eigen::Isometry3d& pose_b) const {
  const Solid& a = solids_[std::size_t(geometry_a)];
  const Solid& b = solids_[std::size_t(geometry_b)];
  if (!a.coarse && !b.coarse) return -std::numeric_limits<double>::infinity();
  return solidDistance(a.coarse ? *a.coarse : a, toBullet(pose_a), b.coarse ? *b.coarse : b, toBullet(pose_b))
      .distance;
}

PairDistance BulletBackend::solidDistance(const Solid& a, const btTransform& ta, const Solid& b,
                                          const btTransform& tb) {
  PairDistance out;
  // Separated: GJK between the margin-free cores (btGjkPairDetector's GJK stops early on
  // long thin hulls, off by 1e-4 relative in tests here; btGjkEpa2's does not).
  if (const std::optional<CoreGap> gap = coreGap(*a.shape, ta, *b.shape, tb)) {
    out.normal = gap->normal;
    out.distance = gap->lower - a.core_offset - b.core_offset;
    if (out.distance > 0.0) {
      out.point_a = gap->wa - a.core_offset * out.normal;
      out.point_b = gap->wb + b.core_offset * out.normal;
      return out;
    }
  }
  // Overlapping (or touching within the cores' offsets): EPA with the margins on.
  btVoronoiSimplexSolver simplex;
  btGjkEpaPenetrationDepthSolver depth_solver;
  btGjkPairDetector detector(a.shape.get(), b.shape.get(), &simplex, &depth_solver);
  btGjkPairDetector::ClosestPointInput input;
  input.m_transformA = ta;
  input.m_transformB = tb;
  btPointCollector collector;
  detector.getClosestPoints(input, collector, nullptr);
  if (!collector.m_hasResult) {
    out.distance = 0.0;
    out.depth_known = false;
    out.normal = Eigen::Vector3d::Zero();
    out.point_a = toEigen(ta.getOrigin());
    out.point_b = toEigen(tb.getOrigin());
    return out;
  }
  // Bullet: normal on B pointing to A, point on B's inflated solid; A's lies `distance` along it.
  const Eigen::Vector3d normal = toEigen(collector.m_normalOnBInWorld);
  if (collector.m_distance > 0.0) {
    // Apart after all: GJK's early stop gave a direction along which the cores' gap is not
    // positive. The pair detector's normal may separate them; its gap is a lower bound too.
    const PairDistance apart = gapAlong(*a.shape, a.core_offset, ta, *b.shape, b.core_offset, tb, normal);
    if (apart.distance > 0.0) return apart;
  }
  const Eigen::Vector3d on_b = toEigen(collector.m_pointInWorld);
  const Eigen::Vector3d on_a = on_b + collector.m_distance * normal;
  out.distance = std::min(collector.m_distance + a.outset + b.outset - a.overstate - b.overstate, 0.0);
  out.point_a = on_a + a.outset * normal;
  out.point_b = on_b - b.outset * normal;
  out.normal = normal;
  return out;
}

}  // namespace varplan::bullet_backend
