// The SHOL envelopes of a Pareto study's designs (optim/pareto_shol.hpp),
// computed by `bladesail study` after the study when its file gives
// "pareto": {"shol": FILE}. In the study's output folder DIR:
//   pareto_shol/LABEL/  for each design (LABEL: "baseline", "P3", …): its
//                       design_rotor.json and design_shol.json (ready to run
//                       with `bladesail shol`), the sweep's record shol.sqlite
//                       and its results shol.json, shol.csv,
//                       shol_envelope.csv, shol_points.csv (as `bladesail
//                       shol` writes them);
//   pareto_shol.gp      the gnuplot script drawing every design's envelope
//   pareto_shol.svg     (the baseline shaded), run in DIR.
// Every transient is recorded as it finishes: `bladesail study --resume`
// reuses the recorded transients (the study itself replays from its own
// record). The study's interrupt token stops the sweeps like `bladesail
// shol`'s: running transients finish, the sweep's outputs are written marked
// incomplete, no further design is swept.
#pragma once

#include <atomic>
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include "optim/solve.hpp"
#include "optim/study.hpp"

namespace bladesail::cli {

struct ParetoSholOptions {
  int threads = 1;     ///< Transients run in parallel.
  std::string resume;  ///< The study's resume command (written into incomplete results).
  const std::atomic<bool>* cancel = nullptr;
  /// Called (serialized) after every transient: design label, done, total, pass.
  std::function<void(const std::string&, int, int, const std::string&)> progress;
};

struct ParetoSholOutcome {
  std::vector<std::string> folders;  ///< DIR/pareto_shol/LABEL swept (or begun).
  bool drawn = false;                ///< pareto_shol.svg drawn.
  bool interrupted = false;          ///< Stopped by the cancel token.
  /// A design's SHOL could not be built or run, or transients failed under
  /// the SHOL's "failure_policy": "fail" (reported on err).
  bool failed = false;
};

/// Refuses (InputError) a DIR/pareto_shol of an earlier study without --resume.
void check_pareto_shol_folder(const std::filesystem::path& out, bool resume);

/// The files of an earlier run that must not outlive this one (the overlay plot).
std::vector<std::filesystem::path> stale_pareto_shol_files(const std::filesystem::path& out);

/// Sweeps every design of optim::pareto_shol_designs() and draws the overlay
/// (see above); messages on `err` prefixed "bladesail study: ".
ParetoSholOutcome run_pareto_shol(const optim::Study& study, const optim::StudySummary& summary,
                                  const std::filesystem::path& out,
                                  const ParetoSholOptions& options, std::ostream& err);

}  // namespace bladesail::cli
