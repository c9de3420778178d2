// `bladesail shol SHOL.json --out DIR [--json] [--threads N] [--compare DIR...]`:
// the ship/helicopter operating limit envelope. Writes DIR/shol.json,
// DIR/shol.csv, DIR/shol_envelope.csv, DIR/shol_points.csv after every pass
// (finished work is never lost), then DIR/shol.gp and DIR/shol.svg (drawn by
// gnuplot from the script, which a user can edit and re-run in DIR).
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <ostream>

#include "analysis/shol.hpp"
#include "cli/app.hpp"
#include "cli/commands.hpp"
#include "core/json_file.hpp"

namespace bladesail::cli {

namespace {

namespace fs = std::filesystem;

void write_results(const analysis::SholProblem& p, const analysis::SholResult& r,
                   const fs::path& out) {
  // Write to a temporary name and rename, so an interrupted write never
  // replaces good results with a truncated file.
  const fs::path tmp = out / "shol.json.tmp";
  std::ofstream(tmp) << analysis::shol_json(p, r).dump(1) << "\n";
  fs::rename(tmp, out / "shol.json");
  analysis::write_shol_csv(r, out / "shol.csv");
  analysis::write_shol_envelope_csv(r, out / "shol_envelope.csv");
  analysis::write_shol_points_csv(r, out / "shol_points.csv");
}

std::string label_of(const fs::path& folder) {
  try {
    const nlohmann::json j = read_json_file(folder / "shol.json");
    if (j.contains("name") && j["name"].is_string()) return j["name"];
  } catch (const std::exception&) {
  }
  return folder.filename().string();
}

/// Draws DIR/shol.svg; false (with a note on err) if gnuplot is missing or fails.
bool draw(const fs::path& out, std::ostream& err) {
  const std::string cmd = "cd '" + out.string() + "' && gnuplot shol.gp 2> shol_gnuplot.log";
  if (std::system(cmd.c_str()) != 0) {
    err << "bladesail shol: gnuplot could not draw the plot (see " << (out / "shol_gnuplot.log")
        << "; install gnuplot-nox, then run `gnuplot shol.gp` in " << out << ")\n";
    return false;
  }
  std::error_code ec;
  if (fs::file_size(out / "shol_gnuplot.log", ec) == 0) fs::remove(out / "shol_gnuplot.log", ec);
  return true;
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
      const fs::path out = o->out;
      fs::create_directories(out);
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
      std::vector<analysis::PlotOverlay> overlays;
      for (const std::string& c : o->compare) overlays.push_back({label_of(c), c});
      std::ofstream(out / "shol.gp")
          << analysis::shol_gnuplot_script(p.name, p.search.max_speed_kt, overlays);
      const bool drawn = draw(out, io.err);
      if (o->json) {
        io.out << analysis::shol_json(p, r)["envelope"].dump(2) << "\n";
      } else {
        io.out << p.name << "\n" << std::fixed << std::setprecision(1);
        for (const analysis::SholDirection& d : r.directions) {
          io.out << "  " << std::setw(5) << d.direction_deg << " deg: " << std::setw(5)
                 << d.limit_kt << " kt  (" << d.governing << ")\n";
        }
        io.out << "  " << r.transients << " transients (" << r.failed_transients << " failed), "
               << r.passes << " passes, " << std::setprecision(1) << r.wall_time_s << " s\n"
               << "  results: " << (out / "shol.json").string() << ", "
               << (out / "shol.csv").string() << "\n"
               << "  plot: " << (out / "shol.svg").string() << (drawn ? "" : " (not drawn)")
               << " from " << (out / "shol.gp").string() << "\n";
      }
      if (r.failed_transients > 0) {
        io.err << "bladesail shol: " << r.failed_transients
               << " transient(s) failed and were counted unsafe (reasons in shol.json)\n";
      }
      return kExitOk;
    };
  });
}

}  // namespace bladesail::cli
