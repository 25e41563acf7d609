#pragma once
/** \file
 * \brief Per-run seeds for OMPL's generators, so that runs on several threads search side by
 *  side and each still draws exactly the numbers it draws alone.
 */
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathSimplifier.h>

#include <cstdint>
#include <memory>
#include <mutex>
#include <vector>

namespace varplan::ompl_seed {

/** \brief OMPL seeds every generator it makes (RNG) from one process-wide sequence, which
 *  RNG::setSeed restarts. A run restarts it from its rng_seed under runLock() and makes its
 *  setup there; before it lets go of the lock it reserves the sequence's next seeds, and every
 *  generator it makes later (still under the lock, since making one draws from the sequence) is
 *  reseeded with the next reserved seed, in the order it would have drawn them holding the lock
 *  throughout. Its draws are then those of a run that held the lock to the end. */
class RunSeeds {
 public:
  /** \brief The process-wide lock over OMPL's sequence. */
  static std::mutex& runLock();

  /** \brief Under runLock(): takes the sequence's next `count` seeds for this run. */
  void reserve(std::size_t count);

  /** \brief Whether reserve() was called: generators made from then on are reseeded. */
  bool reserved() const { return !seeds_.empty(); }

  /** \brief Under runLock(): the next reserved seed (generators made past the reserve get
   *  seeds derived from the last one, as deterministic but not as the locked run's). */
  std::uint_fast32_t next();

 private:
  std::vector<std::uint_fast32_t> seeds_;
  std::size_t next_ = 0;
};

/** \brief Makes `space` build its uniform samplers through `seeds`: made as OMPL makes them
 *  while the run holds the lock, under the lock and reseeded once seeds are reserved. */
void reseededSamplers(ompl::base::RealVectorStateSpace& space, std::shared_ptr<RunSeeds> seeds);

/** \brief OMPL's PathSimplifier made for a run: as OMPL makes it while the run holds the lock,
 *  under the lock and reseeded once seeds are reserved. */
std::unique_ptr<ompl::geometric::PathSimplifier> reseededSimplifier(const ompl::base::SpaceInformationPtr& si,
                                                                    RunSeeds& seeds);

}  // namespace varplan::ompl_seed
