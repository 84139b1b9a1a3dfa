// tvplan — the one error type for bad input and misuse.
//
// Expected planning outcomes (solved, not solved, time limit) are statuses, never
// exceptions. Bad input (a malformed scene, a bad trajectory file, an inconsistent model
// built in code) raises InputError, whose message names file, line and problem in the
// `file:line: message` form compilers use, so editors can jump to it.
#pragma once

#include <stdexcept>
#include <string>

namespace tvplan {

class InputError : public std::runtime_error {
 public:
  InputError(std::string file, int line, const std::string& message)
      : std::runtime_error(format(file, line, message)), file_(std::move(file)), line_(line), message_(message) {}
  explicit InputError(const std::string& message) : InputError("", 0, message) {}

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  /// The problem alone, without file and line.
  const std::string& message() const { return message_; }

 private:
  static std::string format(const std::string& file, int line, const std::string& message) {
    std::string s;
    if (!file.empty()) s += file + ":";
    if (line > 0) s += std::to_string(line) + ":";
    if (!s.empty()) s += " ";
    return s + message;
  }
  std::string file_;
  int line_;
  std::string message_;
};

}  // namespace tvplan
