#include <iostream>
#include <string>
#include <vector>

#include "cli/app.hpp"

int main(int argc, char** argv) {
  int code = bladesail::cli::kExitFailed;
  try {
    const std::vector<std::string> args(argv + 1, argv + argc);
    code = bladesail::cli::run(args, std::cout, std::cerr);
  } catch (...) {  // run() catches everything; this is for the argument copy itself
    std::cerr << "bladesail: out of memory\n";
    return bladesail::cli::kExitFailed;
  }
  // Results printed to a full disk or a closed pipe must not pass as success.
  std::cout.flush();
  if (!std::cout) {
    std::cerr << "bladesail: cannot write to standard output\n";
    return bladesail::cli::kExitFailed;
  }
  return code;
}
