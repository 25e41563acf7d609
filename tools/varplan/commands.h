#pragma once
// The varplan command line: plan, check, plugins.
#include <ostream>

namespace varplan::cli {

/** \brief Runs the command line; returns the contract's exit code. */
int run(int argc, char** argv, std::ostream& out, std::ostream& err);

}  // namespace varplan::cli
