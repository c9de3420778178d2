#include "core/csv_table.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <sstream>

#include "core/error.hpp"
#include "core/input_file.hpp"

namespace bladesail {

namespace {
std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) cells.push_back(trim(cell));
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}
}  // namespace

CsvTable CsvTable::parse(const std::string& text, const std::string& label) {
  CsvTable t;
  t.label_ = label;
  std::istringstream in(text);
  std::string line;
  std::size_t line_number = 0;
  auto fail = [&](const std::string& why) {
    throw InputError(label, "line " + std::to_string(line_number), why);
  };
  while (std::getline(in, line)) {
    ++line_number;
    const std::string stripped = trim(line);
    if (stripped.empty()) continue;
    if (stripped[0] == '#') {
      t.comments_.push_back(trim(stripped.substr(1)));
      continue;
    }
    const auto cells = split(stripped);
    if (t.columns_.empty()) {
      for (const auto& c : cells) {
        if (c.empty()) fail("empty column name in the header");
        if (std::find(t.columns_.begin(), t.columns_.end(), c) != t.columns_.end()) {
          fail("column \"" + c + "\" appears twice in the header");
        }
        t.columns_.push_back(c);
      }
      t.data_.resize(t.columns_.size());
      continue;
    }
    if (cells.size() != t.columns_.size()) {
      fail("expected " + std::to_string(t.columns_.size()) + " cells, got " +
           std::to_string(cells.size()));
    }
    for (std::size_t j = 0; j < cells.size(); ++j) {
      double v = std::numeric_limits<double>::quiet_NaN();
      if (!cells[j].empty()) {
        const char* first = cells[j].data();
        const char* last = first + cells[j].size();
        auto [ptr, ec] = std::from_chars(first, last, v);
        if (ec != std::errc() || ptr != last || !std::isfinite(v)) {
          fail("column \"" + t.columns_[j] + "\": expected a number, got \"" + cells[j] + "\"");
        }
      }
      t.data_[j].push_back(v);
    }
    t.row_lines_.push_back(line_number);
    ++t.rows_;
  }
  if (t.columns_.empty()) throw InputError(label, "", "no header row (expected column names)");
  if (t.rows_ == 0) throw InputError(label, "", "no data rows after the header");
  return t;
}

CsvTable CsvTable::read(const std::filesystem::path& path) {
  const InputFile file = read_input_file(path);
  CsvTable t = parse(file.bytes, path.string());
  t.source_ = file.source;
  return t;
}

bool CsvTable::has_column(const std::string& name) const {
  return std::find(columns_.begin(), columns_.end(), name) != columns_.end();
}

const std::vector<double>& CsvTable::column(const std::string& name) const {
  const auto it = std::find(columns_.begin(), columns_.end(), name);
  if (it == columns_.end()) {
    std::string have;
    for (const auto& c : columns_) have += (have.empty() ? "" : ", ") + c;
    throw InputError(label_, "", "missing column \"" + name + "\" (columns present: " + have + ")");
  }
  return data_[static_cast<std::size_t>(it - columns_.begin())];
}

std::shared_ptr<const CsvTable> read_csv_through(const CsvReader& reader,
                                                 const std::filesystem::path& path) {
  return reader ? reader(path) : std::make_shared<const CsvTable>(CsvTable::read(path));
}

}  // namespace bladesail
