#include "mesh_refinement.h"

#include <algorithm>
#include <map>
#include <queue>
#include <utility>
#include <vector>

namespace varplan::detail {
namespace {

/** Of the clearance: closer than this a segment is refined. Up to the clearance the path's
 *  points see the obstacle themselves; refining there cost 1.5x the relaxation's time on
 *  the staged Panda problems for no gain in clearance (docs/defaults.md). */
constexpr double kNearShare = 0.5;
/** Of the distance at the segment's midpoint, where the box scheme samples the forces: a
 *  segment whose least distance is not below it is seen by the forces already (a path
 *  along a narrow passage). Refining every segment below kNearShare put the cap's 50 % more
 *  points on most planar problems of the tune half for the same lengths and least
 *  distances at 1.4 times the relaxation's time. */
constexpr double kDipShare = 0.5;

/** One segment of the path being refined, keyed by the parameter of its first end. */
struct Piece {
  Configuration a, b;
  double ua, ub, da, db;
  double dm = 0.0;  // at the midpoint: set by Refiner::add
};

class Refiner {
 public:
  Refiner(const PathChecker& checker, double clearance)
      : checker_(checker), sweep_(checker.robot().sweepBounds()), clearance_(clearance) {}

  /** Keeps the piece; queues it, worst first, if a body point may move farther than the
   *  clearance along it and it dips: its continuous least distance below kNearShare of the
   *  clearance and below kDipShare of the distance at its midpoint. */
  void add(Piece piece) {
    if (sweep_.dot((piece.b - piece.a).cwiseAbs()) <= clearance_) {
      pieces_.emplace(piece.ua, piece);
      return;
    }
    piece.dm = checker_.distance(0.5 * (piece.a + piece.b));
    pieces_.emplace(piece.ua, piece);
    const double threshold = std::min(kNearShare * clearance_, kDipShare * piece.dm);
    if (!(threshold > 0.0)) return;
    const double least =
        checker_.segmentDistance(piece.a, piece.da, piece.b, piece.db, threshold).upper_bound;
    if (least < threshold) queue_.emplace(-least, piece.ua);
  }

  /** Splits the worst queued piece at its midpoint; false when none is queued. */
  bool splitWorst() {
    if (queue_.empty()) return false;
    const Piece piece = pieces_.at(queue_.top().second);
    queue_.pop();
    pieces_.erase(piece.ua);
    const Configuration middle = 0.5 * (piece.a + piece.b);
    const double um = 0.5 * (piece.ua + piece.ub);
    add({piece.a, middle, piece.ua, um, piece.da, piece.dm});
    add({middle, piece.b, um, piece.ub, piece.dm, piece.db});
    return true;
  }

  MeshedPath path() const {
    MeshedPath path;
    std::vector<double> mesh;
    for (const auto& [u, piece] : pieces_) {
      path.points.push_back(piece.a);
      mesh.push_back(u);
    }
    path.points.push_back(pieces_.rbegin()->second.b);
    mesh.push_back(pieces_.rbegin()->second.ub);
    path.mesh = Eigen::Map<const Eigen::VectorXd>(mesh.data(), static_cast<Eigen::Index>(mesh.size()));
    return path;
  }

 private:
  const PathChecker& checker_;
  Eigen::VectorXd sweep_;
  double clearance_;
  std::map<double, Piece> pieces_;
  std::priority_queue<std::pair<double, double>> queue_;  // (-least distance, ua)
};

}  // namespace

MeshedPath refineNearObstacles(const PathChecker& checker, const MeshedPath& path, double clearance,
                               std::size_t most_points, double certified_least) {
  if (!(clearance > 0.0) || path.points.size() < 2 || path.points.size() >= most_points) return path;
  if (certified_least >= kNearShare * clearance) return path;  // no segment can qualify
  Refiner refiner(checker, clearance);
  std::vector<double> distance(path.points.size());
  for (std::size_t k = 0; k < path.points.size(); ++k) distance[k] = checker.distance(path.points[k]);
  for (std::size_t k = 0; k + 1 < path.points.size(); ++k) {
    const auto i = static_cast<Eigen::Index>(k);
    refiner.add(
        {path.points[k], path.points[k + 1], path.mesh[i], path.mesh[i + 1], distance[k], distance[k + 1]});
  }
  for (std::size_t size = path.points.size(); size < most_points && refiner.splitWorst(); ++size) {
  }
  return refiner.path();
}

}  // namespace varplan::detail
