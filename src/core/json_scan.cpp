#include "core/json_scan.hpp"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <map>

#include "core/schema.hpp"

namespace bladesail {

namespace {

struct Position {
  std::size_t line = 1, column = 1;
  std::string str() const {
    return "line " + std::to_string(line) + ", column " + std::to_string(column);
  }
};

/// One open object or array. Pointers are built only for an issue: storing
/// each frame's full pointer would cost O(depth²) on deeply nested text.
struct Frame {
  bool object = false;
  std::string segment;  ///< How the parent reaches it ("/key" escaped, "/3"; "" for the root).
  std::map<std::string, Position> keys;  ///< Objects: decoded key -> where it first appeared.
  bool expect_key = true;                ///< Objects: the next string is a key.
  std::string key;                       ///< Objects: the key of the value being read.
  std::size_t index = 0;                 ///< Arrays: index of the value being read.
};

void append_utf8(std::string& out, unsigned long cp) {
  if (cp < 0x80) {
    out += static_cast<char>(cp);
  } else if (cp < 0x800) {
    out += static_cast<char>(0xC0 | (cp >> 6));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    out += static_cast<char>(0xE0 | (cp >> 12));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (cp >> 18));
    out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  }
}

class Scanner {
 public:
  Scanner(std::string_view text, const std::string& label) : text_(text), label_(label) {}
  std::vector<InputIssue> run();

 private:
  bool at_end() const { return i_ >= text_.size(); }
  char peek() const { return text_[i_]; }
  void advance() {
    if (text_[i_] == '\n') {
      ++pos_.line;
      pos_.column = 1;
    } else {
      ++pos_.column;
    }
    ++i_;
  }
  void skip_space() {
    while (!at_end() && (peek() == ' ' || peek() == '\t' || peek() == '\n' || peek() == '\r')) {
      advance();
    }
  }
  unsigned long hex4();
  bool read_string(std::string& out);
  std::string pointer_of(std::size_t depth) const;
  std::string value_segment() const;
  void value_done();
  void on_key(std::string key, const Position& where);
  bool on_number(const Position& where);

  std::string_view text_;
  const std::string& label_;
  std::size_t i_ = 0;
  Position pos_;
  std::vector<Frame> frames_;
  std::vector<InputIssue> issues_;
};

unsigned long Scanner::hex4() {
  unsigned long v = 0;
  for (int k = 0; k < 4 && !at_end(); ++k) {
    const char c = peek();
    const int d = c >= '0' && c <= '9'   ? c - '0'
                  : c >= 'a' && c <= 'f' ? c - 'a' + 10
                  : c >= 'A' && c <= 'F' ? c - 'A' + 10
                                         : 0;
    v = v * 16 + static_cast<unsigned long>(d);
    advance();
  }
  return v;
}

/// Reads a string starting at its opening quote; false at the end of the text.
bool Scanner::read_string(std::string& out) {
  advance();  // opening quote
  while (!at_end() && peek() != '"') {
    if (peek() != '\\') {
      out += peek();
      advance();
      continue;
    }
    advance();
    if (at_end()) return false;
    const char e = peek();
    advance();
    switch (e) {
      case 'b':
        out += '\b';
        break;
      case 'f':
        out += '\f';
        break;
      case 'n':
        out += '\n';
        break;
      case 'r':
        out += '\r';
        break;
      case 't':
        out += '\t';
        break;
      case 'u': {
        unsigned long cp = hex4();
        // A high surrogate followed by \uDC00..\uDFFF is one code point.
        if (cp >= 0xD800 && cp < 0xDC00 && i_ + 1 < text_.size() && peek() == '\\' &&
            text_[i_ + 1] == 'u') {
          advance();
          advance();
          const unsigned long low = hex4();
          cp = 0x10000 + ((cp - 0xD800) << 10) + (low - 0xDC00);
        }
        append_utf8(out, cp);
        break;
      }
      default:
        out += e;  // \" \\ \/
    }
  }
  if (at_end()) return false;
  advance();  // closing quote
  return true;
}

/// The pointer of the open frame at `depth` (frames_.size() - 1: the innermost).
std::string Scanner::pointer_of(std::size_t depth) const {
  std::string p;
  for (std::size_t k = 0; k <= depth && k < frames_.size(); ++k) p += frames_[k].segment;
  return p;
}

/// The segment of the value being read in the innermost frame.
std::string Scanner::value_segment() const {
  if (frames_.empty()) return "";
  const Frame& f = frames_.back();
  if (f.object) return schema::child_pointer("", f.key);
  std::string segment = "/";  // appended, not "/" + ...: GCC 12 warns falsely (-Wrestrict)
  segment += std::to_string(f.index);
  return segment;
}

void Scanner::value_done() {
  if (!frames_.empty() && frames_.back().object) frames_.back().expect_key = true;
}

void Scanner::on_key(std::string key, const Position& where) {
  Frame& f = frames_.back();
  f.expect_key = false;
  const auto [it, inserted] = f.keys.emplace(key, where);
  if (!inserted) {
    const std::string pointer = pointer_of(frames_.size() - 1);
    issues_.push_back(
        {label_, pointer,
         "duplicate key \"" + key + "\" in " +
             (pointer.empty() ? std::string("the top-level object") : "the object at " + pointer) +
             ": first at " + it->second.str() + ", again at " + where.str() +
             " (a JSON object holds each key once: remove one)"});
  }
  f.key = std::move(key);
}

/// Reads a number token; false if it is outside the double range.
bool Scanner::on_number(const Position& where) {
  const std::size_t start = i_;
  while (!at_end() && (std::isdigit(static_cast<unsigned char>(peek())) || peek() == '-' ||
                       peek() == '+' || peek() == '.' || peek() == 'e' || peek() == 'E')) {
    advance();
  }
  const std::string token(text_.substr(start, i_ - start));
  // strtod in the "C" locale (the program never sets another); overflow gives ±HUGE_VAL.
  if (!std::isinf(std::strtod(token.c_str(), nullptr))) return true;
  issues_.push_back({label_,
                     frames_.empty() ? "" : pointer_of(frames_.size() - 1) + value_segment(),
                     "the number " + token + " at " + where.str() +
                         " is outside the range of a double (about ±1.8e308)"});
  return false;
}

std::vector<InputIssue> Scanner::run() {
  if (text_.substr(0, 3) == "\xEF\xBB\xBF") i_ = 3;  // byte order mark, as nlohmann skips it
  for (skip_space(); !at_end(); skip_space()) {
    const char c = peek();
    const Position where = pos_;
    if (c == '{' || c == '[') {
      Frame f;
      f.object = c == '{';
      f.segment = value_segment();
      frames_.push_back(std::move(f));
      advance();
    } else if (c == '}' || c == ']') {
      if (frames_.empty()) break;
      frames_.pop_back();
      value_done();
      advance();
    } else if (c == ',') {
      if (frames_.empty()) break;
      if (!frames_.back().object) ++frames_.back().index;
      advance();
    } else if (c == ':') {
      advance();
    } else if (c == '"') {
      std::string s;
      if (!read_string(s)) break;
      if (!frames_.empty() && frames_.back().object && frames_.back().expect_key) {
        on_key(std::move(s), where);
      } else {
        value_done();
      }
    } else if (c == '-' || std::isdigit(static_cast<unsigned char>(c))) {
      if (!on_number(where)) break;
      value_done();
    } else if (c == 't' || c == 'f' || c == 'n') {
      while (!at_end() && std::isalpha(static_cast<unsigned char>(peek()))) advance();
      value_done();
    } else {
      break;  // not JSON: nlohmann reports it
    }
  }
  return issues_;
}

}  // namespace

std::vector<InputIssue> scan_json_text(std::string_view text, const std::string& label) {
  return Scanner(text, label).run();
}

}  // namespace bladesail
