// `bladesail run CASE.json --out DIR [--json]`: one transient; writes
// DIR/metrics.json and DIR/history.csv and prints the headline metrics.
#include <filesystem>
#include <ostream>

#include "analysis/simulate.hpp"
#include "cli/app.hpp"
#include "cli/commands.hpp"
#include "core/error.hpp"
#include "core/output_file.hpp"

namespace bladesail::cli {

void add_run_command(CLI::App& app, const Streams& io, Action& action) {
  struct Options {
    std::string file, out;
    bool json = false;
    int threads = 1;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "run", "One engagement/disengagement transient: DIR/metrics.json, DIR/history.csv");
  cmd->add_option("case", o->file, "Case file (kind \"case\")")->required();
  cmd->add_option("--out", o->out, "Output folder (created if missing)")->required();
  cmd->add_flag("--json", o->json, "Print metrics.json on stdout");
  cmd->add_option("--threads", o->threads, "Blades integrated in parallel")
      ->check(CLI::Range(1, 64));
  cmd->callback([&io, &action, o] {
    action = [&io, o] {
      analysis::LoadedCase lc = analysis::load_case(o->file);
      lc.solver.threads = o->threads;
      prepare_output_dir(o->out, "--out");
      for (const std::string& w : lc.warnings) io.err << "bladesail run: warning: " << w << "\n";
      const analysis::Result r = analysis::simulate(lc.rotor, lc.c, lc.solver);
      nlohmann::json metrics = r.metrics_json();
      metrics["case"] = lc.c.name;
      metrics["rotor"] = lc.rotor.name;
      metrics["warnings"] = lc.warnings;
      metrics["provenance"] = analysis::provenance_json(lc.provenance);
      const std::filesystem::path history = std::filesystem::path(o->out) / "history.csv";
      // history.csv first: metrics.json, written last, says what the folder holds.
      if (r.ok) r.history.write_csv(history);
      write_file_atomic(std::filesystem::path(o->out) / "metrics.json", metrics.dump(2) + "\n");
      // A failed run leaves no history: its rows are not results.
      std::error_code ec;
      if (!r.ok && !std::filesystem::remove(history, ec) && ec) {
        throw OutputError("cannot remove the stale " + history.string() + ": " + ec.message());
      }
      if (o->json) {
        io.out << metrics.dump(2) << "\n";
      } else {
        io.out << lc.c.name << "\n  " << r.one_line() << "\n  results: " << o->out
               << "/metrics.json" << (r.ok ? ", " + o->out + "/history.csv" : "") << "\n";
      }
      if (!r.ok) io.err << "bladesail run: " << r.failure << "\n";
      return r.ok ? kExitOk : kExitFailed;
    };
  });
}

}  // namespace bladesail::cli
