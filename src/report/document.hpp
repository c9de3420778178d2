// The report of an output folder as one self-contained HTML file: the CSS
// inlined, every plot an inlined SVG (report/svg.hpp), no script and no
// reference to anything on a network, so it opens offline, prints cleanly
// (each section on a new page) and mails as one file. Beside it,
// REPORT_files/sN_KIND/ holds each section's gnuplot scripts, their data and
// the standalone SVGs, for restyling and for slides; the links in the report
// are relative and point there and to the output folders' own files.
#pragma once

#include <filesystem>
#include <iosfwd>

namespace bladesail::report {

struct ReportOutcome {
  std::filesystem::path file;       ///< The HTML written.
  std::filesystem::path files_dir;  ///< REPORT_files/ beside it.
  int sections = 0;                 ///< Output folders shown.
  int plots = 0, not_drawn = 0;     ///< Plots, and those gnuplot could not draw.
};

/// The default report file of `dir`: dir/report.html.
std::filesystem::path default_report_file(const std::filesystem::path& dir);

/// Writes the report of `dir` (report/folders.hpp says what is recognized)
/// to `file` atomically. Throws InputError if `dir` is no output folder or
/// an output file in it cannot be read, OutputError if a file cannot be
/// written; a plot gnuplot cannot draw is a note in the report and on `err`.
ReportOutcome write_report(const std::filesystem::path& dir, const std::filesystem::path& file,
                           std::ostream& err);

}  // namespace bladesail::report
