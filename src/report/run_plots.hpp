// The time-history plots of one `bladesail run` output folder (its
// history.csv and metrics.json): tip deflection of each blade against time
// and against rotor speed with the tip clearance line, hinge flap and lag
// angles with the stop angles and the stop-contact intervals shaded, rotor
// speed, root moments and rotor torque. Each plot is a gnuplot script and its
// data written into an output folder, drawn there as an SVG when gnuplot is
// present; `bladesail run --plots` and `bladesail report` share them.
#pragma once

#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

namespace bladesail::report {

/// One plot: its script and SVG in the output folder.
struct Plot {
  std::string stem;    ///< File stem of the script, data and SVG ("tip_vs_time").
  std::string title;   ///< What it shows, for a caption.
  bool drawn = false;  ///< The SVG exists (gnuplot present and succeeded).
};

/// Writes the plots of the run folder `run_dir` into `out_dir` (which may be
/// `run_dir`; created if missing; history.csv is copied there if it is not),
/// after removing any earlier run plots there, and draws them. A plot gnuplot
/// cannot draw is noted on `err` (naming `command`) and returned with drawn =
/// false; without gnuplot on PATH one note says so for all. Throws InputError
/// if run_dir holds no completed run (metrics.json with status "completed"
/// and history.csv with the run's columns), OutputError if a file cannot be
/// written. Titles and the plotted stems depend on the run (no hinge plot for
/// hingeless blades, a hub tilt plot for teetering and gimballed hubs).
std::vector<Plot> write_run_plots(const std::filesystem::path& run_dir,
                                  const std::filesystem::path& out_dir, const std::string& command,
                                  std::ostream& err);

/// Removes from `dir` every script, SVG, extract and gnuplot log the run
/// plots may have written (not history.csv): a failed run leaves no plots of
/// an earlier one. OutputError naming a file that cannot be removed.
void remove_run_plots(const std::filesystem::path& dir);

}  // namespace bladesail::report
