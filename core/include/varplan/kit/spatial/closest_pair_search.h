#pragma once
/** \file
 * \brief The pair loop of 3D backends: bounding-box lower bounds first, exact queries
 *  in order of those bounds, stopping as soon as no remaining pair can be closer.
 */
#include <functional>
#include <limits>
#include <tuple>
#include <utility>
#include <vector>

#include "varplan/kit/spatial/bounding_box.h"
#include "varplan/plugin/collision_backend.h"

namespace varplan {

/** \brief The robot's collision bodies split into the pieces a backend queries
 *  (a concave polygon into convex prisms, say), flattened, with the piece pairs that
 *  selfCollisionPairs() asks for. */
struct RobotPartIndex {
  struct Part {
    BodyRef body;  ///< kind RobotLink: index = link, body = within the link
    int piece;     ///< within the body
  };
  std::vector<Part> parts;
  std::vector<std::pair<int, int>> self_pairs;  ///< indices into parts
  /** \param pieces how many pieces a body has (nullptr: one each). */
  explicit RobotPartIndex(const RobotModel& robot,
                          const std::function<int(const BodyRef&)>& pieces = nullptr);
};

/** \brief One candidate: robot part `a` against obstacle part `b` (self false) or robot part `b`. */
struct CandidatePair {
  int a;
  int b;
  bool self;
};

/** \brief The pair search's queue, kept by the caller (in a QueryContext) between searches.
 *
 * Pairs whose bound is below `split` are heaped first; the rest wait in `deferred` and are
 * heaped only if the search gets that far, which it rarely does: a search stops near the
 * least distance, and the last search's least distance (`last_best`, a hint: queries come
 * at nearby configurations) sets the split. Every pair below the split precedes every pair
 * above it, so pairs are visited in the same order as from one heap of all. */
struct PairQueue {
  struct Entry {
    double lower;  ///< a lower bound of the pair's padded distance
    CandidatePair pair;
    bool refined = false;  ///< lower is refine()'s bound already
  };
  std::vector<Entry> entries;
  std::vector<Entry> deferred;
  double last_best = std::numeric_limits<double>::infinity();
};

/** \brief A lower bound of a pair's padded signed distance from the gap of boxes around its
 *  parts (gap(), orientedGap()): none (-inf) when the boxes meet, since the parts in them may
 *  then overlap by as much as the boxes allow. */
inline double boxLowerBound(double box_gap, double padding) {
  return box_gap > 0.0 ? box_gap - padding : -std::numeric_limits<double>::infinity();
}

/** \brief Least distance over robot-obstacle and self pairs.
 *
 * `exact(pair, best)` returns the padded signed distance of one pair with its witnesses, or any
 * distance >= best (the least found so far) when the pair cannot beat it.
 * Pairs are visited in increasing order of their box gap (less the padding; pairs whose boxes
 * overlap first, since they may overlap by any depth, so a penetration is the deepest); the search
 * stops when the next gap is no smaller than the best distance, or when the best is at
 * or below stop_at; pairs whose gap (or refined bound) exceeds ignore_above are never visited,
 * and exact() is asked only for what beats it too, so a least distance above ignore_above comes
 * back as some value above it. The result has distance +inf when no pair was visited.
 *
 * `refine(pair, beat)`, when given, is a cheaper lower bound of the padded distance than exact()
 * (of oriented boxes or coarser geometry, say), where only a bound below `beat` (what the pair
 * would have to beat to matter) needs to be sharp: a pair that reaches the front of the queue is
 * first given the larger of its two bounds and queued again, and gets its exact query only if
 * it is still in front, so pairs that the finer bound rules out never get one. `queue` is
 * working memory, cleared first. */
DistanceResult closestPair(const std::vector<Aabb>& robot_boxes, const std::vector<Aabb>& obstacle_boxes,
                           const std::vector<std::pair<int, int>>& self_pairs, double padding,
                           const std::function<DistanceResult(const CandidatePair&, double best)>& exact,
                           PairQueue& queue, double stop_at = -std::numeric_limits<double>::infinity(),
                           double ignore_above = std::numeric_limits<double>::infinity(),
                           const std::function<double(const CandidatePair&, double beat)>& refine = nullptr);

}  // namespace varplan
