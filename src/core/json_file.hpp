// Reading JSON input files with errors a user can act on: a file that is not
// a regular file or is too large (core/input_file.hpp), a syntax error, a
// number outside the double range and a duplicate key are each reported as
// an InputError naming the file and the line and column.
#pragma once

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "core/input_file.hpp"

namespace bladesail {

/// A parsed JSON input file and where it came from (for provenance).
struct JsonInput {
  nlohmann::json value;
  SourceFile source;
};

/// Reads and parses the file at `path`. Throws InputError if it cannot be read or parsed.
JsonInput read_json_input(const std::filesystem::path& path);

/// read_json_input() without the source.
nlohmann::json read_json_file(const std::filesystem::path& path);

/// Parses `text` as if it were the content of `file_label` (used in messages).
nlohmann::json parse_json_text(const std::string& text, const std::string& file_label);

}  // namespace bladesail
