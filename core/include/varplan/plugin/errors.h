#pragma once
/** \file
 * \brief Exceptions that carry where a problem lies, for the CLI's exit codes.
 */
#include <stdexcept>
#include <string>

namespace varplan {

/** \brief Bad user input (files, --set arguments, parameters): exit code 2.
 *
 * where() names the file and line ("problem.yaml:12:3") or the --set argument;
 * what() is "where: message".
 */
class InputError : public std::runtime_error {
 public:
  InputError(const std::string& where, const std::string& message);
  ~InputError() override;
  const std::string& where() const { return where_; }
  const std::string& message() const { return message_; }

 private:
  std::string where_;
  std::string message_;
};

}  // namespace varplan
