// The HTML writer escapes every text and attribute and refuses markup that
// is not well-formed; inline_svg makes gnuplot's SVGs safe to share a page.
#include <cmath>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "report/html.hpp"
#include "report/svg.hpp"
#include "support/html_check.hpp"

namespace bladesail::report {
namespace {

using bladesail::testing::attribute_values;
using bladesail::testing::well_formed_error;

TEST(HtmlWriter, TextAndAttributesAreEscaped) {
  Html h;
  h.open("p", {{"title", "a\"b'<c>&"}});
  h.text("<script>alert(1)</script> & 'q' \"d\"");
  h.close("p");
  const std::string out = h.finish();
  EXPECT_EQ(out,
            "<p title=\"a&quot;b&#39;&lt;c&gt;&amp;\">&lt;script&gt;alert(1)&lt;/script&gt; "
            "&amp; &#39;q&#39; &quot;d&quot;</p>\n");
}

TEST(HtmlWriter, AMismatchedCloseAndAnOpenElementAreRefused) {
  Html h;
  h.open("div");
  h.open("p");
  EXPECT_THROW(h.close("div"), std::logic_error);
  h.close("p");
  EXPECT_THROW((void)h.finish(), std::logic_error);
  h.close("div");
  EXPECT_EQ(well_formed_error(h.finish()), "");
}

TEST(HtmlWriter, TableRowsArePaddedToTheHeaderAndCellsEscaped) {
  Html h;
  table(h, {"a", "b", "c"}, {{Cell("x<y", "fail")}}, "t");
  const std::string out = h.finish();
  EXPECT_NE(out.find("<td class=\"fail\">x&lt;y</td><td></td><td></td>"), std::string::npos) << out;
  EXPECT_EQ(well_formed_error(out), "");
}

TEST(HtmlWriter, NumbersHaveTheDigitsAsked) {
  EXPECT_EQ(number_text(12.5619), "12.56");
  EXPECT_EQ(number_text(21.307711, 6), "21.3077");
  EXPECT_EQ(number_text(std::nan("")), "-");
}

constexpr const char* kGnuplotSvg = R"svg(<?xml version="1.0" encoding="utf-8"  standalone="no"?>
<!DOCTYPE svg PUBLIC "-//W3C//DTD SVG 1.1//EN" "http://www.w3.org/Graphics/SVG/1.1/DTD/svg11.dtd">
<svg onload="if (typeof(gnuplot_svg)!='undefined') gnuplot_svg.Init(evt)" viewBox="0 0 10 10"
 xmlns="http://www.w3.org/2000/svg" xmlns:xlink="http://www.w3.org/1999/xlink">
<script type="text/javascript" xlink:href="gnuplot_svg.js"/>
<script><![CDATA[ alert(1) ]]></script>
<!-- a comment -->
<g id="gnuplot_canvas"><defs><path id='gpPt0' d='M0,0'/><pattern id="gpPat1"/></defs>
<use xlink:href='#gpPt0' x="1"/><rect fill="url(#gpPat1)" onclick="x()"/>
<text>a &lt; b</text></g>
</svg>
)svg";

TEST(InlineSvg, PrologScriptsHandlersAndNamespacesGoIdsArePrefixed) {
  const std::string s = inline_svg(kGnuplotSvg, "s1p1-");
  EXPECT_EQ(s.rfind("<svg", 0), 0u) << s;
  for (const char* gone :
       {"<?xml", "DOCTYPE", "<script", "alert", "onload", "onclick", "http:", "xmlns", "xlink:"}) {
    EXPECT_EQ(s.find(gone), std::string::npos) << gone << " in\n" << s;
  }
  EXPECT_NE(s.find("id=\"s1p1-gnuplot_canvas\""), std::string::npos) << s;
  EXPECT_NE(s.find("id='s1p1-gpPt0'"), std::string::npos) << s;
  EXPECT_NE(s.find("href='#s1p1-gpPt0'"), std::string::npos) << s;
  EXPECT_NE(s.find("fill=\"url(#s1p1-gpPat1)\""), std::string::npos) << s;
  EXPECT_NE(s.find("<text>a &lt; b</text>"), std::string::npos) << s;
  EXPECT_EQ(well_formed_error(s), "") << s;
}

TEST(InlineSvg, TwoPlotsOnOnePageShareNoId) {
  const std::string page = inline_svg(kGnuplotSvg, "s1p1-") + inline_svg(kGnuplotSvg, "s1p2-");
  const auto ids = attribute_values(page, "id");
  ASSERT_EQ(ids.size(), 6u);
  for (std::size_t i = 0; i < ids.size(); ++i) {
    for (std::size_t j = i + 1; j < ids.size(); ++j) EXPECT_NE(ids[i], ids[j]);
  }
}

TEST(InlineSvg, ATextWithoutSvgIsRefused) {
  EXPECT_THROW((void)inline_svg("<html></html>", "p"), std::invalid_argument);
}

}  // namespace
}  // namespace bladesail::report
