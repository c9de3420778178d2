// The registry of input file kinds: which schema checks a JSON file with a
// given top-level "kind", and which data tables (CSV) a path may refer to.
// Drives `bladesail validate` and the generated part of docs/file-formats.md.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.hpp"
#include "core/schema.hpp"

namespace bladesail::cli {

struct InputKind {
  std::string name;   ///< Value of the top-level "kind" key.
  std::string title;  ///< Heading in docs/file-formats.md.
  const schema::Node& (*schema)();
};

/// Every JSON input kind, in documentation order.
const std::vector<InputKind>& input_kinds();

/// The kind named `name`, or nullptr.
const InputKind* find_kind(std::string_view name);

/// Checks one JSON input file of any kind (taken from its "kind" key),
/// including the files it refers to. Returns every issue; empty means valid.
std::vector<InputIssue> validate_file(const std::filesystem::path& file);

/// validate_file() on `text` as if it were the content of `file` (which names
/// it in messages and whose folder resolves relative paths; it need not
/// exist). `expected_kind` empty: any kind.
std::vector<InputIssue> validate_text(const std::string& text, const std::filesystem::path& file,
                                      const std::string& expected_kind = "");

/// The generated key tables of docs/file-formats.md.
std::string file_formats_markdown();

}  // namespace bladesail::cli
