// Drawing a saved gnuplot script into an SVG without a shell. Every plot of
// bladesail is a script plus its data written beside it (a user can restyle
// and re-run it); this runs `gnuplot SCRIPT` in that folder.
#pragma once

#include <filesystem>
#include <iosfwd>
#include <string>

namespace bladesail::report {

/// Runs `gnuplot SCRIPT` in `dir` (argument vector, no shell), which draws
/// dir/svg. False, with a note on err and no svg left, if it cannot (gnuplot
/// missing or failing: its output goes to dir/<script stem>_gnuplot.log).
/// `command` names the bladesail command in the note ("run", "report").
bool draw_plot(const std::filesystem::path& dir, const std::string& script, const std::string& svg,
               const std::string& command, std::ostream& err);

}  // namespace bladesail::report
