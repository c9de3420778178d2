// The one way any text from an input (a SHOL name, a label, a path) reaches
// a script or a document another program interprets. Gnuplot executes
// backquotes, macros and new lines in its script text, and HTML interprets
// markup, and a CSV reader splits at commas and new lines: names are data,
// never code or structure. Also the one text of a number in a CSV field.
#pragma once

#include <string>
#include <string_view>

namespace bladesail {

/// A gnuplot single-quoted string literal holding `text`: gnuplot expands
/// nothing inside single quotes except '' (a quote), so every ' is doubled;
/// control characters (bytes below 0x20, including new lines, and 0x7f),
/// which could end the script line, are removed. UTF-8 passes unchanged.
std::string gnuplot_quote(std::string_view text);

/// `text` safe in HTML element content and in single- or double-quoted
/// attribute values: & < > " ' as character references; control characters
/// other than tab, line feed and carriage return (invalid in HTML) removed.
std::string html_escape(std::string_view text);

/// `text` as one CSV field (RFC 4180): unchanged when it holds no comma,
/// double quote, carriage return or line feed and does not begin or end with
/// a space; otherwise enclosed in double quotes with every " doubled.
std::string csv_field(std::string_view text);

/// The shortest text that reads back as exactly `x` ("40", "22.5", "1e-07");
/// "nan", "inf", "-inf" for the non-finite (CSV cells, case ids).
std::string shortest_number(double x);

}  // namespace bladesail
