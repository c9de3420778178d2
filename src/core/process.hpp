// Running an external program (gnuplot) without a shell: posix_spawn with an
// explicit argument vector and working directory, standard input from
// /dev/null, standard output and error to files. No string is interpreted by
// a shell, so names and paths taken from input files cannot run commands.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace bladesail {

struct ProcessSpec {
  std::string program;                 ///< Looked up in PATH when it holds no '/'.
  std::vector<std::string> arguments;  ///< Without the program name.
  std::filesystem::path working_dir;   ///< Empty: the current folder.
  /// Where the program's output goes (truncated); empty: /dev/null. Relative
  /// paths are relative to working_dir.
  std::filesystem::path stdout_file, stderr_file;
};

struct ProcessResult {
  enum class Outcome { kExited, kSignalled, kNotFound, kNotStarted };
  Outcome outcome = Outcome::kNotStarted;
  int exit_code = -1;  ///< kExited: the program's exit status.
  int signal = 0;      ///< kSignalled: the signal that ended it.
  std::string error;   ///< kNotFound, kNotStarted: why.

  bool succeeded() const { return outcome == Outcome::kExited && exit_code == 0; }
  /// "exited with status 2", "killed by signal 9", "not found: ...".
  std::string describe() const;
};

/// Runs the program to completion. Never throws for a failure of the
/// program or of starting it: the result says what happened.
ProcessResult run_process(const ProcessSpec& spec);

}  // namespace bladesail
