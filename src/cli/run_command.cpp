// `bladesail run CASE.json --out DIR [--json] [--no-plots]`: one transient;
// writes DIR/metrics.json and DIR/history.csv, the run plots (gnuplot
// scripts, drawn as SVGs where gnuplot is installed; report/run_plots.hpp)
// and prints the headline metrics. A failed run leaves no history and no plots.
// On a terminal a progress line shows the phase (periodic start, transient,
// rotor-speed iteration of a torque-driven run) and the time left. SIGINT or
// SIGTERM stops the integration after its current step: metrics.json says
// "interrupted" (where and when, no results) and the command exits 130/143;
// a run that had already finished keeps its results and exits so too. The
// hidden --interrupt-at-s T raises SIGINT once the transient passes T (a
// test hook).
#include <csignal>
#include <filesystem>
#include <functional>
#include <iomanip>
#include <ostream>
#include <sstream>

#include "analysis/simulate.hpp"
#include "cli/app.hpp"
#include "cli/commands.hpp"
#include "cli/long_run.hpp"
#include "cli/progress_line.hpp"
#include "core/error.hpp"
#include "core/output_file.hpp"
#include "report/run_plots.hpp"

namespace bladesail::cli {

namespace {

/// ", plots: DIR/a.svg, ..." of the drawn plots, or their scripts if none was drawn.
std::string plots_text(const std::vector<report::Plot>& plots, const std::string& dir) {
  std::string out;
  bool any_drawn = false;
  for (const report::Plot& p : plots) any_drawn = any_drawn || p.drawn;
  for (const report::Plot& p : plots) {
    if (any_drawn && !p.drawn) continue;
    out += (out.empty() ? "" : ", ") + dir + "/" + p.stem + (any_drawn ? ".svg" : ".gp");
  }
  return out.empty() ? out : (any_drawn ? ", plots: " : ", plot scripts: ") + out;
}

/// A time in seconds to the millisecond ("5.001").
std::string time_text(double t_s) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(3) << t_s;
  return os.str();
}

struct Options {
  std::string file, out;
  bool json = false, plots = true;
  int threads = 1;
  double interrupt_at_s = 0.0;
};

/// The run's progress on `line`, the estimate per phase; the test hook
/// raises SIGINT once a transient passes `interrupt_at_s` (> 0).
std::function<void(const std::string&, double)> progress_hook(ProgressLine& line,
                                                              double interrupt_at_s,
                                                              double duration_s) {
  return [&line, interrupt_at_s, duration_s, last_phase = std::string()](const std::string& phase,
                                                                         double fraction) mutable {
    if (phase != last_phase) line.begin_phase();
    last_phase = phase;
    line.update(phase, fraction >= 0.0 ? std::optional<double>(fraction) : std::nullopt);
    if (interrupt_at_s > 0.0 && phase.ends_with("transient") &&
        fraction * duration_s >= interrupt_at_s)
      std::raise(SIGINT);
  };
}

/// Writes metrics.json, the history and the plots of `r` into o.out (no
/// history or plot of an earlier run stays beside them); the plots drawn.
std::vector<report::Plot> write_results(const analysis::Result& r, const nlohmann::json& metrics,
                                        const Options& o, std::ostream& err) {
  const std::filesystem::path history = std::filesystem::path(o.out) / "history.csv";
  // history.csv first: metrics.json, written last, says what the folder holds.
  if (r.ok) r.history.write_csv(history);
  write_file_atomic(std::filesystem::path(o.out) / "metrics.json", metrics.dump(2) + "\n");
  // A failed run leaves no history: its rows are not results.
  if (!r.ok) remove_stale_files({history});
  if (r.ok && o.plots) return report::write_run_plots(o.out, o.out, "run", err);
  report::remove_run_plots(o.out);
  return {};
}

int run_case(const Options& o, const Streams& io) {
  analysis::LoadedCase lc = analysis::load_case(o.file);
  lc.solver.threads = o.threads;
  prepare_output_dir(o.out, "--out");
  for (const std::string& w : lc.warnings) io.err << "bladesail run: warning: " << w << "\n";
  const InterruptHandlers handlers(
      "\nbladesail run: interrupted: the run stops after its current step; interrupt "
      "again to stop at once\n");
  ProgressLine line(io.err, "run", ProgressLine::wanted(io.err, o.json));
  lc.solver.cancel = handlers.token();
  if (line.enabled() || o.interrupt_at_s > 0.0) {
    lc.solver.progress = progress_hook(line, o.interrupt_at_s, lc.c.operation.duration_s);
  }
  const analysis::Result r = analysis::simulate(lc.rotor, lc.c, lc.solver);
  line.clear();
  const int signal = handlers.signal();
  const bool interrupted = signal != 0 && !r.ok;
  nlohmann::json metrics = r.metrics_json();
  if (interrupted) metrics["status"] = "interrupted";
  metrics["case"] = lc.c.name;
  metrics["rotor"] = lc.rotor.name;
  metrics["tip_clearance_pct_R"] = lc.c.tip_clearance_pct_R;
  metrics["warnings"] = lc.warnings;
  metrics["provenance"] = analysis::provenance_json(lc.provenance);
  const std::vector<report::Plot> plots = write_results(r, metrics, o, io.err);
  if (o.json) {
    io.out << metrics.dump(2) << "\n";
  } else {
    io.out << lc.c.name << "\n  "
           << (interrupted ? "INTERRUPTED at t = " + time_text(r.failure_time_s) + " s: no results"
                           : r.one_line())
           << "\n  results: " << o.out << "/metrics.json"
           << (r.ok ? ", " + o.out + "/history.csv" : "") << plots_text(plots, o.out) << "\n";
  }
  if (signal != 0) {
    const int code = interrupted_exit_code(signal);
    io.err << "bladesail run: exit " << code << ": "
           << (r.ok ? "the run had finished; its results are kept"
                    : "interrupted at t = " + time_text(r.failure_time_s) +
                          " s; metrics.json says so and holds no results")
           << "\n";
    return code;
  }
  if (!r.ok) io.err << "bladesail run: " << r.failure << "\n";
  return r.ok ? kExitOk : kExitFailed;
}

}  // namespace

void add_run_command(CLI::App& app, const Streams& io, Action& action) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "run", "One engagement/disengagement transient: DIR/metrics.json, DIR/history.csv");
  cmd->add_option("case", o->file, "Case file (kind \"case\")")->required();
  cmd->add_option("--out", o->out, "Output folder (created if missing)")->required();
  cmd->add_flag("--json", o->json, "Print metrics.json on stdout");
  cmd->add_flag("--plots,!--no-plots", o->plots,
                "Write the time-history plots (gnuplot scripts; SVGs where gnuplot is "
                "installed) into the output folder (default: on)");
  cmd->add_option("--threads", o->threads, "Blades integrated in parallel")
      ->check(CLI::Range(1, 64));
  cmd->add_option("--interrupt-at-s", o->interrupt_at_s,
                  "Test hook: raise SIGINT once the transient passes this time")
      ->group("");
  cmd->callback([&io, &action, o] { action = [&io, o] { return run_case(*o, io); }; });
}

}  // namespace bladesail::cli
