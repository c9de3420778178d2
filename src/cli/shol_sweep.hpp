// Running a SHOL sweep through its evaluation record and writing its results:
// what `bladesail shol` does in its output folder, and what a Pareto study
// does for each design whose envelope it draws (cli/pareto_shol.hpp).
//
// Conventions: `out` is the folder of one sweep; its record is out/shol.sqlite
// (optim/recorder.hpp) and its results out/shol.json, shol.csv,
// shol_envelope.csv and shol_points.csv, replaced after every pass and marked
// incomplete (with `resume`, the command line that continues the run) until
// the sweep ends.
#pragma once

#include <atomic>
#include <filesystem>
#include <iosfwd>
#include <string>

#include "analysis/shol.hpp"
#include "optim/recorder.hpp"

namespace bladesail::cli {

/// The evaluator through the record: a transient recorded under the same key
/// is reused, any other is computed and recorded as soon as it finishes.
analysis::CaseEvaluator recorded_evaluator(const analysis::SholProblem& p,
                                           optim::EvaluationRecorder& record);

/// Writes out/shol.csv, shol_envelope.csv, shol_points.csv, then shol.json
/// (last: it says whether the folder holds a complete sweep).
void write_shol_results(const analysis::SholProblem& p, const analysis::SholResult& r,
                        const std::filesystem::path& out, const std::string& resume);

/// Runs the sweep of `p` through `record`, writing the results after every
/// pass (then calling `on_pass`, if set, with them); stops (interrupted
/// result) once `cancel` (may be null) is true.
analysis::SholResult run_recorded_sweep(analysis::SholProblem& p, optim::EvaluationRecorder& record,
                                        const std::filesystem::path& out, const std::string& resume,
                                        const std::atomic<bool>* cancel,
                                        const analysis::ProgressCallback& progress,
                                        const analysis::PassCallback& on_pass = {});

/// Lists the failed transients on err (the first 20; all are in shol.json),
/// each line prefixed by `prefix` ("bladesail shol: ").
void report_shol_failures(const analysis::SholResult& r, const std::string& prefix,
                          std::ostream& err);

}  // namespace bladesail::cli
