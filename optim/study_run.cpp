#include "optim/study_run.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <map>
#include <sstream>

namespace bladesail::optim {

namespace {

bool epigraph(const MetricAggregate& a) { return a.aggregate == Aggregate::kEpigraph; }

}  // namespace

bool per_case_terms(const MetricAggregate& objective, const std::string& algorithm) {
  return epigraph(objective) ||
         (objective.aggregate == Aggregate::kMax && algorithm == "nlopt_cobyla");
}

bool per_case_terms(const Study& study) {
  return per_case_terms(study.objective, study.driver.algorithm);
}

/// Per case, value m of the case (skipped cases: the largest of the others).
std::vector<double> per_case(const PointEvaluation& p, std::size_t m) {
  std::vector<double> v;
  double largest = -std::numeric_limits<double>::infinity();
  for (const CaseOutcome& c : p.cases) {
    if (!c.values.empty()) largest = std::max(largest, c.values[m]);
  }
  for (const CaseOutcome& c : p.cases) v.push_back(c.values.empty() ? largest : c.values[m]);
  return v;
}

std::string report_number(double v, int precision) {
  std::ostringstream o;
  o << std::setprecision(precision) << v;
  return o.str();
}

double normalized(double value, double limit) {
  return (value - limit) / (limit != 0.0 ? std::abs(limit) : 1.0);
}

/// The driver's view of an evaluated point.
PointValue driver_value(const Study& study, const PointEvaluation& p,
                        const std::vector<double>& limits) {
  PointValue v;
  v.ok = p.ok;
  v.failure = p.failure;
  if (!p.ok) return v;
  v.terms = per_case_terms(study) ? per_case(p, 0) : std::vector<double>{p.objective};
  for (const LinearConstraint& c : study.constraints) {
    const double s = std::max(study.variables[c.a].scale, study.variables[c.b].scale);
    v.constraints.push_back(c.value(p.x) / s);
  }
  for (std::size_t j = 0; j < study.metric_constraints.size(); ++j) {
    if (epigraph(study.metric_constraints[j].of)) {
      for (double g : per_case(p, j + 1)) v.constraints.push_back(normalized(g, limits[j]));
    } else {
      v.constraints.push_back(normalized(p.constraint_values[j], limits[j]));
    }
  }
  return v;
}

/// The limit of each metric constraint, given the baseline.
std::vector<double> constraint_limits(const Study& study, const PointEvaluation& baseline) {
  std::vector<double> limits;
  for (std::size_t j = 0; j < study.metric_constraints.size(); ++j) {
    const MetricConstraint& c = study.metric_constraints[j];
    limits.push_back(c.at_most ? *c.at_most : *c.times_baseline * baseline.constraint_values[j]);
  }
  return limits;
}

DriverProblem problem_shape(const Study& study) {
  DriverProblem p;
  const std::size_t n_cases = study.cases.size();
  for (const DesignVariable& v : study.variables) {
    p.lower.push_back(0.0);
    p.upper.push_back((v.upper - v.lower) / v.scale);
  }
  p.initial = scaled(study, study.initial());
  p.terms = per_case_terms(study) ? n_cases : 1;
  for (std::size_t j = 0; j < study.constraints.size(); ++j) p.linear_constraints.push_back(j);
  p.constraints = study.constraints.size();
  for (const MetricConstraint& c : study.metric_constraints) {
    p.constraints += epigraph(c.of) ? n_cases : 1;
  }
  return p;
}

/// x from a driver's z, inside the bounds (z at its upper bound may round just past it).
std::vector<double> design_of(const Study& study, const std::vector<double>& z) {
  std::vector<double> x = unscaled(study, z);
  for (std::size_t i = 0; i < x.size(); ++i) {
    x[i] = std::clamp(x[i], study.variables[i].lower, study.variables[i].upper);
  }
  return x;
}

StudyRun::StudyRun(const Study& study, StudyEvaluator& evaluator, StudySummary& summary)
    : study_(study), evaluator_(evaluator), s_(summary) {}

std::vector<std::size_t> StudyRun::evaluate(const std::vector<std::vector<double>>& xs) {
  std::vector<std::size_t> index(xs.size());
  std::vector<std::vector<double>> fresh;
  std::map<std::vector<double>, std::size_t> pending;
  for (const auto& x : xs) {
    if (!memo_.count(x) && !pending.count(x)) {
      pending.emplace(x, fresh.size());
      fresh.push_back(x);
    }
  }
  if (!fresh.empty()) {
    std::vector<PointEvaluation> done = evaluator_.evaluate(fresh);
    for (PointEvaluation& p : done) {
      memo_.emplace(p.x, s_.history.size());
      // Before the baseline has set the limits, a placeholder (not ok).
      s_.values.push_back(limits_ready_ ? driver_value(study_, p, s_.constraint_limits)
                                        : PointValue{false, "limits not set", {}, {}});
      s_.history.push_back(std::move(p));
      offer(s_.history.size() - 1);
    }
  }
  for (std::size_t i = 0; i < xs.size(); ++i) index[i] = memo_.at(xs[i]);
  return index;
}

std::vector<PointValue> StudyRun::driver_batch(const std::vector<std::vector<double>>& zs) {
  std::vector<std::vector<double>> xs;
  for (const auto& z : zs) xs.push_back(design_of(study_, z));
  s_.driver_evaluations += static_cast<long>(xs.size());
  std::vector<PointValue> out;
  for (std::size_t i : evaluate(xs)) out.push_back(s_.values[i]);
  return out;
}

void StudyRun::offer(std::size_t i) {
  if (i >= s_.values.size() || !s_.values[i].ok) return;
  if (!s_.best || better_point(s_.values[i], s_.values[*s_.best])) s_.best = i;
}

void StudyRun::set_limits(std::vector<double> limits) {
  s_.constraint_limits = std::move(limits);
  limits_ready_ = true;
  s_.values.front() = driver_value(study_, s_.history.front(), s_.constraint_limits);
  offer(0);
}

std::optional<double> StudyRun::best_objective() const {
  if (!s_.best || !s_.values[*s_.best].feasible()) return std::nullopt;
  return s_.values[*s_.best].objective();
}

}  // namespace bladesail::optim
