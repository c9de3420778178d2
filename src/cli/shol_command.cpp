// `bladesail shol SHOL.json --out DIR [--json] [--threads N] [--compare DIR...]
// [--resume] [--no-plots]`: the ship/helicopter operating limit envelope. Writes
// DIR/shol.json, DIR/shol.csv, DIR/shol_envelope.csv, DIR/shol_points.csv
// after every pass (finished work is never lost; each file replaced
// atomically; marked incomplete until the sweep ends), then
// DIR/shol_compare_K.csv (the --compare envelopes), DIR/shol.gp and
// DIR/shol.svg (drawn by gnuplot from the script, which a user can edit and
// re-run in DIR; --no-plots writes the script but does not draw). Exit 1 when transients failed and
// the failure policy is "fail" (the default).
//
// Every finished transient is recorded in DIR/shol.sqlite (optim/recorder.hpp)
// as soon as it ends. SIGINT or SIGTERM stops the sweep: no new transient
// starts, those running finish (and are recorded), every output is written
// marked incomplete, and the command exits 130 (SIGINT) or 143 (SIGTERM);
// `--resume` then reuses the recorded transients and continues. Without
// --resume an existing DIR/shol.sqlite is refused (two runs never mix).
// The hidden `--interrupt-after N` raises SIGINT after N finished transients:
// a test hook that drives the real signal path deterministically.
#include <signal.h>

#include <atomic>
#include <csignal>
#include <filesystem>
#include <iomanip>
#include <limits>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include "analysis/shol.hpp"
#include "cli/app.hpp"
#include "cli/commands.hpp"
#include "cli/long_run.hpp"
#include "cli/progress_line.hpp"
#include "cli/shol_sweep.hpp"
#include "core/error.hpp"
#include "core/output_file.hpp"
#include "core/process.hpp"
#include "optim/recorder.hpp"
#include "report/gnuplot.hpp"

namespace bladesail::cli {

namespace {

namespace fs = std::filesystem;

// ------------------------------------------------------------ outputs

/// "shol_compare_K.csv" for a number K: an overlay written by an earlier run.
bool is_overlay_file(const std::string& name) {
  const std::string prefix = "shol_compare_", suffix = ".csv";
  if (name.size() <= prefix.size() + suffix.size() || name.rfind(prefix, 0) != 0 ||
      name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0) {
    return false;
  }
  const std::string k = name.substr(prefix.size(), name.size() - prefix.size() - suffix.size());
  return k.find_first_not_of("0123456789") == std::string::npos;
}

/// Removes the plot of an earlier run in DIR, so that no plot older than the
/// results can remain (the new one is drawn at the end, or is missing).
void remove_stale_plot(const fs::path& out) {
  std::vector<fs::path> stale{out / "shol.svg", out / "shol_gnuplot.log"};
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(out, ec)) {
    if (is_overlay_file(e.path().filename().string())) stale.push_back(e.path());
  }
  if (ec) throw OutputError("cannot list " + out.string() + ": " + ec.message());
  remove_stale_files(stale);
}

/// Writes the overlays and DIR/shol.gp, then draws DIR/shol.svg if `draw`.
bool plot(const analysis::SholProblem& p, const analysis::SholResult& r,
          const std::vector<analysis::PlotOverlay>& overlays, const fs::path& out, bool draw,
          std::ostream& err) {
  for (std::size_t k = 0; k < overlays.size(); ++k) {
    analysis::write_overlay_csv(overlays[k], out / analysis::overlay_file_name(k));
  }
  const std::string title = r.complete ? p.name : p.name + " (incomplete)";
  write_file_atomic(out / "shol.gp",
                    analysis::shol_gnuplot_script(title, p.search.max_speed_kt, overlays));
  return draw && report::draw_plot(out, "shol.gp", "shol.svg", "shol", err);
}

void print_summary(const analysis::SholProblem& p, const analysis::SholResult& r,
                   const fs::path& out, bool drawn, bool json, std::ostream& os) {
  if (json) {
    os << analysis::shol_json(p, r)["envelope"].dump(2) << "\n";
    return;
  }
  os << p.name << "\n" << std::fixed << std::setprecision(1);
  for (const analysis::SholDirection& d : r.directions) {
    os << "  " << std::setw(5) << d.direction_deg << " deg: " << std::setw(5) << d.limit_kt
       << " kt  (" << (d.governing.empty() ? "not finished" : d.governing) << ")\n";
  }
  os << "  " << r.transients << " transients (" << r.failed_transients << " failed, "
     << r.reused_transients << " reused from the record), " << r.passes << " passes, "
     << std::setprecision(1) << r.wall_time_s << " s" << (r.complete ? "" : " (incomplete)") << "\n"
     << "  results: " << (out / "shol.json").string() << ", " << (out / "shol.csv").string() << "\n"
     << "  plot: " << (out / "shol.svg").string() << (drawn ? "" : " (not drawn)") << " from "
     << (out / "shol.gp").string() << "\n";
}

/// What the passes so far found: ", lowest limit 55-60 kt at 120 deg" (the
/// bracket of the direction with the lowest safe speed once any direction
/// met an unsafe speed), else ", safe to 40 kt in every direction".
std::string envelope_so_far(const analysis::SholResult& r) {
  const analysis::SholDirection* low = nullptr;
  double safe_everywhere = std::numeric_limits<double>::infinity();
  for (const analysis::SholDirection& d : r.directions) {
    if (d.unsafe_kt && (!low || d.limit_kt < low->limit_kt)) low = &d;
    safe_everywhere = std::min(safe_everywhere, d.limit_kt);
  }
  std::ostringstream os;
  if (low) {
    os << ", lowest limit " << low->limit_kt << "-" << *low->unsafe_kt << " kt at "
       << low->direction_deg << " deg";
  } else if (!r.directions.empty()) {
    os << ", safe to " << safe_everywhere << " kt in every direction";
  }
  return os.str();
}

/// Runs the sweep through the record with SIGINT/SIGTERM handled; the signal
/// that stopped it, or 0.
struct Sweep {
  analysis::SholResult result;
  int signal = 0;
};

Sweep run_sweep(analysis::SholProblem& p, optim::EvaluationRecorder& record, const fs::path& out,
                const std::string& resume, long interrupt_after, bool json, std::ostream& err) {
  ProgressLine line(err, "shol", ProgressLine::wanted(err, json));
  long finished = 0;     // progress() is serialized by run_shol
  std::string envelope;  // what the passes so far found
  const analysis::ProgressCallback progress = [&line, &finished, &envelope, interrupt_after](
                                                  int done, int total, const std::string& pass) {
    ++finished;
    line.update(pass + ": " + std::to_string(done) + "/" + std::to_string(total) + " transients (" +
                    std::to_string(finished) + " in all)" + envelope,
                static_cast<double>(done) / total, done == total);
    if (done == total) line.begin_phase();  // the next pass starts
    if (finished == interrupt_after) std::raise(SIGINT);
  };
  const analysis::PassCallback on_pass = [&envelope](const analysis::SholResult& partial) {
    envelope = envelope_so_far(partial);
  };
  const InterruptHandlers handlers;
  Sweep sweep;
  sweep.result = run_recorded_sweep(p, record, out, resume, handlers.token(), progress, on_pass);
  if (sweep.result.interrupted) sweep.signal = handlers.signal();
  return sweep;
}

}  // namespace

void add_shol_command(CLI::App& app, const Streams& io, Action& action) {
  struct Options {
    std::string file, out;
    bool json = false;
    int threads = 1;
    std::vector<std::string> compare;
    bool resume = false, plots = true;
    long interrupt_after = 0;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "shol", "Ship/helicopter operating limit envelope: DIR/shol.json, shol.csv, shol.svg");
  cmd->add_option("shol", o->file, "SHOL file (kind \"shol\")")->required();
  cmd->add_option("--out", o->out, "Output folder (created if missing)")->required();
  cmd->add_flag("--json", o->json, "Print the envelope as JSON on stdout");
  cmd->add_option("--threads", o->threads, "Transients run in parallel")->check(CLI::Range(1, 256));
  cmd->add_option("--compare", o->compare,
                  "Other SHOL result folders whose envelopes are overlaid on the plot")
      ->check(CLI::ExistingDirectory);
  cmd->add_flag("--resume", o->resume,
                "Continue an interrupted sweep in DIR: transients recorded in DIR/shol.sqlite "
                "are reused, the rest computed");
  cmd->add_flag("--plots,!--no-plots", o->plots,
                "Draw DIR/shol.svg with gnuplot (default: on; the script is written either way)");
  cmd->add_option("--interrupt-after", o->interrupt_after,
                  "Test hook: raise SIGINT after N finished transients")
      ->check(CLI::PositiveNumber)
      ->group("");  // hidden
  cmd->callback([&io, &action, o] {
    action = [&io, o] {
      analysis::SholProblem p = analysis::load_shol(o->file);
      p.search.threads = o->threads;
      for (const std::string& w : p.warnings) io.err << "bladesail shol: warning: " << w << "\n";
      // Every input, and the output folder, checked before any computation.
      std::vector<analysis::PlotOverlay> overlays;
      for (const std::string& c : o->compare) {
        overlays.push_back(analysis::read_plot_overlay(c));
        if (!overlays.back().complete) {
          io.err << "bladesail shol: warning: --compare " << c
                 << " holds an incomplete sweep (interrupted or still running): drawn as \""
                 << overlays.back().label << "\"\n";
        }
      }
      const fs::path out = o->out;
      const fs::path record_file = out / "shol.sqlite";
      check_record(record_file, o->resume, "shol", "sweep", io.err);
      prepare_output_dir(out, "--out");
      remove_stale_plot(out);
      optim::EvaluationRecorder record(record_file);
      if (o->resume && record.size() > 0) {
        io.err << "bladesail shol: resuming: " << record.size() << " transient(s) recorded in "
               << record_file.string() << "\n";
      }
      const std::string resume = resume_command("shol", o->file, out.string());
      const Sweep sweep = run_sweep(p, record, out, resume, o->interrupt_after, o->json, io.err);
      const analysis::SholResult& r = sweep.result;
      write_shol_results(p, r, out, resume);
      const bool drawn = plot(p, r, overlays, out, o->plots, io.err);
      print_summary(p, r, out, drawn, o->json, io.out);
      report_shol_failures(r, "bladesail shol: ", io.err);
      if (r.interrupted) {
        const int code = interrupted_exit_code(sweep.signal);
        io.err << "bladesail shol: exit " << code << ": interrupted by "
               << (sweep.signal == SIGTERM ? "SIGTERM" : "SIGINT") << " after " << r.transients
               << " transients; " << record.size() << " are recorded in " << record_file.string()
               << " and every output in " << out.string()
               << " is marked incomplete. Resume with:\n  " << resume << "\n";
        return code;
      }
      if (r.failed_transients > 0 && p.failure_policy == analysis::FailurePolicy::kFail) {
        io.err << "bladesail shol: exit 1: transients failed and \"failure_policy\" is "
                  "\"fail\" (the default); set it to \"report\" to accept them as unsafe "
                  "points\n";
        return kExitFailed;
      }
      return kExitOk;
    };
  });
}

}  // namespace bladesail::cli
