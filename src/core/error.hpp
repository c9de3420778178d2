// Errors that cross module boundaries.
//
// InputError: the user's input is wrong (exit code 2). It carries every issue
// found, each naming the file, the JSON pointer of the offending value (RFC 6901)
// and what was expected, so a user can fix all of them in one pass.
// ComputationError: valid input, but the computation could not be completed
// (exit code 1), e.g. a singular matrix or an eigen-solver that did not converge.
// OutputError: a result could not be written (exit code 1); the message names
// the path and the operating system's reason (core/output_file.hpp).
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace bladesail {

/// One problem in one input file.
struct InputIssue {
  std::string file;     ///< Path as the user gave it (may be empty for in-memory input).
  std::string pointer;  ///< JSON pointer, "" for the whole document.
  std::string message;  ///< What was expected and what was found.

  /// "file: /pointer: message" (parts that are empty are left out).
  std::string str() const;
};

class InputError : public std::runtime_error {
 public:
  explicit InputError(std::vector<InputIssue> issues);
  InputError(std::string file, std::string pointer, std::string message);

  const std::vector<InputIssue>& issues() const { return issues_; }

 private:
  std::vector<InputIssue> issues_;
};

class ComputationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace bladesail
