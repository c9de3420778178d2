#include "optim/solve.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <map>
#include <sstream>

#include "optim/aggregate.hpp"
#include "optim/pareto_solve.hpp"
#include "optim/study_run.hpp"
#include "optim/transient_runner.hpp"

namespace bladesail::optim {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

}  // namespace

StudySummary solve(const Study& study, const StudyOptions& options) {
  const Clock::time_point start = Clock::now();
  StudySummary s;
  std::optional<EvaluationRecorder> recorder;
  if (!options.record.empty()) recorder.emplace(options.record);
  StudyRun* run_ptr = nullptr;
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
  StudyRun run(study, evaluator, s);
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
  const DriverResult r =
      study.multi_objective() ? solve_pareto(run, problem) : run_driver(problem, study.driver);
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

namespace {}  // namespace

std::string metric_label(const MetricAggregate& m) {
  const char* a = m.aggregate == Aggregate::kEpigraph ? "max" : aggregate_name(m.aggregate);
  return std::string(a) + " of " + m.metric;
}

std::string objective_label(const Study& study) { return metric_label(study.objective); }

std::vector<std::string> objective_labels(const Study& study) {
  std::vector<std::string> labels{objective_label(study)};
  for (const Objective& o : study.secondary_objectives) {
    // "value of NAME": never the same as the variable's own column in pareto.csv.
    labels.push_back(o.variable ? "value of " + study.variables[*o.variable].name
                                : metric_label(o.of));
  }
  return labels;
}

const char* constraint_status(double value, double limit) {
  const double margin = normalized(value, limit);
  if (margin > kFeasibilityTolerance) return "violated";
  return margin > -1e-3 ? "active" : "inactive";
}

std::string StudySummary::one_line(const Study& study) const {
  std::ostringstream o;
  o << termination_name(termination) << ": ";
  if (pareto && best) {
    // The knee stands for the front; the front's size says how much more there is.
    const std::vector<std::string> labels = objective_labels(study);
    o << "front of " << pareto->front.size() << " designs, knee";
    for (std::size_t j = 0; j < labels.size(); ++j) {
      o << (j ? ", " : " ") << labels[j] << " " << report_number(history[*best].objectives[j]);
    }
  } else if (pareto) {
    o << "no feasible design, no front";
  } else if (best && values[*best].ok) {
    o << objective_label(study) << " " << report_number(history[*best].objective);
    if (history.front().ok) o << " (baseline " << report_number(history.front().objective) << ")";
    if (!values[*best].feasible()) o << ", INFEASIBLE";
  } else {
    o << "no design evaluated";
  }
  o << ", " << history.size() << " design points, " << statistics.case_runs << " transients run ("
    << statistics.reused_runs << " reused, " << statistics.failed_runs << " failed), "
    << report_number(wall_time_s, 3) << " s";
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
  o << "Objective (" << objective_label(study) << "): best " << report_number(b.objective)
    << ", baseline " << report_number(base.objective) << "\n\nDesign variables:\n";
  o << std::left << std::setw(28) << "  name" << std::setw(12) << "baseline" << std::setw(12)
    << "best" << std::setw(12) << "lower" << std::setw(12) << "upper"
    << "\n";
  for (std::size_t i = 0; i < study.variables.size(); ++i) {
    const DesignVariable& v = study.variables[i];
    const bool at_bound = b.x[i] <= v.lower + 1e-9 * v.scale || b.x[i] >= v.upper - 1e-9 * v.scale;
    o << "  " << std::setw(26) << v.name << std::setw(12) << report_number(base.x[i], 6)
      << std::setw(12) << report_number(b.x[i], 6) << std::setw(12) << report_number(v.lower, 6)
      << std::setw(12) << report_number(v.upper, 6) << (at_bound ? "at bound" : "") << "\n";
  }
  if (!study.metric_constraints.empty()) {
    o << "\nConstraints on metrics:\n";
    for (std::size_t j = 0; j < study.metric_constraints.size(); ++j) {
      const MetricConstraint& c = study.metric_constraints[j];
      const double value = b.constraint_values[j], limit = constraint_limits[j];
      o << "  " << aggregate_name(c.of.aggregate) << " of " << c.of.metric
        << " <= " << report_number(limit) << ": best " << report_number(value) << ", baseline "
        << report_number(base.constraint_values[j]) << "  " << constraint_status(value, limit)
        << "\n";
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
                                    : report_number(value(b, k)))
      << ", baseline "
      << (base.cases[k].values.empty() ? std::string(case_status_name(base.cases[k].status))
                                       : report_number(value(base, k)))
      << "\n";
  }
  o << "\nEvaluations: " << history.size() << " design points (" << driver_evaluations
    << " requested by the driver), " << statistics.case_runs << " transients run, "
    << statistics.reused_runs << " taken from the record, " << statistics.failed_runs << " failed; "
    << report_number(statistics.run_time_s, 4) << " s in transients, "
    << report_number(wall_time_s, 4) << " s wall time\n";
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
