// The one way bladesail reads an input file (JSON documents, CSV tables,
// Tecplot grids): only regular files, at most a size limit, and with the
// absolute path and content hash that results record as their provenance.
//
// Why: a path in a case file may name anything. A FIFO would block the
// program forever, a device (/dev/zero, /dev/urandom) would be read without
// end, a directory gives a confusing stream error. The file is opened with
// O_NONBLOCK and checked with fstat on the open descriptor (no race between
// the check and the read), so a FIFO is refused without ever blocking.
//
// Size limit: 256 MiB by default (kDefaultMaxInputBytes, far above any
// bundled input; the largest airwake grids are a few MiB). The environment
// variable BLADESAIL_MAX_INPUT_MB (a positive whole number of MiB) overrides
// it, for a user with a larger data set; a malformed value is an input error.
// The limit also bounds files that report no size (/proc files).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace bladesail {

/// One input file a result was computed from.
struct SourceFile {
  std::string path;  ///< Absolute and lexically normal.
  std::string hash;  ///< XXH3-128 of the bytes read, 32 hex digits (core/content_hash.hpp).
  bool operator==(const SourceFile&) const = default;
};

/// An input file's bytes and where they came from.
struct InputFile {
  std::string bytes;
  SourceFile source;
};

inline constexpr std::uint64_t kDefaultMaxInputBytes = std::uint64_t{256} << 20;
inline constexpr const char* kMaxInputEnvironmentVariable = "BLADESAIL_MAX_INPUT_MB";

/// The size limit: BLADESAIL_MAX_INPUT_MB MiB if set, else kDefaultMaxInputBytes.
/// Throws InputError naming the variable if it is not a positive whole number.
std::uint64_t input_size_limit();

/// Reads `file` if it is a regular file of at most `max_bytes` bytes. Throws
/// InputError (the path as given, and what is wrong) otherwise.
InputFile read_input_file(const std::filesystem::path& file, std::uint64_t max_bytes);
/// The same with input_size_limit().
InputFile read_input_file(const std::filesystem::path& file);

/// Appends `source` to `list` unless a source with its path is already there.
void add_source(std::vector<SourceFile>& list, const SourceFile& source);
/// add_source() for each of `more`, in order.
void add_sources(std::vector<SourceFile>& list, const std::vector<SourceFile>& more);

}  // namespace bladesail
