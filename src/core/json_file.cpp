#include "core/json_file.hpp"

#include "core/error.hpp"
#include "core/json_scan.hpp"

namespace bladesail {

namespace {
// nlohmann reports a byte offset; users want the line and column.
std::string line_and_column(const std::string& text, std::size_t byte) {
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < byte && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}
}  // namespace

nlohmann::json parse_json_text(const std::string& text, const std::string& file_label) {
  nlohmann::json value;
  try {
    value = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    std::string what = e.what();
    // Strip nlohmann's "[json.exception.parse_error.101] parse error at line 1, column 2: ".
    if (auto colon = what.find(": "); colon != std::string::npos) what = what.substr(colon + 2);
    throw InputError(
        file_label, "",
        "malformed JSON at " + line_and_column(text, e.byte == 0 ? 0 : e.byte - 1) + ": " + what);
  } catch (const nlohmann::json::out_of_range&) {
    // A number beyond the double range (406); nlohmann gives no position, the scan does.
    std::vector<InputIssue> issues = scan_json_text(text, file_label);
    if (issues.empty()) issues.push_back({file_label, "", "a number is outside the double range"});
    throw InputError(std::move(issues));
  }
  // nlohmann keeps the last of duplicate keys silently: a typo must not pass.
  if (std::vector<InputIssue> issues = scan_json_text(text, file_label); !issues.empty()) {
    throw InputError(std::move(issues));
  }
  return value;
}

JsonInput read_json_input(const std::filesystem::path& path) {
  InputFile file = read_input_file(path);
  return {parse_json_text(file.bytes, path.string()), std::move(file.source)};
}

nlohmann::json read_json_file(const std::filesystem::path& path) {
  return read_json_input(path).value;
}

}  // namespace bladesail
