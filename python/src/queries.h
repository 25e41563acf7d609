#pragma once
// The module's queries besides planning, each answering with a JSON document (text) that
// varplan/__init__.py turns into Python objects.
#include <string>
#include <vector>

#include "problem_source.h"

namespace varplan::python {

/** \brief The result document of one plan, exactly as `varplan plan` writes it. */
std::string planJson(const ProblemSource& source, bool trajectory);
/** \brief `varplan check`: the problem's plugins, sizes and both ends' clearance. */
std::string checkJson(const ProblemSource& source);
/** \brief The least distance at one configuration (problem units), its bodies and gradient. */
std::string distanceJson(const ProblemSource& source, const std::vector<double>& q);
/** \brief `varplan check --path`: a path (problem units) certified and densely sampled. */
std::string auditJson(const ProblemSource& source, const std::vector<std::vector<double>>& path);
/** \brief `varplan view`: the viewer page of a result document (text) written to `output`. */
void writeView(const ProblemSource& source, const std::string& result, const std::string& output);
/** \brief Every registered plugin: kind, name, library, description, parameters. */
std::string pluginsJson();

}  // namespace varplan::python
