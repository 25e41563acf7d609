#include "varplan/kit/spatial/closest_pair_search.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

namespace varplan {

double boxLowerBound(double box_gap, double padding) {
  return box_gap > 0.0 ? box_gap - padding : -std::numeric_limits<double>::infinity();
}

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

DistanceResult closestPair(const std::vector<Aabb>& robot_boxes, const std::vector<Aabb>& obstacle_boxes,
                           const std::vector<std::pair<int, int>>& self_pairs, double padding,
                           const std::function<DistanceResult(const CandidatePair&, double best)>& exact,
                           PairQueue& queue, double stop_at, double ignore_above,
                           const std::function<double(const CandidatePair&, double beat)>& refine) {
  using Bounded = PairQueue::Entry;
  std::vector<Bounded>& candidates = queue.entries;
  candidates.clear();
  for (std::size_t a = 0; a < robot_boxes.size(); ++a) {
    for (std::size_t o = 0; o < obstacle_boxes.size(); ++o) {
      const double lower = boxLowerBound(gap(robot_boxes[a], obstacle_boxes[o]), padding);
      if (lower <= ignore_above) candidates.push_back({lower, {int(a), int(o), false}});
    }
  }
  for (const auto& [a, b] : self_pairs) {
    const double lower =
        boxLowerBound(gap(robot_boxes[std::size_t(a)], robot_boxes[std::size_t(b)]), 2.0 * padding);
    if (lower <= ignore_above) candidates.push_back({lower, {a, b, true}});
  }
  // A heap, not a sort: the search usually stops after a few pairs. The order is total (ties
  // by pair), so pairs are visited exactly as a sort would order them.
  auto later = [](const Bounded& x, const Bounded& y) {
    return x.lower > y.lower || (x.lower == y.lower && std::tie(x.pair.self, x.pair.a, x.pair.b) >
                                                           std::tie(y.pair.self, y.pair.a, y.pair.b));
  };
  std::make_heap(candidates.begin(), candidates.end(), later);
  DistanceResult best;
  best.distance = std::numeric_limits<double>::infinity();
  auto end = candidates.end();  // the heap is [begin, end)
  while (end != candidates.begin()) {
    std::pop_heap(candidates.begin(), end, later);
    Bounded& candidate = *(end - 1);
    if (candidate.lower >= best.distance || candidate.lower > ignore_above) break;
    // Nothing above ignore_above matters: it bounds a pair's query as the best so far does.
    const double beat =
        std::min(best.distance, std::nextafter(ignore_above, std::numeric_limits<double>::infinity()));
    if (refine && !candidate.refined) {
      candidate.lower = std::max(candidate.lower, refine(candidate.pair, beat));
      candidate.refined = true;
      std::push_heap(candidates.begin(), end, later);
      continue;
    }
    --end;
    DistanceResult result = exact(candidate.pair, beat);
    if (result.distance < best.distance) best = std::move(result);
    if (best.distance <= stop_at) break;
  }
  return best;
}

}  // namespace varplan
