#include "cli/pareto_shol.hpp"

#include <algorithm>
#include <ostream>

#include "cli/long_run.hpp"
#include "cli/shol_sweep.hpp"
#include "core/error.hpp"
#include "core/output_file.hpp"
#include "optim/pareto_shol.hpp"
#include "optim/recorder.hpp"
#include "report/gnuplot.hpp"

namespace bladesail::cli {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr const char* kPrefix = "bladesail study: ";

/// Writes the design's rotor and SHOL definition into `folder` (ready to run
/// with `bladesail shol`) and loads that definition as `bladesail shol` would.
analysis::SholProblem prepare_design(const optim::Study& study, const optim::StudySummary& s,
                                     const optim::SholDesign& d, const json& shol_template,
                                     const fs::path& folder) {
  const optim::DesignPoint point = optim::patch(study, s.history[d.design_point].x);
  // Data paths absolute, as optimum_rotor.json (optim/study_outputs.hpp).
  write_file_atomic(folder / "design_rotor.json",
                    optim::with_absolute_paths(point.rotor, optim::Document::kRotor,
                                               study.rotor_file.parent_path())
                            .dump(2) +
                        "\n");
  const json doc = optim::design_shol(study, shol_template, point.x, "design_rotor.json", d.label);
  write_file_atomic(folder / "design_shol.json", doc.dump(2) + "\n");
  return analysis::load_shol(folder / "design_shol.json");
}

/// What one design's sweep ended with.
struct DesignSweep {
  analysis::EnvelopeCurve curve;
  double max_speed_kt = 0.0;
  bool interrupted = false;
  bool failed = false;
};

/// Sweeps one design through its record in `folder` and writes its results.
DesignSweep sweep_design(analysis::SholProblem& p, const optim::SholDesign& d,
                         const fs::path& folder, const ParetoSholOptions& o, std::ostream& err) {
  p.search.threads = o.threads;
  for (const std::string& w : p.warnings) {
    err << kPrefix << "SHOL of " << d.label << ": warning: " << w << "\n";
  }
  optim::EvaluationRecorder record(folder / "shol.sqlite");
  analysis::ProgressCallback progress;
  if (o.progress) {
    progress = [&o, &d](int done, int total, const std::string& pass) {
      o.progress(d.folder, done, total, pass);
    };
  }
  const analysis::SholResult r =
      run_recorded_sweep(p, record, folder, o.resume, o.cancel, progress);
  write_shol_results(p, r, folder, o.resume);
  report_shol_failures(r, std::string(kPrefix) + "SHOL of " + d.label + ": ", err);
  DesignSweep out;
  out.curve = {r.complete ? d.label : d.label + " (incomplete)",
               "pareto_shol/" + d.folder + "/shol_envelope.csv"};
  out.max_speed_kt = p.search.max_speed_kt;
  out.interrupted = r.interrupted;
  if (r.failed_transients > 0 && p.failure_policy == analysis::FailurePolicy::kFail) {
    err << kPrefix << "SHOL of " << d.label << ": " << r.failed_transients
        << " transient(s) failed and the SHOL's \"failure_policy\" is \"fail\" (the default); "
           "set it to \"report\" to accept them as unsafe points\n";
    out.failed = true;
  }
  return out;
}

}  // namespace

void check_pareto_shol_folder(const fs::path& out, bool resume) {
  // The study's own record is checked first (check_record): this catches a
  // folder whose study.sqlite was removed while its SHOL records remain.
  std::error_code ec;
  if (!resume && fs::exists(fs::symlink_status(out / "pareto_shol", ec))) {
    throw InputError((out / "pareto_shol").string(), "",
                     "holds the SHOL sweeps of an earlier study in this folder: pass --resume "
                     "to continue it (transients of the same inputs are reused, others "
                     "computed), or choose another --out folder");
  }
}

std::vector<fs::path> stale_pareto_shol_files(const fs::path& out) {
  return {out / "pareto_shol.gp", out / "pareto_shol.svg", out / "pareto_shol_gnuplot.log"};
}

ParetoSholOutcome run_pareto_shol(const optim::Study& study, const optim::StudySummary& s,
                                  const fs::path& out, const ParetoSholOptions& o,
                                  std::ostream& err) {
  ParetoSholOutcome outcome;
  const std::vector<optim::SholDesign> designs = optim::pareto_shol_designs(study, s);
  if (designs.empty() || !study.pareto_shol) return outcome;
  json shol_template;
  try {
    shol_template = optim::shol_template(study);  // checked at load; the file may have changed
  } catch (const InputError& e) {
    err << kPrefix << "no SHOL envelopes: " << e.what() << "\n";
    outcome.failed = true;
    return outcome;
  }
  std::vector<analysis::EnvelopeCurve> curves;
  double max_speed_kt = 0.0;
  for (const optim::SholDesign& d : designs) {
    if (o.cancel && o.cancel->load()) {
      outcome.interrupted = true;
      break;
    }
    const fs::path folder = out / "pareto_shol" / d.folder;
    prepare_output_dir(folder, "--out");
    outcome.folders.push_back(folder.string());
    analysis::SholProblem p;
    try {
      p = prepare_design(study, s, d, shol_template, folder);
    } catch (const InputError& e) {
      err << kPrefix << "the SHOL of " << d.label << " cannot be run: " << e.what() << "\n";
      outcome.failed = true;
      continue;
    }
    const DesignSweep sweep = sweep_design(p, d, folder, o, err);
    curves.push_back(sweep.curve);
    max_speed_kt = std::max(max_speed_kt, sweep.max_speed_kt);
    outcome.failed = outcome.failed || sweep.failed;
    if (sweep.interrupted) {
      outcome.interrupted = true;
      break;
    }
  }
  const std::string title =
      study.name + ": SHOL envelopes" + (outcome.interrupted ? " (incomplete)" : "");
  write_file_atomic(out / "pareto_shol.gp", analysis::shol_overlay_gnuplot_script(
                                                title, "pareto_shol.gp", "pareto_shol.svg",
                                                max_speed_kt > 0.0 ? max_speed_kt : 60.0, curves));
  outcome.drawn = report::draw_plot(out, "pareto_shol.gp", "pareto_shol.svg", "study", err);
  return outcome;
}

}  // namespace bladesail::cli
