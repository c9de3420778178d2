// The study evaluator: maps a batch of design points to their per-case runs
// and aggregates, in parallel, through the evaluation recorder and the
// study's failure policy. It is the only part of the engine that runs
// transients; drivers see its results through optim/solve.cpp.
//
// Conventions:
//  * A design point x (variable units) is patched into the base documents
//    (patch(), study.hpp); each of its (point, case) pairs is one *case
//    evaluation*: the CaseRunner prepares it (reading nothing from disk that a
//    previous evaluation has read, when the runner caches) and runs it.
//  * Every case evaluation is recorded as it finishes (EvaluationRecorder,
//    one transaction) under evaluation_key() of {"rotor": patched rotor,
//    "case": patched case (solver block included), "dependencies": the
//    runner's dependencies (data-file content hashes)}, its payload the
//    design point (by variable name), the case id, the attempt and the run's
//    metrics document. An evaluation whose
//    key is in the record is not run again: its stored result is used
//    (CaseOutcome::reused), so a resumed study recomputes nothing.
//  * Failure policy (study.hpp FailurePolicy), per case: a run that fails
//    (diverging transient, data that cannot serve the wind, a metric absent
//    from its results) is retried with azimuth_step_deg and max_time_step_s
//    halved (retry; each attempt recorded), then penalized (every metric of
//    the case = the policy's value), skipped (left out of the aggregates),
//    or aborts: the design point fails (PointEvaluation::ok false) with the
//    case id and the reason. A point whose every case is skipped fails too.
//    A design point that patch() refuses (a cross-field rule of the rotor or
//    case schema) is an *invalid design*: it fails under every policy but
//    penalize (then every case is penalized), with the variable and pointer.
//  * Parallelism: the (point, case) pairs of a batch run on `threads` OpenMP
//    threads, dynamic schedule, each transient single-threaded; results are
//    stored by index, so they do not depend on the thread count.
//  * Cancellation: once *cancel is true, no new pair starts; the points of
//    the batch with unrun pairs come back with ok = false and interrupted.
//  * An OutputError of the recorder (disk full) stops the batch like a
//    cancellation and is rethrown after the parallel region: a result that
//    cannot be recorded is never passed off as a failure or a success.
#pragma once

#include <atomic>
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "optim/recorder.hpp"
#include "optim/study.hpp"

namespace bladesail::optim {

/// One transient's result as a study sees it.
struct CaseRun {
  bool ok = true;
  std::string failure;     ///< Why the run failed, where and when.
  nlohmann::json metrics;  ///< The run's metrics.json document (completed runs).
};

/// A case ready to run.
struct PreparedCase {
  /// What the result depends on beyond the two documents (e.g. the content
  /// hashes of the data files they name): part of the record key.
  nlohmann::json dependencies;
  std::function<CaseRun()> run;
};

/// Prepares a (patched rotor, patched case) pair. Thread-safe. May throw
/// InputError (the data cannot serve the case): a failed case.
using CaseRunner =
    std::function<PreparedCase(const nlohmann::json& rotor, const nlohmann::json& case_document)>;

enum class CaseStatus { kCompleted, kFailed, kPenalized, kSkipped, kNotRun };
/// "completed", "failed", "penalized", "skipped", "not_run".
const char* case_status_name(CaseStatus s);

/// What happened to one case of a design point.
struct CaseOutcome {
  CaseStatus status = CaseStatus::kNotRun;
  std::string failure;  ///< The last attempt's reason (empty when completed).
  int attempts = 0;     ///< Runs, retries included (recorded ones too).
  int reused = 0;       ///< Attempts taken from the record.
  int failed_attempts = 0;
  double wall_time_s = 0.0;  ///< Of every attempt (reused ones as recorded).
  double run_time_s = 0.0;   ///< Of the attempts run now.
  nlohmann::json metrics;    ///< kCompleted: the metrics document; otherwise null.
  /// The case's value of every metric the study names (objective first, then
  /// each metric constraint's); empty for a failed or skipped case.
  std::vector<double> values;
};

/// One design point evaluated.
struct PointEvaluation {
  std::vector<double> x;
  bool ok = true;
  bool interrupted = false;        ///< Cancelled before every case ran.
  bool invalid_design = false;     ///< patch() refused the point.
  std::string failure;             ///< Why not ok: the case id and reason.
  std::vector<CaseOutcome> cases;  ///< One per Study::cases.
  /// The objective's aggregate (epigraph: the max over the cases).
  double objective = 0.0;
  /// Epigraph: one term per case used (skipped cases left out); otherwise {objective}.
  std::vector<double> objective_terms;
  /// Per metric constraint: its aggregate (epigraph: the max over the cases),
  /// and for an epigraph constraint every case's value in `constraint_terms`.
  std::vector<double> constraint_values;
  std::vector<std::vector<double>> constraint_terms;
  /// Every objective's value: {objective}, then a Pareto study's further
  /// objectives (a metric's aggregate, epigraph: the max; or the variable's value).
  std::vector<double> objectives;
  double wall_time_s = 0.0;  ///< Sum of the case runs' wall times.
};

struct EvaluatorOptions {
  int threads = 1;
  EvaluationRecorder* recorder = nullptr;  ///< May be null: nothing recorded.
  const std::atomic<bool>* cancel = nullptr;
  /// Called (serialized) after every case evaluation: finished pairs, pairs of the batch.
  std::function<void(std::size_t, std::size_t)> progress;
};

/// Counts over the evaluator's life.
struct EvaluatorStatistics {
  long case_runs = 0;       ///< Transients run.
  long reused_runs = 0;     ///< Taken from the record.
  long failed_runs = 0;     ///< Attempts (run or reused) that failed.
  double run_time_s = 0.0;  ///< Wall time inside CaseRunner runs (summed over threads).
};

class StudyEvaluator {
 public:
  StudyEvaluator(const Study& study, CaseRunner runner, EvaluatorOptions options);

  /// Evaluates every point (variable units), in parallel; results in order.
  /// Throws OutputError if the recorder cannot write.
  std::vector<PointEvaluation> evaluate(const std::vector<std::vector<double>>& xs);

  const EvaluatorStatistics& statistics() const { return statistics_; }

  struct Pair;  ///< One (design point, case) of a batch (evaluator.cpp).

 private:
  void run_pair(Pair& pair);
  void finish_point(PointEvaluation& p) const;

  const Study& study_;
  CaseRunner runner_;
  EvaluatorOptions options_;
  EvaluatorStatistics statistics_;
};

/// The names of the metrics a study reads from each case, in the order of
/// CaseOutcome::values: the objective's, then each metric constraint's, then
/// each further objective's that is a metric (a Pareto study's).
std::vector<std::string> study_metric_names(const Study& study);

}  // namespace bladesail::optim
