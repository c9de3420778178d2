// Numeric CSV tables: a header row of column names, then rows of numbers.
// Lines starting with '#' are comments (used for provenance notes); blank
// lines are skipped. Empty cells are NaN, so a column may be partly absent
// (the caller decides whether that is allowed). Errors name file and line.
#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/input_file.hpp"

namespace bladesail {

class CsvTable {
 public:
  /// Reads `path` (core/input_file.hpp: regular files within the size limit);
  /// throws InputError (file, "line N", reason) on a bad file.
  static CsvTable read(const std::filesystem::path& path);
  /// Parses `text`; `label` names the source in messages.
  static CsvTable parse(const std::string& text, const std::string& label);

  const std::vector<std::string>& columns() const { return columns_; }
  std::size_t rows() const { return rows_; }
  bool has_column(const std::string& name) const;
  /// The values of column `name`; throws InputError naming the file if absent.
  const std::vector<double>& column(const std::string& name) const;
  /// The file line (1-based) of each data row, for messages.
  const std::vector<std::size_t>& row_lines() const { return row_lines_; }
  /// Comment lines (without the leading '#'), in order.
  const std::vector<std::string>& comments() const { return comments_; }
  const std::string& label() const { return label_; }
  /// The file read (empty path for parsed text), for provenance.
  const SourceFile& source() const { return source_; }

 private:
  std::string label_;
  SourceFile source_;
  std::vector<std::string> columns_;
  std::vector<std::vector<double>> data_;  // data_[column][row]
  std::vector<std::string> comments_;
  std::vector<std::size_t> row_lines_;
  std::size_t rows_ = 0;
};

/// Where a loader gets a CSV data file by its resolved path: an empty reader
/// means CsvTable::read from the disk on every call; a study's input cache
/// (analysis/input_cache.hpp) passes one that reads each file once.
using CsvReader = std::function<std::shared_ptr<const CsvTable>(const std::filesystem::path&)>;

/// The table at `path` through `reader` (the disk if empty).
std::shared_ptr<const CsvTable> read_csv_through(const CsvReader& reader,
                                                 const std::filesystem::path& path);

}  // namespace bladesail
