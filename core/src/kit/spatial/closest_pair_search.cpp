#include "varplan/kit/spatial/closest_pair_search.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

namespace varplan {

RobotPartIndex::RobotPartIndex(const RobotModel& robot, const std::function<int(const BodyRef&)>& pieces) {
  std::vector<std::vector<int>> parts_of_link(static_cast<std::size_t>(robot.linkCount()));
  for (int link = 0; link < robot.linkCount(); ++link) {
    const int count = static_cast<int>(robot.linkBodies(link).size());
    for (int b = 0; b < count; ++b) {
      const BodyRef ref{BodyRef::Kind::RobotLink, link, b};
      const int n = pieces ? pieces(ref) : 1;
      for (int k = 0; k < n; ++k) {
        parts_of_link[static_cast<std::size_t>(link)].push_back(static_cast<int>(parts.size()));
        parts.push_back({ref, k});
      }
    }
  }
  for (const auto& [la, lb] : robot.selfCollisionPairs()) {
    for (int a : parts_of_link[static_cast<std::size_t>(la)]) {
      for (int b : parts_of_link[static_cast<std::size_t>(lb)]) self_pairs.emplace_back(a, b);
    }
  }
}

namespace {

using Bounded = PairQueue::Entry;

/** The search's order: by bound, ties by pair, so that it is total. */
bool later(const Bounded& x, const Bounded& y) {
  return x.lower > y.lower || (x.lower == y.lower && std::tie(x.pair.self, x.pair.a, x.pair.b) >
                                                         std::tie(y.pair.self, y.pair.a, y.pair.b));
}

/** Where the queue splits: twice the last search's least distance (the next lies near it). */
double splitFor(double last_best) {
  if (!std::isfinite(last_best)) return std::numeric_limits<double>::infinity();
  return last_best > 0.0 ? 2.0 * last_best : 0.0;
}

/** Every pair's box bound not above ignore_above, those below `split` in entries. */
void boundPairs(const std::vector<Aabb>& robot_boxes, const std::vector<Aabb>& obstacle_boxes,
                const std::vector<std::pair<int, int>>& self_pairs, double padding, double ignore_above,
                double split, PairQueue& queue) {
  queue.entries.clear();
  queue.deferred.clear();
  auto keep = [&](double lower, CandidatePair pair) {
    if (lower <= ignore_above) (lower < split ? queue.entries : queue.deferred).push_back({lower, pair});
  };
  for (std::size_t a = 0; a < robot_boxes.size(); ++a) {
    for (std::size_t o = 0; o < obstacle_boxes.size(); ++o)
      keep(boxLowerBound(gap(robot_boxes[a], obstacle_boxes[o]), padding), {int(a), int(o), false});
  }
  for (const auto& [a, b] : self_pairs)
    keep(boxLowerBound(gap(robot_boxes[std::size_t(a)], robot_boxes[std::size_t(b)]), 2.0 * padding),
         {a, b, true});
}

}  // namespace

DistanceResult closestPair(const std::vector<Aabb>& robot_boxes, const std::vector<Aabb>& obstacle_boxes,
                           const std::vector<std::pair<int, int>>& self_pairs, double padding,
                           const std::function<DistanceResult(const CandidatePair&, double best)>& exact,
                           PairQueue& queue, double stop_at, double ignore_above,
                           const std::function<double(const CandidatePair&, double beat)>& refine) {
  double split = splitFor(queue.last_best);
  boundPairs(robot_boxes, obstacle_boxes, self_pairs, padding, ignore_above, split, queue);
  std::vector<Bounded>& candidates = queue.entries;
  // A heap, not a sort: the search usually stops after a few pairs.
  std::make_heap(candidates.begin(), candidates.end(), later);
  DistanceResult best;
  best.distance = std::numeric_limits<double>::infinity();
  auto end = candidates.end();  // the heap is [begin, end)
  while (true) {
    if (end == candidates.begin()) {  // every pair below the split visited: the rest now
      if (queue.deferred.empty()) break;
      candidates.swap(queue.deferred);
      queue.deferred.clear();
      split = std::numeric_limits<double>::infinity();
      std::make_heap(candidates.begin(), candidates.end(), later);
      end = candidates.end();
    }
    std::pop_heap(candidates.begin(), end, later);
    Bounded& candidate = *(end - 1);
    if (candidate.lower >= best.distance || candidate.lower > ignore_above) break;
    // Nothing above ignore_above matters: it bounds a pair's query as the best so far does.
    const double beat =
        std::min(best.distance, std::nextafter(ignore_above, std::numeric_limits<double>::infinity()));
    if (refine && !candidate.refined) {
      candidate.lower = std::max(candidate.lower, refine(candidate.pair, beat));
      candidate.refined = true;
      if (candidate.lower < split) {
        std::push_heap(candidates.begin(), end, later);
      } else {  // now behind every pair below the split
        queue.deferred.push_back(candidate);
        --end;
      }
      continue;
    }
    --end;
    DistanceResult result = exact(candidate.pair, beat);
    if (result.distance < best.distance) best = std::move(result);
    if (best.distance <= stop_at) break;
  }
  queue.last_best = best.distance;
  return best;
}

}  // namespace varplan
