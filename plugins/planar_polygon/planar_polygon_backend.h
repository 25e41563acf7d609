#pragma once
/** \file
 * \brief Exact planar distances between link rectangles, polygons and the workspace bounds.
 */
#include <optional>
#include <vector>

#include "convex_distance.h"
#include "varplan/kit/broad_phase/self_pair_tree.h"
#include "varplan/plugin/collision_backend.h"

namespace varplan::planar_polygon {

/** \brief The planar_polygon backend.
 *
 * Every body (robot or obstacle, convex or not) is split once into convex pieces
 * (Hertel-Mehlhorn); the distance to a body is the least over its pieces, which is
 * exact when separated. Overlap depth is exact for convex bodies; for a concave
 * obstacle it is the deepest penetration of any one convex piece, a lower bound on
 * the true depth. Pairs are culled with bounding boxes before any exact test; the
 * self-collision pairs through a tree of the links' boxes (SelfPairTree), nearest first.
 */
class PlanarPolygonBackend final : public CollisionBackend {
 public:
  PlanarPolygonBackend(const RobotModel& robot, const World& world, const CollisionOptions& options);
  std::string name() const override { return "planar_polygon"; }

 protected:
  DistanceResult doDistance(const std::vector<Eigen::Isometry3d>& link_poses,
                            QueryContext& context) const override;
  DistanceResult doDistanceBelow(const std::vector<Eigen::Isometry3d>& link_poses, QueryContext& context,
                                 double enough) const override;
  bool doInCollision(const std::vector<Eigen::Isometry3d>& link_poses, QueryContext& context) const override;

 private:
  struct Piece {
    BodyRef owner;
    std::vector<Point> vertices;  ///< link frame (robot) or world frame (obstacles)
  };
  struct PosedPiece {
    std::size_t first;  ///< into the flat vertex buffer
    std::size_t count;
    int robot_piece;  ///< also its bounding box's index in Scratch::tree
  };
  struct Scratch;

  void pose(const std::vector<Eigen::Isometry3d>& link_poses, Scratch& scratch) const;
  /** Least distance; stops as soon as a pair is at or below `stop_at`, and skips pairs
   *  whose bounding boxes are at least `ignore_above` apart. */
  DistanceResult query(const std::vector<Eigen::Isometry3d>& link_poses, QueryContext& context,
                       double stop_at, double ignore_above) const;

  std::vector<Piece> robot_pieces_;
  std::vector<Piece> obstacle_pieces_;
  std::vector<std::pair<Point, Point>> obstacle_boxes_;
  std::vector<std::vector<int>> pieces_of_link_;
  std::optional<SelfPairTree<2>> self_pairs_;  ///< over robot_pieces_, the pairs selfCollisionPairs() asks
};

}  // namespace varplan::planar_polygon
