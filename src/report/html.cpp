#include "report/html.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "core/quoting.hpp"

namespace bladesail::report {

namespace {

void write_attributes(std::string& out, const Attributes& attributes) {
  for (const auto& [name, value] : attributes) out += ' ' + name + "=\"" + html_escape(value) + '"';
}

}  // namespace

void Html::open(std::string_view tag, const Attributes& attributes) {
  out_ += '<';
  out_ += tag;
  write_attributes(out_, attributes);
  out_ += '>';
  open_.emplace_back(tag);
}

void Html::close(std::string_view tag) {
  if (open_.empty() || open_.back() != tag) {
    throw std::logic_error("report html: </" + std::string(tag) + "> closes <" +
                           (open_.empty() ? std::string("nothing") : open_.back()) + ">");
  }
  open_.pop_back();
  out_ += "</";
  out_ += tag;
  out_ += '>';
  // New lines between block elements keep the file readable and diffable.
  if (tag != "td" && tag != "th" && tag != "a" && tag != "span" && tag != "code") out_ += "\n";
}

void Html::empty(std::string_view tag, const Attributes& attributes) {
  out_ += '<';
  out_ += tag;
  write_attributes(out_, attributes);
  out_ += "/>\n";
}

void Html::text(std::string_view text) { out_ += html_escape(text); }

void Html::element(std::string_view tag, std::string_view text, const Attributes& attributes) {
  open(tag, attributes);
  this->text(text);
  close(tag);
}

void Html::raw(std::string_view markup) { out_ += markup; }

std::string Html::finish() const {
  if (!open_.empty()) throw std::logic_error("report html: <" + open_.back() + "> left open");
  return out_;
}

namespace {

void cell(Html& html, const char* tag, const Cell& c) {
  html.element(tag, c.text,
               c.css_class.empty() ? Attributes{} : Attributes{{"class", c.css_class}});
}

}  // namespace

void table(Html& html, const std::vector<std::string>& header, const std::vector<Row>& rows,
           const std::string& css_class) {
  html.open("table", css_class.empty() ? Attributes{} : Attributes{{"class", css_class}});
  if (!header.empty()) {
    html.open("thead");
    html.open("tr");
    for (const std::string& h : header) cell(html, "th", Cell(h));
    html.close("tr");
    html.close("thead");
  }
  html.open("tbody");
  for (const Row& row : rows) {
    html.open("tr");
    for (const Cell& c : row) cell(html, "td", c);
    for (std::size_t k = row.size(); k < header.size(); ++k) cell(html, "td", Cell());
    html.close("tr");
  }
  html.close("tbody");
  html.close("table");
}

void key_value_table(Html& html, const std::vector<std::pair<std::string, std::string>>& rows) {
  std::vector<Row> cells;
  for (const auto& [k, v] : rows) cells.push_back({Cell(k, "key"), Cell(v)});
  table(html, {}, cells, "keys");
}

void note(Html& html, std::string_view text) { html.element("p", text, {{"class", "note"}}); }

std::string number_text(double x, int digits) {
  if (!std::isfinite(x)) return std::isnan(x) ? "-" : (x > 0 ? "inf" : "-inf");
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.*g", digits, x);
  return buffer;
}

}  // namespace bladesail::report
