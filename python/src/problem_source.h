#pragma once
// Where a Python call's problem comes from: a file, or YAML text built by varplan.Problem.
#include <string>
#include <vector>

#include "varplan/pipeline/problem.h"

namespace varplan::python {

struct ProblemSource {
  std::string file;               ///< a problem file, or empty
  std::string text;               ///< the problem document (varplan.Problem) when file is empty
  std::string folder;             ///< where the text's relative paths start
  std::vector<std::string> sets;  ///< `--set` overrides, "section.key=value"
};

/** \brief The problem, loaded and checked as the CLI loads it (InputError otherwise). */
Problem loadSource(const ProblemSource& source);

}  // namespace varplan::python
