#include "optim/evaluator.hpp"

#include <chrono>
#include <cmath>
#include <exception>
#include <mutex>
#include <optional>
#include <utility>

#include "core/error.hpp"
#include "optim/aggregate.hpp"
#include "optim/case_metrics.hpp"

namespace bladesail::optim {

using nlohmann::json;

const char* case_status_name(CaseStatus s) {
  switch (s) {
    case CaseStatus::kCompleted:
      return "completed";
    case CaseStatus::kFailed:
      return "failed";
    case CaseStatus::kPenalized:
      return "penalized";
    case CaseStatus::kSkipped:
      return "skipped";
    case CaseStatus::kNotRun:
      return "not_run";
  }
  return "?";
}

struct StudyEvaluator::Pair {
  const DesignPoint* point = nullptr;
  std::size_t case_index = 0;
  CaseOutcome* outcome = nullptr;
};

std::vector<std::string> study_metric_names(const Study& study) {
  std::vector<std::string> names{study.objective.metric};
  for (const MetricConstraint& c : study.metric_constraints) names.push_back(c.of.metric);
  for (const Objective& o : study.secondary_objectives) {
    if (!o.variable) names.push_back(o.of.metric);
  }
  return names;
}

namespace {

/// The action a failed case finally meets (retry: its `then`).
FailurePolicy::Action final_action(const FailurePolicy& p) {
  return p.action == FailurePolicy::Action::kRetry ? p.then : p.action;
}

int attempts_allowed(const FailurePolicy& p) {
  return p.action == FailurePolicy::Action::kRetry ? 1 + p.retries : 1;
}

/// The case document of attempt `a` (0: as patched): time steps halved a times.
json attempt_document(const json& patched, int a) {
  if (a == 0) return patched;
  json doc = patched;
  json& solver = doc["solver"];
  const double f = std::ldexp(1.0, -a);
  for (const char* key : {"azimuth_step_deg", "max_time_step_s"}) {
    if (solver.contains(key) && solver[key].is_number())
      solver[key] = solver[key].get<double>() * f;
  }
  return doc;
}

/// Every metric of `names` from a completed run's document, or the first missing one.
std::optional<std::string> read_values(const json& metrics, const std::vector<std::string>& names,
                                       std::vector<double>& values) {
  values.clear();
  for (const std::string& n : names) {
    const std::optional<double> v = metric_value(metrics, n);
    if (!v || !std::isfinite(*v)) return n;
    values.push_back(*v);
  }
  return std::nullopt;
}

std::string key_of(const json& rotor, const json& case_doc, const json& dependencies) {
  return evaluation_key(json{{"evaluation", "study_case"},
                             {"rotor", rotor},
                             {"case", case_doc},
                             {"dependencies", dependencies}});
}

/// What a case evaluation's row holds besides its key, status and time: the
/// design point (by variable name), the case, the attempt and the run's
/// metrics document (null when it failed).
json record_payload(const Study& study, const StudyEvaluator::Pair& pair, int attempt,
                    const CaseRun& run) {
  json design = json::object();
  for (std::size_t i = 0; i < study.variables.size(); ++i) {
    design[study.variables[i].name] = pair.point->x[i];
  }
  return {{"design", design},
          {"case", study.cases[pair.case_index].id},
          {"attempt", attempt + 1},
          {"metrics", run.ok ? run.metrics : json(nullptr)}};
}

}  // namespace

StudyEvaluator::StudyEvaluator(const Study& study, CaseRunner runner, EvaluatorOptions options)
    : study_(study), runner_(std::move(runner)), options_(std::move(options)) {}

void StudyEvaluator::run_pair(Pair& pair) {
  CaseOutcome& out = *pair.outcome;
  const json& rotor = pair.point->rotor;
  const std::vector<std::string> names = study_metric_names(study_);
  for (int a = 0; a < attempts_allowed(study_.failure_policy); ++a) {
    const json doc = attempt_document(pair.point->cases[pair.case_index], a);
    ++out.attempts;
    PreparedCase prepared;
    try {
      prepared = runner_(rotor, doc);
    } catch (const std::exception& e) {
      // The inputs cannot make this case (e.g. the airwake data cannot serve
      // its wind): smaller time steps would not change that.
      out.status = CaseStatus::kFailed;
      out.failure = e.what();
      ++out.failed_attempts;
      return;
    }
    const std::string key = key_of(rotor, doc, prepared.dependencies);
    std::optional<RecordedEvaluation> rec;
    if (options_.recorder != nullptr) rec = options_.recorder->lookup(key);
    if (rec) {
      ++out.reused;
    } else {
      const auto start = std::chrono::steady_clock::now();
      CaseRun run;
      try {
        run = prepared.run();
      } catch (const OutputError&) {
        throw;
      } catch (const std::exception& e) {
        run.ok = false;
        run.failure = e.what();
      }
      rec = RecordedEvaluation{
          key, run.ok ? EvaluationStatus::kCompleted : EvaluationStatus::kFailed,
          run.ok ? "" : run.failure, record_payload(study_, pair, a, run),
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()};
      if (options_.recorder != nullptr) options_.recorder->record(*rec);
      out.run_time_s += rec->wall_time_s;
    }
    out.wall_time_s += rec->wall_time_s;
    if (rec->status == EvaluationStatus::kCompleted) {
      json& metrics = rec->payload["metrics"];
      if (const auto missing = read_values(metrics, names, out.values)) {
        out.status = CaseStatus::kFailed;
        out.failure = "the run's results hold no value of " + *missing;
        ++out.failed_attempts;
        continue;
      }
      out.status = CaseStatus::kCompleted;
      out.failure.clear();
      out.metrics = std::move(metrics);
      return;
    }
    out.status = CaseStatus::kFailed;
    out.failure = rec->failure;
    ++out.failed_attempts;
  }
}

void StudyEvaluator::finish_point(PointEvaluation& p) const {
  const FailurePolicy& policy = study_.failure_policy;
  const std::size_t n_metrics = study_metric_names(study_).size();
  for (std::size_t k = 0; k < p.cases.size() && p.ok; ++k) {
    CaseOutcome& c = p.cases[k];
    if (c.status == CaseStatus::kNotRun) {
      p.ok = false;
      p.interrupted = true;
      p.failure = "interrupted before case " + study_.cases[k].id + " ran";
    } else if (c.status == CaseStatus::kFailed) {
      switch (final_action(policy)) {
        case FailurePolicy::Action::kPenalize:
          c.status = CaseStatus::kPenalized;
          c.values.assign(n_metrics, *policy.value);
          break;
        case FailurePolicy::Action::kSkipCase:
          c.status = CaseStatus::kSkipped;
          break;
        default:
          p.ok = false;
          p.failure = "case " + study_.cases[k].id + " failed: " + c.failure;
      }
    }
  }
  if (!p.ok) return;
  // The values of metric m over the cases that count, and each case's index.
  auto values_of = [&](std::size_t m) {
    std::vector<CaseValue> v;
    for (std::size_t k = 0; k < p.cases.size(); ++k) {
      if (!p.cases[k].values.empty()) {
        v.push_back({p.cases[k].values[m], study_.cases[k].weight, study_.cases[k].group});
      }
    }
    return v;
  };
  if (values_of(0).empty()) {
    p.ok = false;
    p.failure = "every case of the design point failed and was skipped";
    return;
  }
  auto evaluate = [&](const MetricAggregate& a, std::size_t m, std::vector<double>& terms) {
    const std::vector<CaseValue> v = values_of(m);
    if (a.aggregate != Aggregate::kEpigraph) return aggregate(a, v);
    terms.clear();
    for (const CaseValue& c : v) terms.push_back(c.value);
    return aggregate(MetricAggregate{a.metric, Aggregate::kMax}, v);
  };
  p.objective = evaluate(study_.objective, 0, p.objective_terms);
  if (study_.objective.aggregate != Aggregate::kEpigraph) p.objective_terms = {p.objective};
  p.constraint_values.resize(study_.metric_constraints.size());
  p.constraint_terms.resize(study_.metric_constraints.size());
  for (std::size_t j = 0; j < study_.metric_constraints.size(); ++j) {
    p.constraint_values[j] =
        evaluate(study_.metric_constraints[j].of, j + 1, p.constraint_terms[j]);
  }
  p.objectives = {p.objective};
  std::size_t m = 1 + study_.metric_constraints.size();
  for (const Objective& o : study_.secondary_objectives) {
    std::vector<double> unused;
    p.objectives.push_back(o.variable ? p.x[*o.variable] : evaluate(o.of, m++, unused));
  }
}

std::vector<PointEvaluation> StudyEvaluator::evaluate(const std::vector<std::vector<double>>& xs) {
  std::vector<PointEvaluation> points(xs.size());
  std::vector<std::optional<DesignPoint>> designs(xs.size());
  std::vector<Pair> pairs;
  const std::size_t n_metrics = study_metric_names(study_).size();
  for (std::size_t i = 0; i < xs.size(); ++i) {
    PointEvaluation& p = points[i];
    p.x = xs[i];
    p.cases.resize(study_.cases.size());
    try {
      designs[i] = patch(study_, xs[i]);
    } catch (const InputError& e) {
      p.invalid_design = true;
      if (final_action(study_.failure_policy) == FailurePolicy::Action::kPenalize) {
        for (CaseOutcome& c : p.cases) {
          c.status = CaseStatus::kPenalized;
          c.failure = "invalid design point";
          c.values.assign(n_metrics, *study_.failure_policy.value);
        }
      } else {
        p.ok = false;
        p.failure = std::string("invalid design point: ") + e.what();
      }
      continue;
    }
    for (std::size_t k = 0; k < study_.cases.size(); ++k) {
      pairs.push_back({&*designs[i], k, &p.cases[k]});
    }
  }
  std::vector<std::exception_ptr> errors(pairs.size());
  std::atomic<bool> stop{false};
  std::mutex progress_mutex;
  std::size_t done = 0;
  const long n_pairs = static_cast<long>(pairs.size());
#pragma omp parallel for num_threads(options_.threads) schedule(dynamic, 1)
  for (long q = 0; q < n_pairs; ++q) {
    const auto i = static_cast<std::size_t>(q);
    if (stop.load() || (options_.cancel != nullptr && options_.cancel->load())) continue;
    try {
      run_pair(pairs[i]);
    } catch (...) {
      // Only the recorder's OutputError (or a bug) reaches here: stop the batch.
      errors[i] = std::current_exception();
      stop = true;
    }
    if (options_.progress) {
      const std::lock_guard<std::mutex> lock(progress_mutex);
      options_.progress(++done, pairs.size());
    }
  }
  for (const std::exception_ptr& e : errors) {
    if (e) std::rethrow_exception(e);
  }
  for (PointEvaluation& p : points) {
    for (const CaseOutcome& c : p.cases) {
      statistics_.case_runs += c.attempts - c.reused;
      statistics_.reused_runs += c.reused;
      statistics_.failed_runs += c.failed_attempts;
      statistics_.run_time_s += c.run_time_s;
      p.wall_time_s += c.wall_time_s;
    }
    if (!p.invalid_design || p.ok) finish_point(p);
  }
  return points;
}

}  // namespace bladesail::optim
