// Content hashes of input files: XXH3-128 (xxHash), written as 32 lowercase
// hexadecimal digits, most significant first (the order of xxHash's canonical
// form and of `xxh128sum`). Not a cryptographic hash: it identifies contents
// (did this input change?), it does not authenticate them.
#pragma once

#include <string>
#include <string_view>

namespace bladesail {

/// XXH3-128 of `bytes` as 32 hex digits, e.g. "99aa06d3014798d86001c324468d497f" for "".
std::string content_hash(std::string_view bytes);

}  // namespace bladesail
