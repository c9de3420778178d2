// Building the report's HTML so that escaping cannot be forgotten: every
// piece of text and every attribute value goes through html_escape
// (core/quoting.hpp); only our own markup (tag names, the CSS) and an
// inlined SVG drawn by gnuplot go in raw. The writer keeps the stack of open
// elements and refuses a close that does not match, so the document it
// finishes is well-formed (void elements are written as "<br/>", which HTML
// and XML both read).
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace bladesail::report {

/// Attribute name (our own) and value (escaped).
using Attributes = std::vector<std::pair<std::string, std::string>>;

/// One table cell: its text (escaped) and an optional CSS class (our own).
struct Cell {
  Cell(std::string t = {}, std::string c = {}) : text(std::move(t)), css_class(std::move(c)) {}
  Cell(const char* t) : text(t) {}
  std::string text;
  std::string css_class;
};
using Row = std::vector<Cell>;

class Html {
 public:
  /// Opens `tag` (a name of ours) with `attributes`.
  void open(std::string_view tag, const Attributes& attributes = {});
  /// Closes the innermost open element, which must be `tag` (std::logic_error otherwise).
  void close(std::string_view tag);
  /// A void element ("<meta charset='utf-8'/>").
  void empty(std::string_view tag, const Attributes& attributes = {});
  /// `text` escaped.
  void text(std::string_view text);
  /// open(tag), text(text), close(tag).
  void element(std::string_view tag, std::string_view text, const Attributes& attributes = {});
  /// Markup of our own or an SVG made safe by inline_svg(): not escaped.
  void raw(std::string_view markup);
  /// The document; std::logic_error if an element is still open.
  std::string finish() const;

 private:
  std::string out_;
  std::vector<std::string> open_;
};

/// A table with one header row and `rows` (each cell escaped; a row shorter
/// than the header is padded with empty cells). `css_class` (ours) on <table>.
void table(Html& html, const std::vector<std::string>& header, const std::vector<Row>& rows,
           const std::string& css_class = "");

/// A two-column table of (name, value) rows without a header.
void key_value_table(Html& html, const std::vector<std::pair<std::string, std::string>>& rows);

/// A short note in a <p class="note"> (a plot not drawn, an incomplete result).
void note(Html& html, std::string_view text);

/// Text for a number in a table: up to `digits` significant digits ("12.56", "1.2e+04").
std::string number_text(double x, int digits = 4);

}  // namespace bladesail::report
