#pragma once
/** \file
 * \brief The path-shortener interface: a certified path in, a shorter certified path out.
 *
 * The stage between the seed planner and the variational relaxation: it removes a seed's
 * detours and loops (shortcutting in the manner of OMPL's PathSimplifier), which the local
 * relaxation cannot, while keeping the clearance it is asked to keep.
 */
#include <cstdint>
#include <string>

#include "varplan/plugin/parameters.h"
#include "varplan/plugin/path_checker.h"
#include "varplan/plugin/termination.h"

namespace varplan {

/** \brief Everything a shortener is given. References must outlive shorten(). */
struct ShortenerRequest {
  const PathChecker& checker;
  Path path;                ///< certified free, from start to goal exactly (internal units)
  ParameterSet parameters;  ///< the plugin's own section, validated against its specs
  std::uint64_t rng_seed = 1;
  Termination termination;  ///< a deadline and a cancel hook
  /** What a new segment should keep: min(this, the least distance of the part of the path it
   *  replaces), so that shortening brings the path no closer to obstacles than that. A plugin
   *  may prove a share of it (`shortcut`: every sample keeps it, 90 % of it certified; docs/
   *  shortener.md). 0: free is enough. */
  double clearance = 0.0;
};

struct ShortenerResult {
  Path path;              ///< from start to goal exactly, certified free
  std::size_t tried = 0;  ///< shortcuts tried
  std::size_t accepted = 0;
  std::string message;
};

/** \brief Shortens a certified path. shorten() is the public entry: it hands doShorten() the
 *  request and returns the input unchanged (with a message) if what comes back does not keep
 *  the exact ends, is not certified free, or is not shorter. */
class PathShortener {
 public:
  virtual ~PathShortener();
  ShortenerResult shorten(const ShortenerRequest& request);

 protected:
  virtual ShortenerResult doShorten(const ShortenerRequest& request) = 0;
};

}  // namespace varplan
