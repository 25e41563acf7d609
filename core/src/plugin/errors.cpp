#include "varplan/plugin/errors.h"

namespace varplan {

InputError::InputError(const std::string& where, const std::string& message)
    : std::runtime_error(where.empty() ? message : where + ": " + message),
      where_(where),
      message_(message) {}

InputError::~InputError() = default;

}  // namespace varplan
