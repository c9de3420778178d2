#include "report/csv_text.hpp"

#include <algorithm>

#include "core/input_file.hpp"

namespace bladesail::report {

namespace {

/// The record starting at text[i] (i moves past its line end).
std::vector<std::string> record(const std::string& text, std::size_t& i) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        fields.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        fields.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.emplace_back();
    } else if (c == '\n') {
      ++i;
      break;
    } else if (c != '\r') {
      fields.back() += c;
    }
  }
  return fields;
}

}  // namespace

std::size_t TextTable::column(const std::string& name) const {
  return static_cast<std::size_t>(std::find(columns.begin(), columns.end(), name) -
                                  columns.begin());
}

TextTable parse_csv_text(const std::string& text) {
  TextTable t;
  std::size_t i = 0;
  while (i < text.size() && text[i] == '#') {  // comments before the header
    const std::size_t end = text.find('\n', i);
    i = end == std::string::npos ? text.size() : end + 1;
  }
  if (i < text.size()) t.columns = record(text, i);
  while (i < text.size()) {
    std::vector<std::string> r = record(text, i);
    if (r.size() == 1 && r[0].empty()) continue;  // a blank line
    r.resize(std::max(r.size(), t.columns.size()));
    t.rows.push_back(std::move(r));
  }
  return t;
}

TextTable read_csv_text(const std::filesystem::path& file) {
  return parse_csv_text(read_input_file(file).bytes);
}

}  // namespace bladesail::report
