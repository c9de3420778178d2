// Regression of optimal settings: a design study (optim/study.hpp) run again
// and its optimum compared with a stored baseline (optim/regression_schema.hpp,
// docs/regression.md), the way OpenFAST's regression tests compare output
// channels with gold-standard results.
//
// Conventions:
//  * Tolerance rule: a value passes iff now and stored are finite and
//    |now − stored| ≤ rel × |stored| + abs_over_range × range, where range is
//    the design variable's bound range (upper − lower in the study) or, for
//    the objective, the baseline's objective_range (what the study gained
//    from its initial design when recorded). NaN and ±inf always fail.
//    "Baseline" here is the recorded optimum, not the study's initial
//    design (which solve.hpp calls the baseline design).
//  * The rows: one per design variable (study order), then "objective"; now
//    is the best design of the re-run (StudySummary::best).
//  * A regression passes only when the baseline exists, was recorded with the
//    study's algorithm and seed, the re-run *converged* (an optimizer's own
//    stop criterion, or a completed design of experiments) with a feasible
//    best design, and every row passes. This is stricter than
//    StudySummary::success(): a spent budget (max_evaluations,
//    max_wall_time_s) says nothing about where the optimum is, so it fails.
//  * Nothing here writes a file except write_regression() (atomically); the
//    comparison functions are pure.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "optim/regression_schema.hpp"
#include "optim/solve.hpp"
#include "optim/study.hpp"

namespace bladesail::optim {

struct Tolerance {
  double rel = kDefaultRelTolerance;
  double abs_over_range = kDefaultAbsOverRangeTolerance;
};

/// rel × |stored| + abs_over_range × |range|: the largest |now − stored| that
/// passes (NaN when an input is not finite).
double allowed_difference(const Tolerance& t, double stored, double range);
/// The tolerance rule above: false whenever now, stored or range is not finite.
bool within_tolerance(double now, double stored, const Tolerance& t, double range);

struct RegressionTolerances {
  Tolerance variables, objective;
  std::map<std::string, Tolerance> per_variable;  ///< Replaces `variables` for a name.
  const Tolerance& of_variable(const std::string& name) const;
};

/// The "baseline" block.
struct RegressionBaseline {
  std::string program_version;
  std::string algorithm;
  std::uint64_t seed = 0;
  std::string termination;  ///< "converged" or "completed".
  double objective = 0.0;   ///< At the recorded best design.
  /// |objective at the study's initial design − objective| when recorded:
  /// what the study gained, the scale of the objective's absolute tolerance.
  double objective_range = 0.0;
  std::map<std::string, double> variables;
  std::string recorded_utc;
};

struct Regression {
  std::string name;
  std::filesystem::path file;       ///< As given.
  nlohmann::ordered_json document;  ///< The file as read, key order kept (what --update rewrites).
  Study study;
  RegressionTolerances tolerances;
  std::optional<RegressionBaseline> baseline;  ///< Unset: not recorded yet.
};

/// Reads and checks a regression file and its study. Throws InputError (the
/// file, a JSON pointer, what was expected) for a file the schema refuses, a
/// study that does not load, a per_variable name that is not a design
/// variable of the study, and — when `check_baseline` — a baseline whose
/// variables are not exactly the study's (`--update` replaces the baseline
/// and passes false).
Regression load_regression(const std::filesystem::path& file, bool check_baseline = true);

/// One compared value.
struct RegressionRow {
  std::string quantity;  ///< A design variable's name, or "objective".
  double stored = 0.0, now = 0.0;
  double tolerance = 0.0;  ///< allowed_difference() of the row.
  bool pass = false;
};

struct RegressionResult {
  std::string name;
  std::filesystem::path file;
  bool passed = false;
  std::string reason;       ///< Why it failed; empty when it passed.
  std::string termination;  ///< termination_name() of the re-run; empty when not run.
  std::vector<RegressionRow> rows;
};

/// Why the study need not run at all: no baseline, or a baseline recorded
/// with another algorithm or seed than the study's. Empty when it can run.
std::string not_comparable_reason(const Regression& r);

/// Empty when the re-run converged (kConverged, or kCompleted for a design
/// of experiments) with a feasible best design; otherwise why not, with the
/// termination and the driver's or the failure's words.
std::string not_converged_reason(const StudySummary& s);

/// Compares a finished re-run with the baseline (pure). The rows are filled
/// whenever the baseline exists and the re-run has an evaluated best design,
/// also when the regression fails for another reason.
RegressionResult compare(const Regression& r, const StudySummary& s);

struct RegressionRun {
  std::optional<StudySummary>
      summary;  ///< Unset when not_comparable_reason() kept it from running.
  RegressionResult result;
};

/// Runs the study through solve() unless not_comparable_reason() says it
/// cannot be compared, then compare(). Throws what solve() throws.
RegressionRun run_regression(const Regression& r, const StudyOptions& options);

/// The baseline a converged re-run records (objective_range as documented;
/// 0 when the study's initial design has no finite objective). Requires
/// not_converged_reason(s) empty.
RegressionBaseline new_baseline(const Study& study, const StudySummary& s,
                                const std::string& recorded_utc);

/// The "baseline" block as the file holds it (variables in the study's order).
nlohmann::ordered_json baseline_json(const Study& study, const RegressionBaseline& b);

/// One line of the --update diff.
struct BaselineChange {
  std::string quantity;       ///< A design variable's name, or "objective".
  std::optional<double> old;  ///< Unset when nothing was stored.
  double now = 0.0;
};

/// Every stored quantity against the new baseline (variables, then objective).
std::vector<BaselineChange> baseline_changes(const Regression& r, const RegressionBaseline& b);

/// The regression file's document with its baseline block replaced and
/// everything else as read.
nlohmann::ordered_json updated_document(const Regression& r, const RegressionBaseline& b);

/// Replaces the regression file by updated_document() (core/output_file.hpp:
/// atomic; OutputError on failure).
void write_regression(const Regression& r, const RegressionBaseline& b);

/// A result as regress.json lists it: name, file, passed, reason,
/// termination, rows [{quantity, stored, now, tolerance, pass}] (a value
/// that is not finite is null).
nlohmann::json result_json(const RegressionResult& r);

/// The table as CSV: regression,file,quantity,stored,now,tolerance,pass,
/// regression_passed,reason, one line per row (pass and regression_passed
/// "true"/"false"; a value that is not finite as nan, inf or -inf); a regression
/// without rows gets one line with the quantity and values empty. Text goes
/// through csv_field().
std::string results_csv(const std::vector<RegressionResult>& results);

}  // namespace bladesail::optim
