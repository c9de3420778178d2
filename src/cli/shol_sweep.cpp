#include "cli/shol_sweep.hpp"

#include <chrono>
#include <optional>
#include <ostream>
#include <vector>

#include "core/error.hpp"
#include "core/output_file.hpp"

namespace bladesail::cli {

namespace fs = std::filesystem;

analysis::CaseEvaluator recorded_evaluator(const analysis::SholProblem& p,
                                           optim::EvaluationRecorder& record) {
  return [&p, &record](const analysis::SholCase& c) {
    const std::string key = optim::evaluation_key(p.transient_inputs(c));
    if (const std::optional<optim::RecordedEvaluation> e = record.lookup(key)) {
      analysis::CaseMeasures m;
      try {
        m = analysis::measures_from_json(e->payload);
      } catch (const ComputationError& error) {
        throw OutputError(record.file().string() + ": the transient recorded under " + key +
                          " cannot be read (" + error.what() +
                          "); move the file away to start over");
      }
      m.reused = true;
      return m;
    }
    const auto start = std::chrono::steady_clock::now();
    analysis::CaseMeasures m = p.evaluate(c);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    record.record({key,
                   m.ok ? optim::EvaluationStatus::kCompleted : optim::EvaluationStatus::kFailed,
                   m.ok ? "" : m.failure, analysis::measures_json(m), seconds});
    return m;
  };
}

void write_shol_results(const analysis::SholProblem& p, const analysis::SholResult& r,
                        const fs::path& out, const std::string& resume) {
  analysis::write_shol_csv(r, out / "shol.csv", resume);
  analysis::write_shol_envelope_csv(r, out / "shol_envelope.csv", resume);
  analysis::write_shol_points_csv(r, out / "shol_points.csv", resume);
  nlohmann::json doc = analysis::shol_json(p, r);
  doc["record"] = "shol.sqlite";
  if (!r.complete) doc["resume_command"] = resume;
  write_file_atomic(out / "shol.json", doc.dump(1) + "\n");
}

analysis::SholResult run_recorded_sweep(analysis::SholProblem& p, optim::EvaluationRecorder& record,
                                        const fs::path& out, const std::string& resume,
                                        const std::atomic<bool>* cancel,
                                        const analysis::ProgressCallback& progress,
                                        const analysis::PassCallback& on_pass) {
  p.search.cancel = cancel;
  analysis::SholResult r;
  try {
    r = analysis::run_shol(
        p.search, p.criteria, recorded_evaluator(p, record),
        [&p, &out, &resume, &on_pass](const analysis::SholResult& partial) {
          write_shol_results(p, partial, out, resume);
          if (on_pass) on_pass(partial);
        },
        progress);
  } catch (...) {
    p.search.cancel = nullptr;
    throw;
  }
  p.search.cancel = nullptr;
  return r;
}

void report_shol_failures(const analysis::SholResult& r, const std::string& prefix,
                          std::ostream& err) {
  const std::vector<analysis::SholFailure> failures = analysis::failures_of(r);
  if (failures.empty()) return;
  err << prefix << failures.size() << " transient(s) failed and were counted unsafe:\n";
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

}  // namespace bladesail::cli
