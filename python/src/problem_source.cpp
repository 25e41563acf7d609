#include "problem_source.h"

namespace varplan::python {

Problem loadSource(const ProblemSource& source) {
  if (!source.file.empty()) return loadProblem(source.file, source.sets);
  return loadProblemText(source.text, source.folder, "varplan.Problem", source.sets);
}

}  // namespace varplan::python
