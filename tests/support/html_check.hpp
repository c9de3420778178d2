// Reading back the report's HTML in tests without a browser: a strict
// well-formedness check (every element closed in order, "/>" for void
// elements, quoted attributes, no stray '<' or '&'; '>' is text, as in
// XML), the cells of the tables
// of a class, the attribute values of a name (href, id), and entity
// decoding. The report writes XML-compatible HTML, so these suffice.
#pragma once

#include <cctype>
#include <string>
#include <vector>

namespace bladesail::testing {

/// Text with the five entities the report writes decoded.
inline std::string html_decode(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] != '&') {
      out += s[i];
      continue;
    }
    const std::size_t semi = s.find(';', i);
    const std::string e = s.substr(i, semi - i + 1);
    out += e == "&amp;" ? "&" : e == "&lt;" ? "<" : e == "&gt;" ? ">" : e == "&quot;" ? "\"" : "'";
    i = semi;
  }
  return out;
}

/// "" if `html` is well-formed (doctype allowed first), else what is wrong.
inline std::string well_formed_error(const std::string& html) {
  std::vector<std::string> open;
  std::size_t i = html.rfind("<!DOCTYPE html>", 0) == 0 ? 15 : 0;
  while (i < html.size()) {
    if (html[i] == '&') {
      const std::size_t semi = html.find(';', i);
      if (semi == std::string::npos || semi - i > 10) return "bare & at " + std::to_string(i);
      i = semi + 1;
      continue;
    }
    if (html[i] != '<') {
      ++i;
      continue;
    }
    if (html.compare(i, 4, "<!--") == 0) {
      i = html.find("-->", i) + 3;
      continue;
    }
    char quote = 0;
    std::size_t end = i + 1;
    for (; end < html.size(); ++end) {
      if (quote) {
        if (html[end] == quote)
          quote = 0;
        else if (html[end] == '<')
          return "'<' in an attribute at " + std::to_string(end);
      } else if (html[end] == '"' || html[end] == '\'') {
        quote = html[end];
      } else if (html[end] == '>') {
        break;
      } else if (html[end] == '<') {
        return "'<' inside a tag at " + std::to_string(end);
      }
    }
    if (end >= html.size()) return "unclosed tag at " + std::to_string(i);
    const bool closing = html[i + 1] == '/';
    std::size_t n = i + (closing ? 2 : 1);
    while (n < end && (std::isalnum(static_cast<unsigned char>(html[n])) || html[n] == ':' ||
                       html[n] == '-' || html[n] == '_'))
      ++n;
    const std::string name = html.substr(i + (closing ? 2 : 1), n - i - (closing ? 2 : 1));
    if (name.empty()) return "bad tag at " + std::to_string(i);
    if (closing) {
      if (open.empty() || open.back() != name)
        return "</" + name + "> closes <" + (open.empty() ? "" : open.back()) + "> at " +
               std::to_string(i);
      open.pop_back();
    } else if (html[end - 1] != '/') {
      open.push_back(name);
    }
    i = end + 1;
  }
  return open.empty() ? "" : "<" + open.back() + "> never closed";
}

/// The values of every attribute `name` (decoded), in document order.
inline std::vector<std::string> attribute_values(const std::string& html, const std::string& name) {
  std::vector<std::string> out;
  for (const char q : {'"', '\''}) {
    const std::string key = " " + name + "=" + q;
    for (std::size_t at = html.find(key); at != std::string::npos; at = html.find(key, at + 1)) {
      const std::size_t b = at + key.size();
      out.push_back(html_decode(html.substr(b, html.find(q, b) - b)));
    }
  }
  return out;
}

/// The text of a fragment without its tags, decoded.
inline std::string text_of(const std::string& fragment) {
  std::string out;
  bool in_tag = false;
  for (const char c : fragment) {
    if (c == '<')
      in_tag = true;
    else if (c == '>')
      in_tag = false;
    else if (!in_tag)
      out += c;
  }
  return html_decode(out);
}

/// The body rows (cells' text) of every <table class="... css_class ...">.
inline std::vector<std::vector<std::string>> table_rows(const std::string& html,
                                                        const std::string& css_class) {
  std::vector<std::vector<std::string>> rows;
  for (std::size_t at = html.find("<table class=\""); at != std::string::npos;
       at = html.find("<table class=\"", at + 1)) {
    const std::size_t q = html.find('"', at + 14);
    std::string classes = " ", wanted = " ";  // (not " " + ...: GCC 12 warns falsely)
    classes += html.substr(at + 14, q - at - 14) + " ";
    wanted += css_class + " ";
    if (classes.find(wanted) == std::string::npos) continue;
    const std::size_t body = html.find("<tbody>", at), end = html.find("</tbody>", at);
    for (std::size_t tr = html.find("<tr>", body); tr < end; tr = html.find("<tr>", tr + 1)) {
      const std::size_t tr_end = html.find("</tr>", tr);
      std::vector<std::string> cells;
      for (std::size_t td = html.find("<td", tr); td < tr_end; td = html.find("<td", td + 1)) {
        const std::size_t b = html.find('>', td) + 1;
        cells.push_back(text_of(html.substr(b, html.find("</td>", b) - b)));
      }
      rows.push_back(cells);
    }
  }
  return rows;
}

}  // namespace bladesail::testing
