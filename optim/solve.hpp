// Runs a design study: StudyOptions in, StudySummary out (the shape of Ceres'
// Solve). solve() evaluates the baseline design, derives the constraint
// limits that refer to it, hands the driver a DriverProblem (driver.hpp) over
// the study evaluator (evaluator.hpp), and keeps every design point
// evaluated.
//
// Conventions:
//  * The baseline (Study::initial()) is always the first design point. A
//    limit `at_most_times_baseline` is that factor × the baseline's aggregate
//    (for an epigraph constraint: × the baseline's worst case, the limit of
//    every case).
//  * Constraint values the driver sees: linear constraints
//    (x_a + gap − x_b) / max(scale_a, scale_b); metric constraints
//    (value − limit) / |limit| (/ 1 when the limit is 0), so that 1 means a
//    violation as large as the limit. Epigraph terms and constraints of a
//    skipped case are filled with the largest of the other cases' (neutral:
//    they never decide the max).
//  * Design points are remembered by their exact x: a driver asking for a
//    point again gets the same values without evaluating (and no new history
//    row); with a recorder, a point of an earlier run is also not recomputed.
//  * The best design is by feasibility first, then objective (BestPoint);
//    a study whose driver stopped on a failure, an interruption or the
//    recorder still reports the best design found so far, marked by its
//    termination, never as converged.
#pragma once

#include <atomic>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "optim/driver.hpp"
#include "optim/evaluator.hpp"
#include "optim/pareto_result.hpp"
#include "optim/study.hpp"

namespace bladesail::optim {

struct StudyProgress {
  long points = 0;             ///< Design points evaluated so far.
  long max_points = 0;         ///< The driver's budget.
  std::size_t pairs_done = 0;  ///< Case evaluations finished in the current batch,
  std::size_t pairs = 0;       ///< of this many.
  std::optional<double> best;  ///< Best feasible objective so far.
  double elapsed_s = 0.0;
};

struct StudyOptions {
  int threads = 1;               ///< Case evaluations in parallel.
  std::filesystem::path record;  ///< Recorder file (DIR/study.sqlite); empty: none.
  CaseRunner runner;             ///< Empty: transient_runner() (optim/transient_runner.hpp).
  const std::atomic<bool>* cancel = nullptr;           ///< Ctrl-C: stop starting transients.
  std::function<void(const StudyProgress&)> progress;  ///< Serialized; may be empty.
};

struct StudySummary {
  DriverTermination termination = DriverTermination::kCompleted;
  std::string message;                    ///< The driver's words, or the failure.
  std::vector<PointEvaluation> history;   ///< Every distinct design point; [0] the baseline.
  std::vector<PointValue> values;         ///< As the driver saw each (same order).
  std::optional<std::size_t> best;        ///< Index into history.
  std::vector<double> constraint_limits;  ///< Per metric constraint.
  long driver_evaluations = 0;            ///< Points the driver asked for (repeats included).
  EvaluatorStatistics statistics;
  double wall_time_s = 0.0;
  /// A Pareto study's front (then `best` is the knee design).
  std::optional<ParetoResult> pareto;

  /// The driver stopped on its own criterion or finished its design, and the
  /// best design is feasible.
  bool success() const;
  const PointEvaluation& baseline() const { return history.front(); }
  /// "converged: max of max_down_tip_pct_R 14.2 (baseline 21.5), 37 design points, ..."
  std::string one_line(const Study& study) const;
  /// The human report (summary.txt): termination, the best design against the
  /// baseline, constraints and their activity, evaluations and failures.
  std::string full_report(const Study& study) const;
};

/// "max of max_down_tip_pct_R": an aggregate as reports label it (the
/// epigraph form is the max over the cases).
std::string metric_label(const MetricAggregate& m);
/// The label of the study's (first) objective.
std::string objective_label(const Study& study);
/// Every objective's label; a design variable objective "value of NAME".
std::vector<std::string> objective_labels(const Study& study);

/// A metric constraint's state at a value: "violated" (beyond the limit by
/// more than kFeasibilityTolerance of it), "active" (within 0.1 % of the
/// limit) or "inactive".
const char* constraint_status(double value, double limit);

/// Runs the study. Throws OutputError if the recorder cannot be opened or
/// written; InputError from the runner's set-up. Never throws for a failing
/// transient (the failure policy and the summary say what happened).
StudySummary solve(const Study& study, const StudyOptions& options);

}  // namespace bladesail::optim
