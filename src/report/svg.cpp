#include "report/svg.hpp"

#include <cctype>
#include <stdexcept>

namespace bladesail::report {

namespace {

bool is_name_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == ':' || c == '-' || c == '_' ||
         c == '.';
}

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

/// Every "url(#" in `value` followed by the prefix.
std::string prefix_urls(std::string value, const std::string& prefix) {
  for (std::size_t at = value.find("url(#"); at != std::string::npos;
       at = value.find("url(#", at + 5 + prefix.size())) {
    value.insert(at + 5, prefix);
  }
  return value;
}

/// One attribute value rewritten: ids and fragment references prefixed.
std::string rewrite_value(const std::string& name, std::string value, const std::string& prefix) {
  if (name == "id") return prefix + value;
  if ((name == "href" || name == "xlink:href") && !value.empty() && value[0] == '#') {
    return "#" + prefix + value.substr(1);
  }
  return prefix_urls(std::move(value), prefix);
}

/// The start or empty-element tag svg[begin, end) (from '<' to '>') rewritten.
std::string rewrite_tag(std::string_view tag, const std::string& prefix) {
  std::size_t i = 1;
  while (i < tag.size() && is_name_char(tag[i])) ++i;
  std::string out(tag.substr(0, i));
  while (i < tag.size()) {
    const std::size_t space = i;
    while (i < tag.size() && is_space(tag[i])) ++i;
    const std::size_t name_begin = i;
    while (i < tag.size() && is_name_char(tag[i])) ++i;
    const std::string name(tag.substr(name_begin, i - name_begin));
    if (name.empty() || i + 1 >= tag.size() || tag[i] != '=' ||
        (tag[i + 1] != '"' && tag[i + 1] != '\'')) {
      out += tag.substr(space);  // the tag's end ("/>", ">")
      break;
    }
    const char quote = tag[i + 1];
    const std::size_t value_end = tag.find(quote, i + 2);
    if (value_end == std::string_view::npos) throw std::invalid_argument("svg: unclosed attribute");
    const std::string value(tag.substr(i + 2, value_end - i - 2));
    i = value_end + 1;
    if (name.size() > 2 && name.compare(0, 2, "on") == 0) continue;  // event handler
    // Inside HTML the namespaces are implied, and SVG 2's plain href
    // replaces xlink:href: the inlined markup names no URL and no prefix.
    if (name == "xmlns" || name.compare(0, 6, "xmlns:") == 0) continue;
    out += std::string(tag.substr(space, name_begin - space)) +
           (name == "xlink:href" ? std::string("href") : name) + "=" + quote +
           rewrite_value(name, value, prefix) + quote;
  }
  return out;
}

/// Where the tag opening at `begin` ends (one past its '>'), quotes respected.
std::size_t tag_end(std::string_view svg, std::size_t begin) {
  char quote = 0;
  for (std::size_t i = begin; i < svg.size(); ++i) {
    if (quote) {
      if (svg[i] == quote) quote = 0;
    } else if (svg[i] == '"' || svg[i] == '\'') {
      quote = svg[i];
    } else if (svg[i] == '>') {
      return i + 1;
    }
  }
  throw std::invalid_argument("svg: unclosed tag");
}

}  // namespace

std::string inline_svg(std::string_view svg, const std::string& id_prefix) {
  std::size_t i = svg.find("<svg");
  if (i == std::string_view::npos) throw std::invalid_argument("svg: no <svg> element");
  std::string out;
  out.reserve(svg.size() + svg.size() / 8);
  while (i < svg.size()) {
    const std::size_t lt = svg.find('<', i);
    out += prefix_urls(std::string(svg.substr(i, lt - i)), id_prefix);
    if (lt == std::string_view::npos) break;
    if (svg.compare(lt, 4, "<!--") == 0 || svg.compare(lt, 9, "<![CDATA[") == 0) {
      const std::string_view close = svg[lt + 2] == '-' ? "-->" : "]]>";
      const std::size_t e = svg.find(close, lt);
      if (e == std::string_view::npos) throw std::invalid_argument("svg: unclosed comment");
      i = e + close.size();
      continue;  // comments and character data carry nothing a reader needs
    }
    const std::size_t end = tag_end(svg, lt);
    if (svg.compare(lt, 7, "<script") == 0) {
      const std::size_t close = svg.find("</script>", end);
      i = svg[end - 2] == '/' ? end : (close == std::string_view::npos ? svg.size() : close + 9);
      continue;
    }
    const std::string_view tag = svg.substr(lt, end - lt);
    out += tag[1] == '/' || tag[1] == '?' || tag[1] == '!' ? std::string(tag)
                                                           : rewrite_tag(tag, id_prefix);
    i = end;
  }
  return out;
}

}  // namespace bladesail::report
