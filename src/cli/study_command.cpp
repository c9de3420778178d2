// `bladesail study STUDY.json --out DIR [--resume [--force]] [--threads N]
// [--json]`: runs a design study (optim/solve.hpp) and writes its outputs
// (optim/study_outputs.hpp) in DIR: optimum.json, optimum_rotor.json,
// optimum_case.json, history.csv, cases.csv, summary.txt, the gnuplot
// scripts and, where gnuplot is present, convergence.svg and cases.svg; a
// Pareto study also pareto.csv, pareto.json, pareto.gp and pareto.svg, and,
// when its file gives "pareto": {"shol": FILE}, the SHOL envelopes of its
// baseline, knee and extreme designs (cli/pareto_shol.hpp: DIR/pareto_shol/,
// pareto_shol.gp, pareto_shol.svg; exit 1 if one cannot be computed).
//
// Every case evaluation is recorded in DIR/study.sqlite as it finishes, and
// DIR/study_definition.json holds the completed study it belongs to. Without
// --resume an existing record is refused; with it, recorded evaluations are
// reused and the driver replays to where it stopped (deterministic drivers,
// seeded random numbers), so a study killed at any moment (even SIGKILL)
// resumes to the same answer. A resume whose study file (as completed) or
// program version differs from the record's is refused unless --force (then
// the evaluations whose inputs match are still reused: a record never
// matches inputs it was not made for).
//
// SIGINT/SIGTERM: no new transient starts, running ones finish and are
// recorded, the outputs are written marked incomplete, exit 130/143.
// Exit 0: the driver converged, finished its design, or spent its budget
// with a feasible best design; 1: a failure (failure policy abort, solver
// failure, no feasible design); 2: bad input (an invalid design point
// included). The hidden --interrupt-after N raises SIGINT after N finished
// case evaluations (a test hook).

#include <chrono>
#include <csignal>
#include <filesystem>
#include <iomanip>
#include <memory>
#include <optional>
#include <ostream>
#include <sstream>
#include <string>

#include "cli/app.hpp"
#include "cli/commands.hpp"
#include "cli/long_run.hpp"
#include "cli/pareto_shol.hpp"
#include "cli/progress_line.hpp"
#include "core/content_hash.hpp"
#include "core/error.hpp"
#include "core/json_file.hpp"
#include "core/output_file.hpp"
#include "core/version.hpp"
#include "optim/solve.hpp"
#include "optim/study_outputs.hpp"
#include "report/gnuplot.hpp"

namespace bladesail::cli {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct Options {
  std::string file, out;
  bool json = false, resume = false, force = false;
  int threads = 1;
  long interrupt_after = 0;
};

/// What DIR/study_definition.json holds: the study as completed and the program version.
json definition_of(const optim::Study& study) {
  return {{"bladesail_version", program_version()},
          {"study_file", fs::absolute(study.file).lexically_normal().string()},
          {"study_hash", content_hash(study.document.dump())},
          {"study", study.document}};
}

/// Checks a resume against the definition recorded in DIR, then writes ours.
void check_definition(const optim::Study& study, const Options& o, std::ostream& err) {
  const fs::path file = fs::path(o.out) / "study_definition.json";
  const json ours = definition_of(study);
  std::error_code ec;
  if (o.resume && fs::exists(file, ec)) {
    const json theirs = read_json_input(file).value;
    std::string differs;
    if (theirs.value("bladesail_version", "") != ours["bladesail_version"]) {
      differs = "it was made by bladesail " + theirs.value("bladesail_version", "?") +
                ", this is " + program_version();
    } else if (theirs.value("study_hash", "") != ours["study_hash"]) {
      differs = "the study file has changed since (" + theirs.value("study_file", "?") + ")";
    }
    if (!differs.empty() && !o.force) {
      throw InputError(file.string(), "",
                       "the record in this folder belongs to another study: " + differs +
                           "; pass --force to resume anyway (evaluations of identical inputs "
                           "are reused, others computed), or choose another --out folder");
    }
    if (!differs.empty()) err << "bladesail study: --force: " << differs << "\n";
  }
  write_file_atomic(file, ours.dump(1) + "\n");
}

/// The progress line on a terminal (design points, case evaluations, best,
/// elapsed, time left within the budget) and the test hook's counter.
std::function<void(const optim::StudyProgress&)> progress_line(ProgressLine& line,
                                                               long interrupt_after,
                                                               std::shared_ptr<long> finished) {
  return [&line, interrupt_after, finished](const optim::StudyProgress& p) {
    if (line.enabled()) {
      std::ostringstream text;
      text << "design point " << p.points + 1 << "/" << p.max_points << ", cases " << p.pairs_done
           << "/" << p.pairs << ", best " << (p.best ? std::to_string(*p.best) : std::string("-"));
      const double batch = p.pairs ? static_cast<double>(p.pairs_done) / p.pairs : 0.0;
      line.update(text.str(), (static_cast<double>(p.points) + batch) / p.max_points);
    }
    if (++*finished == interrupt_after) std::raise(SIGINT);
  };
}

int exit_code(const optim::StudySummary& s) {
  if (s.success()) return kExitOk;
  for (const optim::PointEvaluation& p : s.history) {
    if (p.invalid_design && !p.ok) return kExitBadInput;  // the study asked for it
  }
  return kExitFailed;
}

/// The SHOL envelopes of a Pareto study's designs, after a successful study
/// with a front whose file asks for them (cli/pareto_shol.hpp); the same
/// interrupt token and test-hook counter as the study (`finished` counts the
/// study's case evaluations, then the SHOL transients).
std::optional<ParetoSholOutcome> pareto_shol_phase(const optim::Study& study,
                                                   const optim::StudySummary& s, const Options& o,
                                                   const InterruptHandlers& h,
                                                   const std::shared_ptr<long>& finished,
                                                   ProgressLine& line, std::ostream& err) {
  if (!study.pareto_shol || !s.success() || !s.pareto || s.pareto->front.empty()) return {};
  ParetoSholOptions options;
  options.threads = o.threads;
  options.resume = resume_command("study", o.file, o.out);
  options.cancel = h.token();
  const long interrupt_after = o.interrupt_after;
  options.progress = [&line, interrupt_after, finished](const std::string& design, int done,
                                                        int total, const std::string& pass) {
    line.update("SHOL of " + design + ": " + pass + " pass, " + std::to_string(done) + "/" +
                    std::to_string(total) + " transients",
                static_cast<double>(done) / total, done == total);
    if (done == total) line.begin_phase();  // the next pass starts
    if (++*finished == interrupt_after) std::raise(SIGINT);
  };
  std::optional<ParetoSholOutcome> outcome = run_pareto_shol(study, s, o.out, options, err);
  line.clear();
  return outcome;
}

void print_outcome(const optim::Study& study, const optim::StudySummary& s, const fs::path& out,
                   bool drawn, const std::optional<ParetoSholOutcome>& shol, std::ostream& os,
                   std::ostream& err) {
  os << study.name << "\n  " << s.one_line(study) << "\n"
     << "  results: " << (out / "optimum.json").string() << ", " << (out / "summary.txt").string()
     << ", " << (out / "history.csv").string() << "\n";
  if (s.pareto) {
    os << "  front: " << s.pareto->front.size() << " designs in " << (out / "pareto.csv").string()
       << ", " << (out / "pareto.json").string() << "\n";
  }
  os << "  plots: " << (out / "convergence.svg").string() << ", " << (out / "cases.svg").string()
     << (s.pareto ? ", " + (out / "pareto.svg").string() : "") << (drawn ? "" : " (not drawn)")
     << "\n";
  if (shol) {
    os << "  SHOL envelopes: " << shol->folders.size() << " designs in "
       << (out / "pareto_shol").string() << (shol->interrupted ? " (incomplete)" : "") << "\n"
       << "  SHOL plot: " << (out / "pareto_shol.svg").string()
       << (shol->drawn ? "" : " (not drawn)") << " from " << (out / "pareto_shol.gp").string()
       << "\n";
  }
  if (s.success()) return;
  err << "bladesail study: exit " << exit_code(s) << ": " << optim::termination_name(s.termination)
      << (s.message.empty() ? "" : ": " + s.message);
  if (s.best && !s.values[*s.best].feasible()) err << " (no feasible design found)";
  err << "\n";
}

int run_study(const Options& o, const Streams& io) {
  const optim::Study study = optim::load_study(o.file);
  const fs::path out = o.out;
  const fs::path record = out / "study.sqlite";
  check_record(record, o.resume, "study", "study", io.err);
  if (study.pareto_shol) check_pareto_shol_folder(out, o.resume);
  prepare_output_dir(out, "--out");
  check_definition(study, o, io.err);
  std::vector<fs::path> stale{
      out / "convergence.svg",   out / "cases.svg",  out / "convergence_gnuplot.log",
      out / "cases_gnuplot.log", out / "pareto.csv", out / "pareto.json",
      out / "pareto.gp",         out / "pareto.svg", out / "pareto_gnuplot.log"};
  for (const fs::path& f : stale_pareto_shol_files(out)) stale.push_back(f);
  remove_stale_files(stale);
  const InterruptHandlers handlers;
  optim::StudyOptions options;
  options.threads = o.threads;
  options.record = record;
  options.cancel = handlers.token();
  ProgressLine line(io.err, "study", ProgressLine::wanted(io.err, o.json));
  const auto finished = std::make_shared<long>(0);
  if (line.enabled() || o.interrupt_after > 0)
    options.progress = progress_line(line, o.interrupt_after, finished);
  const optim::StudySummary s = optim::solve(study, options);
  line.clear();
  const bool interrupted = s.termination == optim::DriverTermination::kInterrupted;
  const std::string resume = resume_command("study", o.file, o.out);
  const std::string note = interrupted ? "INCOMPLETE: interrupted; resume with " + resume : "";
  optim::write_study_outputs(study, s, out, note);
  const bool drawn =
      s.best && report::draw_plot(out, "convergence.gp", "convergence.svg", "study", io.err) &&
      report::draw_plot(out, "cases.gp", "cases.svg", "study", io.err) &&
      (!s.pareto || report::draw_plot(out, "pareto.gp", "pareto.svg", "study", io.err));
  const std::optional<ParetoSholOutcome> shol =
      pareto_shol_phase(study, s, o, handlers, finished, line, io.err);
  if (o.json) {
    io.out << optim::optimum_json(study, s).dump(2) << "\n";
  } else {
    print_outcome(study, s, out, drawn, shol, io.out, io.err);
  }
  if (shol && shol->interrupted) {
    const int code = interrupted_exit_code(handlers.signal());
    io.err << "bladesail study: exit " << code
           << ": interrupted during the SHOL sweeps; the study's results are complete, every "
              "finished SHOL transient is recorded in "
           << (out / "pareto_shol").string() << ". Resume with:\n  " << resume << "\n";
    return code;
  }
  if (shol && shol->failed && s.success()) {
    io.err << "bladesail study: exit 1: the SHOL envelope of a design could not be computed "
              "(see above); the study's results are complete\n";
    return kExitFailed;
  }
  if (interrupted) {
    const int code = interrupted_exit_code(handlers.signal());
    io.err << "bladesail study: exit " << code << ": interrupted after " << s.history.size()
           << " design points; every finished case evaluation is recorded in " << record.string()
           << ". Resume with:\n  " << resume << "\n";
    return code;
  }
  return exit_code(s);
}

}  // namespace

void add_study_command(CLI::App& app, const Streams& io, Action& action) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd =
      app.add_subcommand("study",
                         "Design study (optimization or design of experiments): DIR/optimum.json, "
                         "history.csv, summary.txt, plots");
  cmd->add_option("study", o->file, "Study file (kind \"study\")")->required();
  cmd->add_option("--out", o->out, "Output folder (created if missing)")->required();
  cmd->add_flag("--json", o->json, "Print optimum.json on stdout");
  cmd->add_option("--threads", o->threads, "Transients run in parallel")->check(CLI::Range(1, 256));
  cmd->add_flag("--resume", o->resume,
                "Continue the study recorded in DIR/study.sqlite: recorded evaluations are "
                "reused, the rest computed");
  cmd->add_flag("--force", o->force,
                "With --resume: accept a record made by another version or study file");
  cmd->add_option("--interrupt-after", o->interrupt_after,
                  "Test hook: raise SIGINT after N finished case evaluations")
      ->check(CLI::PositiveNumber)
      ->group("");  // hidden
  cmd->callback([&io, &action, o] { action = [&io, o] { return run_study(*o, io); }; });
}

}  // namespace bladesail::cli
