#pragma once
/** \file
 * \brief Several collision backends asked the same questions on the same robot and world.
 */
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "varplan/plugin/collision_backend.h"

namespace varplan {

/** \brief One configuration and every backend's answer there. */
struct ComparedSample {
  std::string origin;  ///< "path" (along a given path) or "random" (uniform within limits)
  Configuration q;
  std::vector<DistanceResult> results;  ///< one per backend, with gradients
  double spread = 0.0;                  ///< largest minus smallest distance
  /** Why the answers differ where a backend models the closest bodies approximately
   *  ("bullet: convex hull of the mesh"); empty when every backend is exact there. */
  std::string approximation;
};

struct BackendTiming {
  double median_distance_us = 0.0;
  double median_in_collision_us = 0.0;
};

struct BackendComparison {
  std::vector<std::string> backends;
  std::vector<ComparedSample> samples;
  std::vector<BackendTiming> timing;  ///< per backend
  /** Largest spread over samples whose closest bodies every backend models exactly, and
   *  over those where one approximates them. */
  double max_exact_spread = 0.0;
  double max_approximate_spread = 0.0;
  int exact_samples = 0;  ///< samples in each of the two groups
  int approximate_samples = 0;
  /** Largest relative gradient difference |g_i - g_j| / max(|g_i|, |g_j|) over samples where
   *  all backends name the same closest pair and are exact (a pair switch changes the gradient). */
  double max_gradient_difference = 0.0;
};

/** \brief Asks every backend for the distance (with gradient) at each configuration of
 *  `path` and at `random_samples` uniform configurations (seeded), and times the queries. */
BackendComparison compareBackends(const std::vector<const CollisionBackend*>& backends, const Path& path,
                                  int random_samples, std::uint64_t rng_seed);

}  // namespace varplan
