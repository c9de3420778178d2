// `bladesail shol SHOL.json --out DIR [--json] [--threads N] [--compare DIR...]`:
// the ship/helicopter operating limit envelope. Writes DIR/shol.json,
// DIR/shol.csv, DIR/shol_envelope.csv, DIR/shol_points.csv after every pass
// (finished work is never lost; each file replaced atomically), then
// DIR/shol_compare_K.csv (the --compare envelopes), DIR/shol.gp and
// DIR/shol.svg (drawn by gnuplot from the script, which a user can edit and
// re-run in DIR). Exit 1 when transients failed and the failure policy is
// "fail" (the default).
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <ostream>

#include "analysis/shol.hpp"
#include "cli/app.hpp"
#include "cli/commands.hpp"
#include "core/error.hpp"
#include "core/output_file.hpp"
#include "core/process.hpp"

namespace bladesail::cli {

namespace {

namespace fs = std::filesystem;

void write_results(const analysis::SholProblem& p, const analysis::SholResult& r,
                   const fs::path& out) {
  // shol.json last: it says whether the folder holds a complete sweep.
  analysis::write_shol_csv(r, out / "shol.csv");
  analysis::write_shol_envelope_csv(r, out / "shol_envelope.csv");
  analysis::write_shol_points_csv(r, out / "shol_points.csv");
  write_file_atomic(out / "shol.json", analysis::shol_json(p, r).dump(1) + "\n");
}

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
  for (const fs::path& f : stale) {
    if (!fs::remove(f, ec) && ec) {
      throw OutputError("cannot remove the stale " + f.string() + ": " + ec.message());
    }
  }
}

/// Draws DIR/shol.svg with gnuplot (no shell: argument vector, DIR as working
/// directory); false, with a note on err and no shol.svg left, if it cannot.
bool draw(const fs::path& out, std::ostream& err) {
  const ProcessResult r = run_process({"gnuplot", {"shol.gp"}, out, {}, "shol_gnuplot.log"});
  std::error_code ec;
  const bool log_empty = fs::file_size(out / "shol_gnuplot.log", ec) == 0 && !ec;
  if (log_empty) fs::remove(out / "shol_gnuplot.log", ec);
  if (r.succeeded()) return true;
  fs::remove(out / "shol.svg", ec);  // a partial plot is no plot
  err << "bladesail shol: gnuplot could not draw the plot: " << r.describe();
  if (!log_empty) err << " (see " << (out / "shol_gnuplot.log").string() << ")";
  err << "; install gnuplot-nox, then run `gnuplot shol.gp` in " << out.string() << "\n";
  return false;
}

/// Writes the overlays and DIR/shol.gp, then draws DIR/shol.svg.
bool plot(const analysis::SholProblem& p, const std::vector<analysis::PlotOverlay>& overlays,
          const fs::path& out, std::ostream& err) {
  for (std::size_t k = 0; k < overlays.size(); ++k) {
    analysis::write_overlay_csv(overlays[k], out / analysis::overlay_file_name(k));
  }
  write_file_atomic(out / "shol.gp",
                    analysis::shol_gnuplot_script(p.name, p.search.max_speed_kt, overlays));
  return draw(out, err);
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
       << " kt  (" << d.governing << ")\n";
  }
  os << "  " << r.transients << " transients (" << r.failed_transients << " failed), " << r.passes
     << " passes, " << std::setprecision(1) << r.wall_time_s << " s\n"
     << "  results: " << (out / "shol.json").string() << ", " << (out / "shol.csv").string() << "\n"
     << "  plot: " << (out / "shol.svg").string() << (drawn ? "" : " (not drawn)") << " from "
     << (out / "shol.gp").string() << "\n";
}

/// Lists the failed transients on err (the first 20; all are in shol.json).
void report_failures(const analysis::SholResult& r, std::ostream& err) {
  const std::vector<analysis::SholFailure> failures = analysis::failures_of(r);
  if (failures.empty()) return;
  err << "bladesail shol: " << failures.size() << " transient(s) failed and were counted unsafe:\n";
  constexpr std::size_t kShown = 20;
  for (std::size_t i = 0; i < failures.size() && i < kShown; ++i) {
    const analysis::SholFailure& f = failures[i];
    err << "  " << f.direction_deg << " deg, " << f.speed_kt << " kt, initial azimuth "
        << f.initial_azimuth_deg << " deg, seed " << f.seed << ": " << f.reason << "\n";
  }
  if (failures.size() > kShown) {
    err << "  ... and " << failures.size() - kShown << " more (shol.json /failures)\n";
  }
}

}  // namespace

void add_shol_command(CLI::App& app, const Streams& io, Action& action) {
  struct Options {
    std::string file, out;
    bool json = false;
    int threads = 1;
    std::vector<std::string> compare;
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
  cmd->callback([&io, &action, o] {
    action = [&io, o] {
      analysis::SholProblem p = analysis::load_shol(o->file);
      p.search.threads = o->threads;
      for (const std::string& w : p.warnings) io.err << "bladesail shol: warning: " << w << "\n";
      // Every input, and the output folder, checked before any computation.
      std::vector<analysis::PlotOverlay> overlays;
      for (const std::string& c : o->compare) overlays.push_back(analysis::read_plot_overlay(c));
      const fs::path out = o->out;
      prepare_output_dir(out, "--out");
      remove_stale_plot(out);
      const bool tty = &io.err == &std::cerr && isatty(fileno(stderr));
      const analysis::ProgressCallback progress = [&io, tty](int done, int total,
                                                             const std::string& pass) {
        if (!tty) return;
        io.err << "\rbladesail shol: " << pass << ": " << done << "/" << total << " transients"
               << (done == total ? "\n" : "") << std::flush;
      };
      const analysis::SholResult r = analysis::run_shol(
          p.search, p.criteria, [&p](const analysis::SholCase& c) { return p.evaluate(c); },
          [&p, &out](const analysis::SholResult& partial) { write_results(p, partial, out); },
          progress);
      write_results(p, r, out);
      const bool drawn = plot(p, overlays, out, io.err);
      print_summary(p, r, out, drawn, o->json, io.out);
      report_failures(r, io.err);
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
