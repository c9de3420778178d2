#include "optim/solve.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <map>
#include <sstream>

#include "optim/aggregate.hpp"
#include "optim/transient_runner.hpp"

namespace bladesail::optim {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

bool epigraph(const MetricAggregate& a) { return a.aggregate == Aggregate::kEpigraph; }

/// The objective reaches the driver as one term per case: the epigraph form,
/// and the worst case for COBYLA (which solves its epigraph form itself).
bool per_case_terms(const Study& study) {
  return epigraph(study.objective) ||
         (study.objective.aggregate == Aggregate::kMax && study.driver.algorithm == "nlopt_cobyla");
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

/// The driver-facing state of one solve(): the history, the memo of design
/// points already evaluated and the best point.
class Run {
 public:
  Run(const Study& study, StudyEvaluator& evaluator, StudySummary& summary)
      : study_(study), evaluator_(evaluator), s_(summary) {}

  /// Evaluates the points not seen before; returns every point's index in history.
  std::vector<std::size_t> evaluate(const std::vector<std::vector<double>>& xs) {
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

  std::vector<PointValue> driver_batch(const std::vector<std::vector<double>>& zs) {
    std::vector<std::vector<double>> xs;
    for (const auto& z : zs) xs.push_back(design_of(study_, z));
    s_.driver_evaluations += static_cast<long>(xs.size());
    std::vector<PointValue> out;
    for (std::size_t i : evaluate(xs)) out.push_back(s_.values[i]);
    return out;
  }

  void offer(std::size_t i) {
    if (i >= s_.values.size() || !s_.values[i].ok) return;
    if (!s_.best || better_point(s_.values[i], s_.values[*s_.best])) s_.best = i;
  }

  /// Sets the constraint limits from the baseline (history[0]) and judges it.
  void set_limits(std::vector<double> limits) {
    s_.constraint_limits = std::move(limits);
    limits_ready_ = true;
    s_.values.front() = driver_value(study_, s_.history.front(), s_.constraint_limits);
    offer(0);
  }

  std::optional<double> best_objective() const {
    if (!s_.best || !s_.values[*s_.best].feasible()) return std::nullopt;
    return s_.values[*s_.best].objective();
  }

 private:
  const Study& study_;
  StudyEvaluator& evaluator_;
  StudySummary& s_;
  std::map<std::vector<double>, std::size_t> memo_;
  bool limits_ready_ = false;
};

}  // namespace

StudySummary solve(const Study& study, const StudyOptions& options) {
  const Clock::time_point start = Clock::now();
  StudySummary s;
  std::optional<EvaluationRecorder> recorder;
  if (!options.record.empty()) recorder.emplace(options.record);
  Run* run_ptr = nullptr;
  EvaluatorOptions eo;
  eo.threads = options.threads;
  eo.recorder = recorder ? &*recorder : nullptr;
  eo.cancel = options.cancel;
  if (options.progress) {
    eo.progress = [&](std::size_t done, std::size_t total) {
      StudyProgress p;
      p.points = static_cast<long>(s.history.size());
      p.max_points = study.driver.max_evaluations;
      p.pairs_done = done;
      p.pairs = total;
      p.best = run_ptr ? run_ptr->best_objective() : std::nullopt;
      p.elapsed_s = seconds_since(start);
      options.progress(p);
    };
  }
  StudyEvaluator evaluator(study, options.runner ? options.runner : transient_runner(study), eo);
  Run run(study, evaluator, s);
  run_ptr = &run;
  const bool cancelled_at_start = options.cancel != nullptr && options.cancel->load();
  auto finish = [&](DriverTermination t, std::string message) {
    s.termination = t;
    s.message = std::move(message);
    s.statistics = evaluator.statistics();
    s.wall_time_s = seconds_since(start);
    return s;
  };
  if (cancelled_at_start) return finish(DriverTermination::kInterrupted, "interrupted");

  run.evaluate({study.initial()});
  const PointEvaluation& baseline = s.history.front();
  if (!baseline.ok) {
    return finish(baseline.interrupted ? DriverTermination::kInterrupted
                                       : DriverTermination::kEvaluationFailed,
                  "the baseline design failed: " + baseline.failure);
  }
  run.set_limits(constraint_limits(study, baseline));

  DriverProblem problem = problem_shape(study);
  problem.evaluate = [&](const std::vector<std::vector<double>>& zs) {
    return run.driver_batch(zs);
  };
  const auto wall_limit = study.driver.max_wall_time_s;
  auto cancelled = [&] { return options.cancel != nullptr && options.cancel->load(); };
  problem.should_stop = [&] {
    return cancelled() || (wall_limit && seconds_since(start) > *wall_limit);
  };
  problem.stop_reason = [&] {
    return cancelled() ? DriverTermination::kInterrupted : DriverTermination::kMaxWallTime;
  };
  const DriverResult r = run_driver(problem, study.driver);
  DriverTermination t = r.termination;
  if (cancelled()) t = DriverTermination::kInterrupted;
  return finish(t, r.message);
}

// ------------------------------------------------------------ reports

bool StudySummary::success() const {
  switch (termination) {
    case DriverTermination::kInterrupted:
    case DriverTermination::kEvaluationFailed:
    case DriverTermination::kSolverFailure:
      return false;
    default:
      return best && values[*best].feasible();
  }
}

namespace {

std::string number(double v, int precision = 4) {
  std::ostringstream o;
  o << std::setprecision(precision) << v;
  return o.str();
}

}  // namespace

std::string objective_label(const Study& study) {
  const char* a = study.objective.aggregate == Aggregate::kEpigraph
                      ? "max"
                      : aggregate_name(study.objective.aggregate);
  return std::string(a) + " of " + study.objective.metric;
}

const char* constraint_status(double value, double limit) {
  const double margin = normalized(value, limit);
  if (margin > kFeasibilityTolerance) return "violated";
  return margin > -1e-3 ? "active" : "inactive";
}

std::string StudySummary::one_line(const Study& study) const {
  std::ostringstream o;
  o << termination_name(termination) << ": ";
  if (best && values[*best].ok) {
    o << objective_label(study) << " " << number(history[*best].objective);
    if (history.front().ok) o << " (baseline " << number(history.front().objective) << ")";
    if (!values[*best].feasible()) o << ", INFEASIBLE";
  } else {
    o << "no design evaluated";
  }
  o << ", " << history.size() << " design points, " << statistics.case_runs << " transients run ("
    << statistics.reused_runs << " reused, " << statistics.failed_runs << " failed), "
    << number(wall_time_s, 3) << " s";
  return o.str();
}

std::string StudySummary::full_report(const Study& study) const {
  std::ostringstream o;
  o << "Study: " << study.name << "\n"
    << "Driver: " << study.driver.algorithm << ", budget " << study.driver.max_evaluations
    << " design points, seed " << study.driver.seed << "\n"
    << "Termination: " << termination_name(termination) << (message.empty() ? "" : " — ") << message
    << "\n"
    << "Result: " << one_line(study) << "\n\n";
  if (!best) {
    o << "No design point was evaluated successfully: no result.\n";
    return o.str();
  }
  const PointEvaluation& b = history[*best];
  const PointEvaluation& base = history.front();
  o << "Objective (" << objective_label(study) << "): best " << number(b.objective) << ", baseline "
    << number(base.objective) << "\n\nDesign variables:\n";
  o << std::left << std::setw(28) << "  name" << std::setw(12) << "baseline" << std::setw(12)
    << "best" << std::setw(12) << "lower" << std::setw(12) << "upper"
    << "\n";
  for (std::size_t i = 0; i < study.variables.size(); ++i) {
    const DesignVariable& v = study.variables[i];
    const bool at_bound = b.x[i] <= v.lower + 1e-9 * v.scale || b.x[i] >= v.upper - 1e-9 * v.scale;
    o << "  " << std::setw(26) << v.name << std::setw(12) << number(base.x[i], 6) << std::setw(12)
      << number(b.x[i], 6) << std::setw(12) << number(v.lower, 6) << std::setw(12)
      << number(v.upper, 6) << (at_bound ? "at bound" : "") << "\n";
  }
  if (!study.metric_constraints.empty()) {
    o << "\nConstraints on metrics:\n";
    for (std::size_t j = 0; j < study.metric_constraints.size(); ++j) {
      const MetricConstraint& c = study.metric_constraints[j];
      const double value = b.constraint_values[j], limit = constraint_limits[j];
      o << "  " << aggregate_name(c.of.aggregate) << " of " << c.of.metric
        << " <= " << number(limit) << ": best " << number(value) << ", baseline "
        << number(base.constraint_values[j]) << "  " << constraint_status(value, limit) << "\n";
    }
  }
  o << "\nCases (objective metric " << study.objective.metric
    << "), worst first at the best design:\n";
  std::vector<std::size_t> order(study.cases.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  auto value = [](const PointEvaluation& p, std::size_t k) {
    return p.cases[k].values.empty() ? -std::numeric_limits<double>::infinity()
                                     : p.cases[k].values[0];
  };
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t c) { return value(b, a) > value(b, c); });
  for (std::size_t k : order) {
    o << "  " << std::setw(60) << study.cases[k].id << " best "
      << (b.cases[k].values.empty() ? std::string(case_status_name(b.cases[k].status))
                                    : number(value(b, k)))
      << ", baseline "
      << (base.cases[k].values.empty() ? std::string(case_status_name(base.cases[k].status))
                                       : number(value(base, k)))
      << "\n";
  }
  o << "\nEvaluations: " << history.size() << " design points (" << driver_evaluations
    << " requested by the driver), " << statistics.case_runs << " transients run, "
    << statistics.reused_runs << " taken from the record, " << statistics.failed_runs << " failed; "
    << number(statistics.run_time_s, 4) << " s in transients, " << number(wall_time_s, 4)
    << " s wall time\n";
  std::size_t listed = 0;
  for (std::size_t i = 0; i < history.size(); ++i) {
    for (std::size_t k = 0; k < history[i].cases.size(); ++k) {
      const CaseOutcome& c = history[i].cases[k];
      if (c.failed_attempts == 0 || listed >= 20) continue;
      if (listed++ == 0) o << "\nFailed case runs (first 20):\n";
      o << "  design point " << i << ", case " << study.cases[k].id << " ("
        << case_status_name(c.status) << "): " << c.failure << "\n";
    }
  }
  return o.str();
}

}  // namespace bladesail::optim
