#include "varplan/backend_comparison.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <tuple>

namespace varplan {
namespace {

double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  std::nth_element(values.begin(), values.begin() + long(values.size() / 2), values.end());
  return values[values.size() / 2];
}

bool samePair(const DistanceResult& x, const DistanceResult& y) {
  auto key = [](const BodyRef& r) { return std::tuple(int(r.kind), r.index, r.body); };
  return key(x.body_a) == key(y.body_a) && key(x.body_b) == key(y.body_b);
}

/** The path's configurations, then uniform random ones inside the limits ([-pi, pi] where open). */
std::vector<std::pair<std::string, Configuration>> sampleConfigurations(const RobotModel& robot,
                                                                        const Path& path, int random_samples,
                                                                        std::uint64_t rng_seed) {
  std::vector<std::pair<std::string, Configuration>> configurations;
  for (const Configuration& q : path) configurations.emplace_back("path", q);
  std::mt19937_64 rng(rng_seed);
  for (int s = 0; s < random_samples; ++s) {
    Configuration q(robot.dof());
    for (int j = 0; j < robot.dof(); ++j) {
      const JointLimit limit = robot.jointLimit(j);
      const double lo = std::isfinite(limit.lower) ? limit.lower : -std::numbers::pi;
      const double hi = std::isfinite(limit.upper) ? limit.upper : std::numbers::pi;
      q[j] = std::uniform_real_distribution<double>(lo, hi)(rng);
    }
    configurations.emplace_back("random", q);
  }
  return configurations;
}

/** What each backend approximates of the bodies any backend named as closest. */
std::string approximations(const std::vector<const CollisionBackend*>& backends,
                           const ComparedSample& sample) {
  std::string out;
  for (const CollisionBackend* backend : backends) {
    for (const DistanceResult& r : sample.results) {
      for (const BodyRef* ref : {&r.body_a, &r.body_b}) {
        const Shape* shape = backend->shapeOf(*ref);
        if (shape == nullptr) continue;
        const std::string why = backend->approximationOf(*ref, *shape);
        if (!why.empty() && out.find(why) == std::string::npos) {
          out += (out.empty() ? "" : "; ") + backend->name() + ": " + why;
        }
      }
    }
  }
  return out;
}

/** Spreads and gradient differences, kept apart for exact and approximating samples. */
void account(const ComparedSample& sample, BackendComparison& out) {
  if (!sample.approximation.empty()) {
    ++out.approximate_samples;
    out.max_approximate_spread = std::max(out.max_approximate_spread, sample.spread);
    return;
  }
  ++out.exact_samples;
  out.max_exact_spread = std::max(out.max_exact_spread, sample.spread);
  for (std::size_t i = 0; i < sample.results.size(); ++i) {
    for (std::size_t j = i + 1; j < sample.results.size(); ++j) {
      const DistanceResult& x = sample.results[i];
      const DistanceResult& y = sample.results[j];
      if (!samePair(x, y) || x.distance <= 0.0 || y.distance <= 0.0) continue;
      const double scale = std::max({x.gradient.norm(), y.gradient.norm(), 1e-12});
      out.max_gradient_difference =
          std::max(out.max_gradient_difference, (x.gradient - y.gradient).norm() / scale);
    }
  }
}

}  // namespace

BackendComparison compareBackends(const std::vector<const CollisionBackend*>& backends, const Path& path,
                                  int random_samples, std::uint64_t rng_seed) {
  if (backends.empty()) throw std::invalid_argument("compareBackends: no backend");
  BackendComparison out;
  for (const CollisionBackend* b : backends) out.backends.push_back(b->name());
  std::vector<std::vector<double>> distance_us(backends.size()), collision_us(backends.size());
  using Clock = std::chrono::steady_clock;
  for (const auto& [origin, q] :
       sampleConfigurations(backends.front()->robot(), path, random_samples, rng_seed)) {
    ComparedSample sample{origin, q, {}, 0.0, ""};
    for (std::size_t k = 0; k < backends.size(); ++k) {
      const auto t0 = Clock::now();
      sample.results.push_back(backends[k]->distance(q, true));
      const auto t1 = Clock::now();
      (void)backends[k]->inCollision(q);
      const auto t2 = Clock::now();
      distance_us[k].push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
      collision_us[k].push_back(std::chrono::duration<double, std::micro>(t2 - t1).count());
    }
    double lo = INFINITY, hi = -INFINITY;
    for (const DistanceResult& r : sample.results)
      lo = std::min(lo, r.distance), hi = std::max(hi, r.distance);
    sample.spread = hi - lo;
    sample.approximation = approximations(backends, sample);
    account(sample, out);
    out.samples.push_back(std::move(sample));
  }
  for (std::size_t k = 0; k < backends.size(); ++k) {
    out.timing.push_back({median(distance_us[k]), median(collision_us[k])});
  }
  return out;
}

}  // namespace varplan
