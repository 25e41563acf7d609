#pragma once
// The contract's result JSON of `varplan plan`.
#include <nlohmann/json.hpp>

#include "varplan/pipeline/multi_start.h"
#include "varplan/pipeline/planner.h"

namespace varplan::cli {

/** \brief A path as a JSON list of configurations. */
nlohmann::json pathJson(const Path& path);

/** \brief A JSON list of configurations as a path, values as written (InputError naming
 *  `where` unless every point is a list of numbers). */
Path pathFromJson(const nlohmann::json& points, const std::string& where);

/** \brief The result document for a finished plan. */
nlohmann::json resultJson(const Problem& problem, const PlanResult& result);

/** \brief The result document of a multi-start: the best run's, plus `alternatives` (the
 *  best path of every other topology) and `multi_start` (every run, in seed order). */
nlohmann::json multiStartJson(const Problem& problem, const MultiStartResult& result);

/** \brief A result document read from a file (InputError naming `option` and the file). */
nlohmann::json readResultDocument(const std::string& file, const std::string& option);

/** \brief The document for a run that failed before or outside planning. */
nlohmann::json failureJson(const std::string& problem_file, PlanStatus status, const std::string& error);

}  // namespace varplan::cli
