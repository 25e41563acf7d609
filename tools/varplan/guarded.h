#pragma once
// The contract's exit codes around a command: 2 for invalid input, 3 for anything else.
#include <exception>
#include <ostream>

#include "varplan/plugin/errors.h"

namespace varplan::cli {

template <typename Body>
int guarded(std::ostream& err, Body&& body) {
  try {
    return body();
  } catch (const InputError& error) {
    err << "varplan: error: " << error.what() << '\n';
    return 2;
  } catch (const std::exception& error) {
    err << "varplan: internal error: " << error.what() << '\n';
    return 3;
  }
}

}  // namespace varplan::cli
