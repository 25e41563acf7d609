#pragma once
// A plan and its result document, as `varplan plan` writes it: one run, or a multi-start's
// best run with its alternatives. Shared by the CLI and the Python module, so that both
// give the same JSON.
#include <nlohmann/json.hpp>

#include "varplan/pipeline/planner.h"

namespace varplan::cli {

struct PlannedDocument {
  PlanResult result;  ///< the returned run's (a multi-start's best)
  nlohmann::json document;
};

/** \brief Plans `problem` (a multi-start when it asks for several seeds) and builds the result
 *  document; `max_step` > 0 densifies the returned paths (InputError past a million points).
 *  `scene`, when given, is reused by a single run (Python's Planner). */
PlannedDocument planDocument(const Problem& problem, const PluginRegistry& registry,
                             const PlanOptions& options, double max_step = 0.0, const Scene* scene = nullptr);

}  // namespace varplan::cli
