#include "varplan/kit/spatial/part_backend.h"

#include <map>

namespace varplan {

std::vector<SolidPart> solidParts(const Body& body, double thickness) {
  std::vector<SolidPart> parts;
  if (const auto* rectangle = std::get_if<Rectangle>(&body.shape)) {
    parts.push_back({Box{{rectangle->size.x(), rectangle->size.y(), thickness}}, body.pose});
  } else if (const auto* polygon = std::get_if<Polygon>(&body.shape)) {
    for (ConvexPrism& prism : extrudePolygon(*polygon, thickness))
      parts.push_back({std::move(prism), body.pose});
  } else {
    std::visit(
        [&](const auto& shape) {
          using T = std::decay_t<decltype(shape)>;
          if constexpr (!std::is_same_v<T, Rectangle> && !std::is_same_v<T, Polygon>) {
            parts.push_back({shape, body.pose});
          }
        },
        body.shape);
  }
  return parts;
}

std::vector<SolidPart> PartBackend::modelledPartsOf(const Body& body, double thickness,
                                                    const BodyRef& owner) {
  std::vector<SolidPart> parts;
  for (const SolidPart& solid : solidParts(body, thickness)) {
    for (SolidPart& piece : modelledParts(solid, owner)) parts.push_back(std::move(piece));
  }
  return parts;
}

PartBackend::PartBackend(const RobotModel& robot, const World& world, const CollisionOptions& options)
    : CollisionBackend(robot, world, options) {}

void PartBackend::buildParts() {
  bool planar = world().bounds.has_value();
  for (const Body& body : world().obstacles) planar = planar || isPlanar(body.shape);
  for (int link = 0; link < robot().linkCount(); ++link) {
    for (const Body& body : robot().linkBodies(link)) planar = planar || isPlanar(body.shape);
  }
  const double thickness = planar ? planarExtrusionThickness(robot(), world()) : 0.0;

  std::map<std::pair<int, int>, int> pieces;  // (link, body) -> piece count
  for (int link = 0; link < robot().linkCount(); ++link) {
    const std::vector<Body>& bodies = robot().linkBodies(link);
    for (int b = 0; b < static_cast<int>(bodies.size()); ++b) {
      const BodyRef owner{BodyRef::Kind::RobotLink, link, b};
      const std::vector<SolidPart> parts = modelledPartsOf(bodies[std::size_t(b)], thickness, owner);
      pieces[{link, b}] = static_cast<int>(parts.size());
      for (const SolidPart& part : parts) {
        const int id = static_cast<int>(robot_parts_.size() + obstacle_parts_.size());
        const Aabb box = addRobotGeometry(part.shape, owner);
        robot_parts_.push_back({owner, id, part.pose, box});
      }
    }
  }
  auto add_obstacle = [&](const Body& body, BodyRef owner) {
    for (const SolidPart& part : modelledPartsOf(body, thickness, owner)) {
      const int id = static_cast<int>(robot_parts_.size() + obstacle_parts_.size());
      const Aabb box = addGeometry(part.shape);
      obstacle_parts_.push_back({owner, id, part.pose, box});
      obstacle_boxes_.push_back(box.transformed(part.pose));
    }
  };
  for (std::size_t o = 0; o < world().obstacles.size(); ++o) {
    add_obstacle(world().obstacles[o], {BodyRef::Kind::Obstacle, static_cast<int>(o), 0});
  }
  if (world().bounds) {
    for (const Body& wall : planarBoundsWalls(*world().bounds, thickness)) {
      add_obstacle(wall, {BodyRef::Kind::Bounds, -1, 0});
    }
  }
  const RobotPartIndex index(robot(), [&](const BodyRef& ref) { return pieces.at({ref.index, ref.body}); });
  self_pairs_ = index.self_pairs;
}

PartBackend::Scratch& PartBackend::poseRobotParts(const std::vector<Eigen::Isometry3d>& link_poses,
                                                  QueryContext& context) const {
  Scratch& scratch = context.scratch<Scratch>(this);
  scratch.poses.clear();
  scratch.boxes.clear();
  for (const Placed& part : robot_parts_) {
    scratch.poses.push_back(link_poses[std::size_t(part.owner.index)] * part.pose);
    scratch.boxes.push_back(part.box.transformed(scratch.poses.back()));
  }
  return scratch;
}

DistanceResult PartBackend::query(const std::vector<Eigen::Isometry3d>& link_poses, QueryContext& context,
                                  double stop_at, double ignore_above) const {
  Scratch& scratch = poseRobotParts(link_poses, context);
  const std::vector<Eigen::Isometry3d>& poses = scratch.poses;
  const double padding = options().padding;
  struct Posed {
    const Placed& a;
    const Placed& b;
    const Eigen::Isometry3d& pose_a;
    const Eigen::Isometry3d& pose_b;
    double pad;
  };
  auto posed = [&](const CandidatePair& pair) {
    const Placed& b = pair.self ? robot_parts_[std::size_t(pair.b)] : obstacle_parts_[std::size_t(pair.b)];
    return Posed{robot_parts_[std::size_t(pair.a)], b, poses[std::size_t(pair.a)],
                 pair.self ? poses[std::size_t(pair.b)] : b.pose, (pair.self ? 2.0 : 1.0) * padding};
  };
  auto exact = [&](const CandidatePair& pair, double best) {
    const Posed p = posed(pair);
    const PairDistance d = pairDistanceBelow(p.a.geometry, p.pose_a, p.b.geometry, p.pose_b, best + p.pad);
    DistanceResult result;
    result.distance = d.distance - p.pad;
    result.depth_known = d.depth_known;
    result.body_a = p.a.owner;
    result.body_b = p.b.owner;
    result.point_a = d.point_a;
    result.point_b = d.point_b;
    result.normal = d.normal;
    return result;
  };
  // The parts' oriented boxes first, the backend's coarser geometry only where they leave
  // the pair a candidate.
  const bool coarse = hasPairLowerBounds();
  auto lower = [&](const CandidatePair& pair, double beat) {
    const Posed p = posed(pair);
    const double boxes = boxLowerBound(orientedGap(p.a.box, p.pose_a, p.b.box, p.pose_b), p.pad);
    if (!coarse || boxes >= beat) return boxes;
    return std::max(boxes, pairLowerBound(p.a.geometry, p.pose_a, p.b.geometry, p.pose_b) - p.pad);
  };
  return closestPair(scratch.boxes, obstacle_boxes_, self_pairs_, padding, exact, scratch.queue, stop_at,
                     ignore_above, lower);
}

DistanceResult PartBackend::doDistance(const std::vector<Eigen::Isometry3d>& link_poses,
                                       QueryContext& context) const {
  return query(link_poses, context, -std::numeric_limits<double>::infinity(),
               std::numeric_limits<double>::infinity());
}

DistanceResult PartBackend::doDistanceBelow(const std::vector<Eigen::Isometry3d>& link_poses,
                                            QueryContext& context, double enough) const {
  // A bound at or below contact would skip pairs by their coarse depths, which EPA gives only
  // to its tolerance: the full query then.
  if (!(enough > 0.0)) return doDistance(link_poses, context);
  return query(link_poses, context, -std::numeric_limits<double>::infinity(), enough);
}

bool PartBackend::pairCollides(int geometry_a, const Eigen::Isometry3d& pose_a, int geometry_b,
                               const Eigen::Isometry3d& pose_b) const {
  return pairDistance(geometry_a, pose_a, geometry_b, pose_b).distance <= 0.0;
}

bool PartBackend::doInCollision(const std::vector<Eigen::Isometry3d>& link_poses,
                                QueryContext& context) const {
  if (options().padding > 0.0) return query(link_poses, context, 0.0, 0.0).distance <= 0.0;
  // Unpadded: a boolean test on the pairs whose boxes overlap, and that a backend's cheaper
  // lower bound, where it has one, does not already keep apart.
  const Scratch& scratch = poseRobotParts(link_poses, context);
  const std::vector<Eigen::Isometry3d>& poses = scratch.poses;
  const std::vector<Aabb>& boxes = scratch.boxes;
  const bool bounded = hasPairLowerBounds();
  auto collides = [&](const Aabb& box_a, const Placed& a, const Eigen::Isometry3d& pose_a, const Aabb& box_b,
                      const Placed& b, const Eigen::Isometry3d& pose_b) {
    if (gap(box_a, box_b) > 0.0 || orientedGap(a.box, pose_a, b.box, pose_b) > 0.0) return false;
    if (bounded && pairLowerBound(a.geometry, pose_a, b.geometry, pose_b) > 0.0) return false;
    return pairCollides(a.geometry, pose_a, b.geometry, pose_b);
  };
  for (std::size_t a = 0; a < robot_parts_.size(); ++a) {
    for (std::size_t o = 0; o < obstacle_parts_.size(); ++o) {
      if (collides(boxes[a], robot_parts_[a], poses[a], obstacle_boxes_[o], obstacle_parts_[o],
                   obstacle_parts_[o].pose))
        return true;
    }
  }
  for (const auto& [a, b] : self_pairs_) {
    const auto i = std::size_t(a), k = std::size_t(b);
    if (collides(boxes[i], robot_parts_[i], poses[i], boxes[k], robot_parts_[k], poses[k])) return true;
  }
  return false;
}

}  // namespace varplan
