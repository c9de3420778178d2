// libFuzzer harness: core/quoting (gnuplot_quote, html_escape), the one way
// input text reaches a gnuplot script or an HTML report. Checks the
// properties that make the output inert, independent of the implementation:
// a gnuplot literal is one quoted string (starts and ends with ', every
// inner ' doubled, no control byte), and decoding it gives the input without
// its control bytes; escaped HTML holds no < > " ' and no & that does not
// start one of the five references, and no control byte but tab, LF, CR.
#include <cstdlib>
#include <string>

#include "core/quoting.hpp"
#include "fuzz_support.hpp"

namespace {

bool is_control(unsigned char c) { return c < 0x20 || c == 0x7f; }

void check_gnuplot(const std::string& in) {
  const std::string q = bladesail::gnuplot_quote(in);
  if (q.size() < 2 || q.front() != '\'' || q.back() != '\'') std::abort();
  std::string decoded;
  for (std::size_t i = 1; i + 1 < q.size(); ++i) {
    const auto c = static_cast<unsigned char>(q[i]);
    if (is_control(c)) std::abort();
    if (q[i] == '\'') {
      if (i + 2 >= q.size() || q[i + 1] != '\'') std::abort();  // A lone quote ends the literal.
      ++i;
    }
    decoded += q[i];
  }
  std::string expected;
  for (const char c : in) {
    if (!is_control(static_cast<unsigned char>(c))) expected += c;
  }
  if (decoded != expected) std::abort();
}

void check_html(const std::string& in) {
  const std::string h = bladesail::html_escape(in);
  for (std::size_t i = 0; i < h.size(); ++i) {
    const auto c = static_cast<unsigned char>(h[i]);
    if (h[i] == '<' || h[i] == '>' || h[i] == '"' || h[i] == '\'') std::abort();
    if (is_control(c) && h[i] != '\t' && h[i] != '\n' && h[i] != '\r') std::abort();
    if (h[i] == '&') {
      bool known = false;
      for (const char* ref : {"&amp;", "&lt;", "&gt;", "&quot;", "&#39;", "&#x27;", "&apos;"}) {
        if (h.compare(i, std::char_traits<char>::length(ref), ref) == 0) known = true;
      }
      if (!known) std::abort();
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string in = bladesail::fuzz::text_of(data, size);
  check_gnuplot(in);
  check_html(in);
  return 0;
}
