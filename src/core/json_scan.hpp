// What nlohmann-json does not report, found by a second pass over JSON text
// with positions: duplicate object keys (nlohmann keeps the last value
// silently, so a repeated key would quietly drop the first) and numbers
// outside the range of a double (1e400: nlohmann throws out_of_range without
// a position).
//
// The scanner walks the text once, iteratively (no recursion, any nesting
// depth), tracking line and column (1-based, columns count bytes as nlohmann's
// messages do) and the JSON pointer of each object. Keys are compared after
// decoding their escapes, so "a\u0062" and "ab" are the same key. It assumes
// text nlohmann accepts up to the first number out of range; on anything else
// it stops without an issue (syntax errors are nlohmann's to report).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/error.hpp"

namespace bladesail {

/// Every duplicate key (pointer: the object; message: the key and both
/// positions) and the first number outside the double range (pointer: the
/// value; message: its position), each with `label` as the file.
std::vector<InputIssue> scan_json_text(std::string_view text, const std::string& label);

}  // namespace bladesail
