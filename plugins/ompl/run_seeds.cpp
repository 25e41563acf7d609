#include "run_seeds.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/util/RandomNumbers.h>

namespace varplan::ompl_seed {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

class ReseededSampler final : public ob::RealVectorStateSampler {
 public:
  ReseededSampler(const ob::StateSpace* space, std::uint_fast32_t seed) : ob::RealVectorStateSampler(space) {
    rng_.setLocalSeed(seed);
  }
};

class ReseededSimplifier final : public og::PathSimplifier {
 public:
  using og::PathSimplifier::PathSimplifier;
  void reseed(std::uint_fast32_t seed) { rng_.setLocalSeed(seed); }
};

}  // namespace

std::mutex& RunSeeds::runLock() {
  static std::mutex lock;
  return lock;
}

void RunSeeds::reserve(std::size_t count) {
  for (std::size_t k = 0; k < count; ++k) {
    const ompl::RNG probe;  // takes the sequence's next seed, as the next generator made would
    seeds_.push_back(probe.getLocalSeed());
  }
}

std::uint_fast32_t RunSeeds::next() {
  if (next_ < seeds_.size()) return seeds_[next_++];
  std::uint64_t mixed = (seeds_.back() + 0x9E3779B97F4A7C15ull) * (++next_ + 0xBF58476D1CE4E5B9ull);
  mixed ^= mixed >> 31;
  const auto seed = static_cast<std::uint32_t>(mixed ^ (mixed >> 32));
  return seed == 0 ? 1u : seed;  // OMPL refuses 0
}

void reseededSamplers(ob::RealVectorStateSpace& space, std::shared_ptr<RunSeeds> seeds) {
  space.setStateSamplerAllocator([seeds](const ob::StateSpace* s) -> ob::StateSamplerPtr {
    if (!seeds->reserved()) return std::make_shared<ob::RealVectorStateSampler>(s);  // the run holds the lock
    const std::lock_guard lock(RunSeeds::runLock());
    return std::make_shared<ReseededSampler>(s, seeds->next());
  });
}

std::unique_ptr<og::PathSimplifier> reseededSimplifier(const ob::SpaceInformationPtr& si, RunSeeds& seeds) {
  if (!seeds.reserved()) return std::make_unique<og::PathSimplifier>(si);  // the run holds the lock
  const std::lock_guard lock(RunSeeds::runLock());
  auto simplifier = std::make_unique<ReseededSimplifier>(si);
  simplifier->reseed(seeds.next());
  return simplifier;
}

}  // namespace varplan::ompl_seed
