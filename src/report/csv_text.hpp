// Reading a CSV file of ours whose cells may be text (RFC 4180: fields in
// double quotes may hold commas, new lines and "" for a quote), as
// core/csv_field() writes them; core/csv_table.hpp reads only numbers.
// Lines starting with '#' before the header are comments.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace bladesail::report {

struct TextTable {
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;
  /// The index of column `name`, or columns.size() if absent.
  std::size_t column(const std::string& name) const;
};

/// Parses `text` (the header row, then the rows).
TextTable parse_csv_text(const std::string& text);

/// Reads `file` (core/input_file.hpp; InputError if it cannot be read).
TextTable read_csv_text(const std::filesystem::path& file);

}  // namespace bladesail::report
