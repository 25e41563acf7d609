#include "planar_polygon_backend.h"

#include <cmath>
#include <limits>

#include "varplan/kit/planar/planar_geometry.h"
#include "varplan/plugin/errors.h"

namespace varplan::planar_polygon {
namespace {

/** Vertices of a planar shape in its owner's frame, or an error for 3D shapes. */
std::vector<Point> planarOutline(const Body& body, const std::string& owner) {
  const Eigen::Isometry3d& pose = body.pose;
  const Eigen::Matrix3d& r = pose.linear();
  if (std::abs(r(2, 2) - 1.0) > 1e-9) {
    throw InputError(owner, "planar_polygon backend: body '" + body.name + "' is not in the xy-plane");
  }
  std::vector<Point> local;
  if (const auto* rect = std::get_if<Rectangle>(&body.shape)) {
    const Point h = 0.5 * rect->size;
    local = {Point(-h.x(), -h.y()), Point(h.x(), -h.y()), Point(h.x(), h.y()), Point(-h.x(), h.y())};
  } else if (const auto* polygon = std::get_if<Polygon>(&body.shape)) {
    local = polygon->vertices;
  } else {
    throw InputError(owner, "planar_polygon backend handles planar shapes only; body '" + body.name +
                                "' is a " + shapeKindName(body.shape) + " (use the fcl or bullet backend)");
  }
  std::vector<Point> out;
  for (const Point& p : local) out.push_back((pose * Eigen::Vector3d(p.x(), p.y(), 0.0)).head<2>());
  return out;
}

void boxOf(std::span<const Point> points, Point& lo, Point& hi) {
  lo = hi = points[0];
  for (const Point& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
}

double boxGap(const Point& alo, const Point& ahi, const Point& blo, const Point& bhi) {
  const Point gap = (blo - ahi).cwiseMax(alo - bhi).cwiseMax(Point::Zero());
  return gap.norm();
}

/** A lower bound of a pair's padded signed distance from its box gap: none when the boxes
 *  overlap, since the pieces may then overlap by as much as their boxes allow. */
double lowerBound(double box_gap, double padding) {
  return box_gap > 0.0 ? box_gap - padding : -std::numeric_limits<double>::infinity();
}

}  // namespace

struct PlanarPolygonBackend::Scratch {
  std::vector<Point> vertices;
  std::vector<PosedPiece> pieces;
  SelfPairTree<2>::Boxes tree;  ///< the pieces' boxes (part_lo, part_hi) and the self-pair tree's
};

namespace {

/** Every piece pair of the link pairs the robot asks to check. */
std::vector<std::pair<int, int>> pieceSelfPairs(const RobotModel& robot,
                                                const std::vector<std::vector<int>>& pieces_of_link) {
  std::vector<std::pair<int, int>> pairs;
  for (const auto& [link_a, link_b] : robot.selfCollisionPairs()) {
    for (int pa : pieces_of_link[static_cast<std::size_t>(link_a)]) {
      for (int pb : pieces_of_link[static_cast<std::size_t>(link_b)]) pairs.emplace_back(pa, pb);
    }
  }
  return pairs;
}

}  // namespace

PlanarPolygonBackend::PlanarPolygonBackend(const RobotModel& robot, const World& world,
                                           const CollisionOptions& options)
    : CollisionBackend(robot, world, options) {
  pieces_of_link_.resize(static_cast<std::size_t>(robot.linkCount()));
  for (int link = 0; link < robot.linkCount(); ++link) {
    const std::vector<Body>& bodies = robot.linkBodies(link);
    for (std::size_t b = 0; b < bodies.size(); ++b) {
      const std::vector<Point> outline = planarOutline(bodies[b], "robot link " + robot.linkName(link));
      for (auto& convex : planar::convexDecomposition(outline)) {
        pieces_of_link_[link].push_back(static_cast<int>(robot_pieces_.size()));
        robot_pieces_.push_back({{BodyRef::Kind::RobotLink, link, static_cast<int>(b)}, std::move(convex)});
      }
    }
  }
  for (std::size_t i = 0; i < world.obstacles.size(); ++i) {
    const std::vector<Point> outline =
        planarOutline(world.obstacles[i], "world obstacle " + world.obstacles[i].name);
    for (auto& convex : planar::convexDecomposition(outline)) {
      Point lo, hi;
      boxOf(convex, lo, hi);
      obstacle_boxes_.emplace_back(lo, hi);
      obstacle_pieces_.push_back({{BodyRef::Kind::Obstacle, static_cast<int>(i), 0}, std::move(convex)});
    }
  }
  // The tree counts allowed pairs in a (pieces + 1)^2 table.
  constexpr std::size_t kMaxPieces = 4096;
  if (robot_pieces_.size() > kMaxPieces) {
    throw InputError("robot", "planar_polygon backend: the robot's bodies split into " +
                                  std::to_string(robot_pieces_.size()) + " convex pieces; at most " +
                                  std::to_string(kMaxPieces) + " are supported");
  }
  self_pairs_.emplace(static_cast<int>(robot_pieces_.size()), pieceSelfPairs(robot, pieces_of_link_));
}

void PlanarPolygonBackend::pose(const std::vector<Eigen::Isometry3d>& link_poses, Scratch& scratch) const {
  scratch.vertices.clear();
  scratch.pieces.clear();
  scratch.tree.part_lo.resize(robot_pieces_.size());
  scratch.tree.part_hi.resize(robot_pieces_.size());
  for (std::size_t k = 0; k < robot_pieces_.size(); ++k) {
    const Piece& piece = robot_pieces_[k];
    const Eigen::Isometry3d& frame = link_poses[static_cast<std::size_t>(piece.owner.index)];
    const Eigen::Matrix2d r = frame.linear().topLeftCorner<2, 2>();
    const Point t = frame.translation().head<2>();
    const std::size_t first = scratch.vertices.size();
    for (const Point& v : piece.vertices) scratch.vertices.push_back(r * v + t);
    scratch.pieces.push_back({first, piece.vertices.size(), static_cast<int>(k)});
    boxOf(std::span<const Point>(scratch.vertices).subspan(first, piece.vertices.size()),
          scratch.tree.part_lo[k], scratch.tree.part_hi[k]);
  }
  if (self_pairs_->pairCount() > 0) self_pairs_->setBoxes(scratch.tree);
}

/** Keeps the pair if it is closer than the best so far. */
void keepCloser(DistanceResult& best, const ConvexDistance& d, double padding, const BodyRef& a,
                const BodyRef& b) {
  const double value = d.distance - padding;
  if (value >= best.distance) return;
  best.distance = value;
  best.body_a = a;
  best.body_b = b;
  best.point_a = Eigen::Vector3d(d.point_a.x(), d.point_a.y(), 0.0);
  best.point_b = Eigen::Vector3d(d.point_b.x(), d.point_b.y(), 0.0);
  best.normal = Eigen::Vector3d(d.normal.x(), d.normal.y(), 0.0);
}

DistanceResult PlanarPolygonBackend::query(const std::vector<Eigen::Isometry3d>& link_poses,
                                           QueryContext& context, double stop_at, double ignore_above) const {
  Scratch& scratch = context.scratch<Scratch>(this);
  pose(link_poses, scratch);
  const double pad = options().padding;
  DistanceResult best;
  best.distance = std::numeric_limits<double>::infinity();
  auto consider = [&best](const ConvexDistance& d, double padding, const BodyRef& a, const BodyRef& b) {
    keepCloser(best, d, padding, a, b);
  };
  // A pair whose box gap already exceeds what can matter is skipped unseen.
  auto skip = [&best, ignore_above](double lower_bound) {
    return lower_bound >= std::min(best.distance, ignore_above);
  };
  auto span = [&](const PosedPiece& p) {
    return std::span<const Point>(scratch.vertices).subspan(p.first, p.count);
  };
  const std::optional<PlanarBounds>& bounds = world().bounds;

  for (std::size_t k = 0; k < scratch.pieces.size(); ++k) {
    const PosedPiece& piece = scratch.pieces[k];
    const Point& piece_lo = scratch.tree.part_lo[k];
    const Point& piece_hi = scratch.tree.part_hi[k];
    const BodyRef& owner = robot_pieces_[static_cast<std::size_t>(piece.robot_piece)].owner;
    if (bounds) {
      // Lower bound from the box: the nearest wall is no closer to the piece than to its box.
      const double box_gap = std::min({piece_lo.x() - bounds->min.x(), bounds->max.x() - piece_hi.x(),
                                       piece_lo.y() - bounds->min.y(), bounds->max.y() - piece_hi.y()});
      if (!skip(box_gap - pad)) {
        consider(distanceToBoundsExterior(span(piece), bounds->min, bounds->max), pad, owner,
                 {BodyRef::Kind::Bounds, -1, 0});
      }
    }
    for (std::size_t o = 0; o < obstacle_pieces_.size(); ++o) {
      const auto& [lo, hi] = obstacle_boxes_[o];
      if (skip(lowerBound(boxGap(piece_lo, piece_hi, lo, hi), pad))) continue;
      consider(convexDistance(span(piece), obstacle_pieces_[o].vertices), pad, owner,
               obstacle_pieces_[o].owner);
      if (best.distance <= stop_at) return best;
    }
    if (best.distance <= stop_at) return best;
  }
  if (self_pairs_->pairCount() == 0) return best;
  self_pairs_->search(
      scratch.tree, 2.0 * pad, [&] { return std::min(best.distance, ignore_above); },
      [&](int pa, int pb) {
        const PosedPiece& a = scratch.pieces[static_cast<std::size_t>(pa)];
        const PosedPiece& b = scratch.pieces[static_cast<std::size_t>(pb)];
        consider(convexDistance(span(a), span(b)), 2.0 * pad,
                 robot_pieces_[static_cast<std::size_t>(pa)].owner,
                 robot_pieces_[static_cast<std::size_t>(pb)].owner);
        return best.distance <= stop_at;
      });
  return best;
}

DistanceResult PlanarPolygonBackend::doDistance(const std::vector<Eigen::Isometry3d>& link_poses,
                                                QueryContext& context) const {
  const double infinity = std::numeric_limits<double>::infinity();
  return query(link_poses, context, -infinity, infinity);
}

DistanceResult PlanarPolygonBackend::doDistanceBelow(const std::vector<Eigen::Isometry3d>& link_poses,
                                                     QueryContext& context, double enough) const {
  if (!(enough > 0.0)) return doDistance(link_poses, context);  // as PartBackend's
  return query(link_poses, context, -std::numeric_limits<double>::infinity(), enough);
}

bool PlanarPolygonBackend::doInCollision(const std::vector<Eigen::Isometry3d>& link_poses,
                                         QueryContext& context) const {
  // Only pairs that may touch matter: a box gap above zero cannot hide a collision.
  return query(link_poses, context, 0.0, std::nextafter(0.0, 1.0)).distance <= 0.0;
}

}  // namespace varplan::planar_polygon
