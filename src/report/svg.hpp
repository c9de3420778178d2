// An SVG drawn by gnuplot made fit to inline in an HTML document: gnuplot
// writes a standalone file (XML prolog, sometimes a doctype) and reuses the
// same ids in every plot ("gnuplot_canvas", "gpPt0", ...), which would
// collide when several plots share one page, so every id and every reference
// to one ("#id" in href and xlink:href, "url(#id)") gets a prefix of our own.
// Script elements and event-handler attributes (gnuplot's "mouse" option
// writes them) are dropped: the report runs no scripts. The namespace
// declarations go too (HTML implies them) and xlink:href becomes SVG 2's
// href, so the markup names no URL and parses as XML without prefixes.
// Everything else (already XML-escaped by gnuplot) passes unchanged.
#pragma once

#include <string>
#include <string_view>

namespace bladesail::report {

/// `svg` (a whole SVG file) from its <svg> element on, ids prefixed by
/// `id_prefix` (letters, digits, '-' and '_'), without scripts.
/// std::invalid_argument if it holds no <svg> element.
std::string inline_svg(std::string_view svg, const std::string& id_prefix);

}  // namespace bladesail::report
