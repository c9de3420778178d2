// The `bladesail` command line. run() is main() without the process: tests
// call it with their own streams. Exit codes: 0 success, 1 failed
// computation or failed write, 2 bad input (DESIGN.md). No exception leaves
// run(): each becomes one message on `err` and exit code 1 or 2.
#pragma once

#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

namespace bladesail::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailed = 1;
inline constexpr int kExitBadInput = 2;

int run(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

/// Runs `body` and returns its exit code; an exception it throws becomes one
/// message on `err` and exit code 2 (InputError, a JSON value the program
/// could not use) or 1 (everything else, including out of memory and
/// unknown exceptions).
int run_guarded(const std::function<int()>& body, std::ostream& err);

}  // namespace bladesail::cli
