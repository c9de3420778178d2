// The driver-facing state of one study run, shared by solve() and the Pareto
// drivers (internal to the study engine): the history of distinct design
// points, the memo that never evaluates a point twice, the driver's view of
// each point (PointValue) and the best point; and the functions that turn an
// evaluated point into what a driver sees.
//
// Conventions are those of optim/solve.hpp (constraint normalization, skipped
// cases, the baseline first).
#pragma once

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "optim/driver.hpp"
#include "optim/evaluator.hpp"
#include "optim/solve.hpp"
#include "optim/study.hpp"

namespace bladesail::optim {

/// The objective reaches the driver as one term per case: the epigraph form,
/// and the worst case for COBYLA (which solves its epigraph form itself).
bool per_case_terms(const MetricAggregate& objective, const std::string& algorithm);
bool per_case_terms(const Study& study);

/// Per case, value m of the case (skipped cases: the largest of the others).
std::vector<double> per_case(const PointEvaluation& p, std::size_t m);

/// (value − limit) / |limit| (/ 1 when the limit is 0): 1 is a violation as large as the limit.
double normalized(double value, double limit);

/// The driver's view of an evaluated point under the study's objective and constraints.
PointValue driver_value(const Study& study, const PointEvaluation& p,
                        const std::vector<double>& limits);

/// The limit of each metric constraint, given the baseline.
std::vector<double> constraint_limits(const Study& study, const PointEvaluation& baseline);

/// The box, the baseline and the sizes of the study's DriverProblem (no functions set).
DriverProblem problem_shape(const Study& study);

/// A number as the text reports print it: `precision` significant digits.
std::string report_number(double v, int precision = 4);

/// x from a driver's z, inside the bounds (z at its upper bound may round just past it).
std::vector<double> design_of(const Study& study, const std::vector<double>& z);

class StudyRun {
 public:
  StudyRun(const Study& study, StudyEvaluator& evaluator, StudySummary& summary);

  /// Evaluates the points not seen before; returns every point's index in history.
  std::vector<std::size_t> evaluate(const std::vector<std::vector<double>>& xs);
  /// The driver's batch (scaled z) under the study's objective and constraints.
  std::vector<PointValue> driver_batch(const std::vector<std::vector<double>>& zs);
  /// Sets the constraint limits from the baseline (history[0]) and judges it.
  void set_limits(std::vector<double> limits);
  /// Best feasible objective so far.
  std::optional<double> best_objective() const;

  const Study& study() const { return study_; }
  StudySummary& summary() { return s_; }

 private:
  void offer(std::size_t i);

  const Study& study_;
  StudyEvaluator& evaluator_;
  StudySummary& s_;
  std::map<std::vector<double>, std::size_t> memo_;
  bool limits_ready_ = false;
};

}  // namespace bladesail::optim
