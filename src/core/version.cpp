#include "core/version.hpp"

#ifndef BLADESAIL_VERSION
#error "BLADESAIL_VERSION is set by src/CMakeLists.txt from the project version"
#endif

namespace bladesail {

const char* program_version() { return BLADESAIL_VERSION; }

}  // namespace bladesail
