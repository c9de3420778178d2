// The program's version (the CMake project version), recorded in results.
#pragma once

namespace bladesail {

/// E.g. "0.1.0".
const char* program_version();

}  // namespace bladesail
