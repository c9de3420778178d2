// The quoting functions every input-derived text goes through (core/quoting.hpp).
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "core/quoting.hpp"

namespace bladesail {
namespace {

TEST(GnuplotQuote, SingleQuotesDoubledControlCharactersRemovedTheRestVerbatim) {
  EXPECT_EQ(gnuplot_quote(""), "''");
  EXPECT_EQ(gnuplot_quote("it's"), "'it''s'");
  EXPECT_EQ(gnuplot_quote("''"), "''''''");
  EXPECT_EQ(gnuplot_quote("a\nb\r\tc\x1b[0m\x7f" + std::string(1, '\0') + "d"), "'abc[0md'");
  // Nothing else is special inside gnuplot single quotes.
  EXPECT_EQ(gnuplot_quote("\"`touch M` $(x); !y @m \\n"), "'\"`touch M` $(x); !y @m \\n'");
  EXPECT_EQ(gnuplot_quote("Schiff \xc3\xa9t\xc3\xa9 30\xc2\xb0"),
            "'Schiff \xc3\xa9t\xc3\xa9 30\xc2\xb0'");
}

TEST(HtmlEscape, MarkupCharactersBecomeReferencesControlCharactersGo) {
  EXPECT_EQ(html_escape("<a href=\"x\" title='y'>&amp;</a>"),
            "&lt;a href=&quot;x&quot; title=&#39;y&#39;&gt;&amp;amp;&lt;/a&gt;");
  EXPECT_EQ(html_escape("line\nnext\tcol\r"), "line\nnext\tcol\r");
  EXPECT_EQ(html_escape(std::string("a\x01\x1b\x7f") + '\0' + "b"), "ab");
  EXPECT_EQ(html_escape("30\xc2\xb0 `x` $(y)"), "30\xc2\xb0 `x` $(y)");
}

TEST(CsvField, QuotedExactlyWhenAReaderWouldSplitOrTrimIt) {
  EXPECT_EQ(csv_field("wind=40kt/from=300deg"), "wind=40kt/from=300deg");
  EXPECT_EQ(csv_field(""), "");
  EXPECT_EQ(csv_field("a,b"), "\"a,b\"");
  EXPECT_EQ(csv_field("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(csv_field("two\nlines"), "\"two\nlines\"");
  EXPECT_EQ(csv_field(" padded "), "\" padded \"");
}

TEST(ShortestNumber, ShortestRoundTripTextAndNamesForNonFiniteValues) {
  EXPECT_EQ(shortest_number(1.5), "1.5");
  EXPECT_EQ(shortest_number(2.0), "2");
  EXPECT_EQ(shortest_number(0.1), "0.1");  // not 0.10000000000000001
  EXPECT_EQ(shortest_number(-2.2250738585072014e-308), "-2.2250738585072014e-308");
  EXPECT_EQ(std::stod(shortest_number(1.0 / 3.0)), 1.0 / 3.0);
  EXPECT_EQ(shortest_number(std::numeric_limits<double>::quiet_NaN()), "nan");
  EXPECT_EQ(shortest_number(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(shortest_number(-std::numeric_limits<double>::infinity()), "-inf");
}

}  // namespace
}  // namespace bladesail
