#include "optim/pareto_solve.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <string>

#include "optim/lockstep.hpp"
#include "optim/pareto_front.hpp"

namespace bladesail::optim {

namespace {

using nlohmann::json;

/// Objective j of the study (0: the first), as a Pareto study lists them.
Objective objective_of(const Study& s, std::size_t j) {
  return j == 0 ? Objective{s.objective, std::nullopt} : s.secondary_objectives[j - 1];
}

/// Index in CaseOutcome::values of objective j's metric (j a metric objective).
std::size_t metric_index(const Study& s, std::size_t j) {
  if (j == 0) return 0;
  std::size_t m = 1 + s.metric_constraints.size();
  for (std::size_t k = 1; k < j; ++k) {
    if (!s.secondary_objectives[k - 1].variable) ++m;
  }
  return m;
}

/// One ε-constraint subproblem as its driver sees it: minimize objective
/// `minimize` (any objective, 0 the first) with objective j ≤ epsilon[j]
/// where given, the study's own constraints kept.
class Subproblem {
 public:
  Subproblem(const Study& study, const DriverOptions& solver, std::size_t minimize,
             std::vector<std::optional<double>> epsilon)
      : study_(study), solver_(solver), minimize_(minimize), epsilon_(std::move(epsilon)) {}

  const DriverOptions& solver() const { return solver_; }

  DriverProblem shape() const {
    DriverProblem p = problem_shape(study_);
    const std::size_t n_cases = study_.cases.size();
    const Objective minimized = objective_of(study_, minimize_);
    p.terms = !minimized.variable && per_case_terms(minimized.of) ? n_cases : 1;
    for (std::size_t j = 0; j < epsilon_.size(); ++j) {
      if (!epsilon_[j]) continue;
      const Objective o = objective_of(study_, j);
      if (o.variable) p.linear_constraints.push_back(p.constraints);
      p.constraints += !o.variable && o.of.aggregate == Aggregate::kEpigraph ? n_cases : 1;
    }
    return p;
  }

  PointValue value(const PointEvaluation& p, const std::vector<double>& limits) const {
    PointValue v = driver_value(study_, p, limits);
    if (!v.ok) return v;
    const Objective minimized = objective_of(study_, minimize_);
    v.terms = !minimized.variable && per_case_terms(minimized.of)
                  ? per_case(p, metric_index(study_, minimize_))
                  : std::vector<double>{p.objectives[minimize_]};
    for (std::size_t j = 0; j < epsilon_.size(); ++j) {
      if (!epsilon_[j]) continue;
      const Objective o = objective_of(study_, j);
      if (o.variable) {
        v.constraints.push_back((p.x[*o.variable] - *epsilon_[j]) /
                                study_.variables[*o.variable].scale);
      } else if (o.of.aggregate == Aggregate::kEpigraph) {
        for (double g : per_case(p, metric_index(study_, j))) {
          v.constraints.push_back(normalized(g, *epsilon_[j]));
        }
      } else {
        v.constraints.push_back(normalized(p.objectives[j], *epsilon_[j]));
      }
    }
    return v;
  }

  /// `x` with every design-variable objective clipped to its ε (a warm start
  /// that meets the bounds the subproblem adds on variables).
  std::vector<double> clipped(std::vector<double> x) const {
    for (std::size_t j = 0; j < epsilon_.size(); ++j) {
      const Objective o = objective_of(study_, j);
      if (epsilon_[j] && o.variable) x[*o.variable] = std::min(x[*o.variable], *epsilon_[j]);
    }
    return x;
  }

 private:
  bool per_case_terms(const MetricAggregate& a) const {
    return optim::per_case_terms(a, solver_.algorithm);
  }

  const Study& study_;
  DriverOptions solver_;
  std::size_t minimize_;
  std::vector<std::optional<double>> epsilon_;
};

/// The ε-constraint's subproblem driver (the study's `solver` block).
DriverOptions solver_options(const Study& study) {
  const json& j = study.driver.options.at("solver");
  DriverOptions d;
  d.algorithm = j.at("algorithm").get<std::string>();
  d.max_evaluations = j.at("max_evaluations").get<long>();
  d.seed = study.driver.seed;
  d.options = j;
  return d;
}

/// A chain of subproblems, each warm-started at its predecessor's best.
struct Chain {
  std::vector<std::size_t> subproblems;  ///< Into the run's list.
  std::vector<double> start;             ///< x of the first.
};

class EpsilonConstraint {
 public:
  EpsilonConstraint(StudyRun& run, const DriverProblem& control)
      : run_(run), study_(run.study()), control_(control), solver_(solver_options(study_)) {}

  DriverResult solve(ParetoResult& r) {
    DriverResult d = run_subproblems(r);
    // The candidates: the anchors' final designs and every level's best (also
    // of a run that stopped early: what was found is reported).
    for (std::size_t i = 0; i <= study_.secondary_objectives.size(); ++i) {
      if (const auto at = anchor_design(r, i)) r.candidates.push_back(*at);
    }
    for (const ParetoSubproblem& p : r.subproblems) {
      if (p.role == "level" && p.best) r.candidates.push_back(*p.best);
    }
    return d;
  }

 private:
  DriverResult run_subproblems(ParetoResult& r) {
    const std::size_t m = 1 + study_.secondary_objectives.size();
    // Anchors: every metric objective minimized alone, side by side.
    std::vector<Chain> anchors;
    for (std::size_t i = 0; i < m; ++i) {
      if (objective_of(study_, i).variable) continue;
      add(r, "anchor", i, {}, anchors.size(), std::vector<std::optional<double>>(m));
      r.subproblems.back().anchor = i;
      anchors.push_back({{r.subproblems.size() - 1}, study_.initial()});
    }
    run_chains(r, anchors);
    if (const auto stop = stopped(r)) return *stop;
    if (!r.subproblems.front().best) {
      return {DriverTermination::kSolverFailure,
              "the anchor of the first objective found no feasible design: no front",
              std::nullopt,
              {},
              0};
    }
    for (std::size_t stage = 1; stage < m; ++stage) {
      run_chains(r, tie_breaks(r, stage));
      if (const auto stop = stopped(r)) return *stop;
    }
    run_chains(r, level_chains(r));
    if (const auto stop = stopped(r)) return *stop;
    return {DriverTermination::kCompleted, ran_message(r), std::nullopt, {}, 0};
  }

  void add(ParetoResult& r, const char* role, std::size_t objective, std::vector<double> epsilon,
           std::size_t chain, std::vector<std::optional<double>> bounds) {
    ParetoSubproblem p;
    p.role = role;
    p.objective = objective;
    p.epsilon = std::move(epsilon);
    p.chain = chain;
    r.subproblems.push_back(std::move(p));
    views_.emplace_back(study_, solver_, objective, std::move(bounds));
  }

  /// Lexicographic anchors, stage `stage` (1 … m − 1): each anchor's design
  /// so far is the start of a subproblem minimizing the anchor's stage-th
  /// other objective, with its own objective and those of the earlier stages
  /// kept at most at the values reached. A minimum of one objective alone
  /// may be weakly dominated (ZDT1's f1 = 0 holds for every x2); the tie-breaks
  /// make the anchors efficient, and the ε range their span.
  std::vector<Chain> tie_breaks(ParetoResult& r, std::size_t stage) {
    const std::size_t m = 1 + study_.secondary_objectives.size();
    std::vector<Chain> chains;
    for (std::size_t i = 0; i < m; ++i) {
      const std::optional<std::size_t> at = anchor_design(r, i);
      if (!at) continue;
      std::vector<std::size_t> order{i};  // Kept, then minimized in turn.
      for (std::size_t j = 0; j < m; ++j) {
        if (j != i) order.push_back(j);
      }
      const std::vector<double>& f = run_.summary().history[*at].objectives;
      std::vector<std::optional<double>> bounds(m);
      for (std::size_t q = 0; q < stage; ++q) bounds[order[q]] = f[order[q]];
      add(r, "tie-break", order[stage], {}, chains.size(), bounds);
      r.subproblems.back().anchor = i;
      chains.push_back({{r.subproblems.size() - 1}, design(*at)});
    }
    return chains;
  }

  /// The final design of objective i's anchor (after its tie-breaks), if any.
  std::optional<std::size_t> anchor_design(const ParetoResult& r, std::size_t i) const {
    std::optional<std::size_t> best;
    for (const ParetoSubproblem& p : r.subproblems) {
      if (p.role != "level" && p.anchor == i && p.best) best = p.best;
    }
    return best;
  }

  /// The ε levels of further objective j: `levels` values strictly between its
  /// best and worst over the anchors' final designs (one value when that
  /// range is empty).
  std::vector<double> levels(const ParetoResult& r, std::size_t j) const {
    const Objective& o = study_.secondary_objectives[j];
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (std::size_t i = 0; i <= study_.secondary_objectives.size(); ++i) {
      const std::optional<std::size_t> at = anchor_design(r, i);
      if (!at) continue;
      const double v = run_.summary().history[*at].objectives[j + 1];
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
    if (o.variable) lo = study_.variables[*o.variable].lower;
    const long n = study_.driver.options.at("levels").get<long>();
    if (!(hi - lo > 1e-12 * std::max(1.0, std::abs(hi)))) return {hi};
    std::vector<double> out;
    for (long k = 1; k <= n; ++k) out.push_back(lo + (hi - lo) * k / static_cast<double>(n + 1));
    return out;
  }

  /// The grid's rows, each swept by two chains from both ends inward.
  std::vector<Chain> level_chains(ParetoResult& r) {
    const std::size_t further = study_.secondary_objectives.size();
    std::vector<std::vector<double>> eps;
    for (std::size_t j = 0; j < further; ++j) eps.push_back(levels(r, j));
    const std::vector<double> first_anchor = design(*anchor_design(r, 0));
    const std::optional<std::size_t> swept_anchor = anchor_design(r, 1);
    const std::vector<double> tight_start = swept_anchor ? design(*swept_anchor) : first_anchor;
    const std::size_t rows = further == 2 ? eps[1].size() : 1;
    std::vector<Chain> chains;
    for (std::size_t row = 0; row < rows; ++row) {
      const std::size_t n = eps[0].size(), half = (n + 1) / 2;
      auto chain = [&](std::vector<std::size_t> ks, const std::vector<double>& start) {
        if (ks.empty()) return;
        Chain c{{}, start};
        for (std::size_t k : ks) {
          std::vector<double> e{eps[0][k]};
          if (further == 2) e.push_back(eps[1][row]);
          std::vector<std::optional<double>> bounds{std::nullopt};
          bounds.insert(bounds.end(), e.begin(), e.end());
          add(r, "level", 0, e, chains.size(), bounds);
          c.subproblems.push_back(r.subproblems.size() - 1);
        }
        chains.push_back(std::move(c));
      };
      std::vector<std::size_t> up, down;
      for (std::size_t k = 0; k < half; ++k) up.push_back(k);
      for (std::size_t k = n; k-- > half;) down.push_back(k);
      chain(up, tight_start);
      chain(down, first_anchor);
    }
    return chains;
  }

  std::vector<double> design(std::size_t index) const { return run_.summary().history[index].x; }

  void run_chains(ParetoResult& r, const std::vector<Chain>& chains) {
    std::vector<LockstepTask> tasks;
    for (const Chain& c : chains) {
      tasks.push_back([this, &r, &c](const LockstepRequest& request) {
        std::vector<double> start = c.start;
        for (std::size_t k : c.subproblems) {
          solve_one(r.subproblems[k], views_[k], best_known(views_[k], start), request);
          if (r.subproblems[k].best) start = design(*r.subproblems[k].best);
          if (ends_chain(r.subproblems[k].termination)) return;
        }
      });
    }
    run_lockstep(tasks, [this](const LockstepBatch& xs) { run_.evaluate(xs); });
  }

  /// The warm start of a subproblem: the evaluated design it likes best among
  /// those meeting its bounds and the study's constraints, else `fallback`
  /// (its predecessor's best). A solver started at a feasible design need not
  /// search for one, and the designs other subproblems found are not wasted.
  std::vector<double> best_known(const Subproblem& view, std::vector<double> fallback) const {
    const StudySummary& s = run_.summary();
    std::optional<std::size_t> best;
    double best_value = 0.0;
    for (std::size_t i = 0; i < s.history.size(); ++i) {
      const PointValue v = view.value(s.history[i], s.constraint_limits);
      if (v.feasible() && (!best || v.objective() < best_value)) {
        best = i;
        best_value = v.objective();
      }
    }
    return best ? s.history[*best].x : fallback;
  }

  static bool ends_chain(DriverTermination t) {
    return t == DriverTermination::kInterrupted || t == DriverTermination::kMaxWallTime ||
           t == DriverTermination::kEvaluationFailed;
  }

  void solve_one(ParetoSubproblem& sp, const Subproblem& view, const std::vector<double>& start,
                 const LockstepRequest& request) {
    DriverProblem p = view.shape();
    p.initial = scaled(study_, view.clipped(start));
    p.should_stop = control_.should_stop;
    p.stop_reason = control_.stop_reason;
    p.evaluate = [&](const std::vector<std::vector<double>>& zs) {
      std::vector<std::vector<double>> xs;
      for (const auto& z : zs) xs.push_back(design_of(study_, z));
      request(xs);
      StudySummary& s = run_.summary();
      s.driver_evaluations += static_cast<long>(xs.size());
      std::vector<PointValue> out;
      for (std::size_t i : run_.evaluate(xs)) {
        out.push_back(view.value(s.history[i], s.constraint_limits));
      }
      return out;
    };
    const DriverResult d = run_driver(p, view.solver());
    sp.termination = d.termination;
    sp.message = d.message;
    sp.evaluations = d.evaluations;
    if (d.best_z && d.best.feasible()) {
      sp.best = run_.evaluate({design_of(study_, *d.best_z)}).front();
    }
  }

  /// "9 subproblems: 7 converged, 2 at max_evaluations": a front whose
  /// subproblems spent their budgets is approximate, and the summary says so.
  static std::string ran_message(const ParetoResult& r) {
    std::map<std::string, int> count;
    for (const ParetoSubproblem& p : r.subproblems) ++count[termination_name(p.termination)];
    std::string m = std::to_string(r.subproblems.size()) + " subproblems:";
    const char* sep = " ";
    for (const auto& [name, n] : count) {
      m += sep + std::to_string(n) + " " + name;
      sep = ", ";
    }
    return m;
  }

  /// The first subproblem that ended the run early, as the run's result.
  std::optional<DriverResult> stopped(const ParetoResult& r) const {
    for (DriverTermination t :
         {DriverTermination::kInterrupted, DriverTermination::kEvaluationFailed,
          DriverTermination::kMaxWallTime}) {
      for (const ParetoSubproblem& p : r.subproblems) {
        if (p.termination == t) return DriverResult{t, p.message, std::nullopt, {}, 0};
      }
    }
    return std::nullopt;
  }

  StudyRun& run_;
  const Study& study_;
  const DriverProblem& control_;
  DriverOptions solver_;
  std::vector<Subproblem> views_;  ///< One per r.subproblems entry.
};

/// The front, knee and hypervolume of the candidates; the summary's best is the knee.
void finish_front(const Study& study, StudySummary& s, ParetoResult& r) {
  std::vector<std::size_t> ids;
  for (std::size_t i : r.candidates) {
    if (s.values[i].feasible() && std::find(ids.begin(), ids.end(), i) == ids.end()) {
      ids.push_back(i);
    }
  }
  std::vector<std::vector<double>> f;
  for (std::size_t i : ids) f.push_back(s.history[i].objectives);
  for (std::size_t k : nondominated(f)) r.front.push_back(ids[k]);
  std::stable_sort(r.front.begin(), r.front.end(), [&](std::size_t a, std::size_t b) {
    return s.history[a].objectives < s.history[b].objectives;
  });
  if (r.front.empty()) return;
  std::vector<std::vector<double>> front;
  for (std::size_t i : r.front) front.push_back(s.history[i].objectives);
  const Knee knee = knee_point(front);
  r.knee = knee.index;
  r.knee_distance = knee.distance;
  r.reference_given = study.hypervolume_reference.has_value();
  if (r.reference_given) {
    r.reference = *study.hypervolume_reference;
  } else {
    std::vector<std::vector<double>> with_baseline = front;
    if (s.history.front().ok) with_baseline.push_back(s.history.front().objectives);
    r.reference = reference_point(with_baseline);
  }
  r.hypervolume = hypervolume(front, r.reference);
  s.best = r.front[*r.knee];
}

}  // namespace

DriverResult solve_pareto(StudyRun& run, const DriverProblem& control) {
  StudySummary& s = run.summary();
  const Study& study = run.study();
  ParetoResult r;
  r.method = study.driver.algorithm;
  DriverResult result;
  if (r.method == "epsilon_constraint") {
    result = EpsilonConstraint(run, control).solve(r);
  } else {
    result = run_nsga2(run, control, r.candidates, r.generations);
  }
  s.pareto = std::move(r);
  finish_front(study, s, *s.pareto);
  if (s.pareto->front.empty()) {
    // No front, no optimum: not even a feasible baseline stands in for one.
    s.best.reset();
    if (result.termination == DriverTermination::kCompleted ||
        result.termination == DriverTermination::kConverged) {
      result = {DriverTermination::kSolverFailure,
                "no feasible design among the " + std::to_string(s.pareto->candidates.size()) +
                    " candidates: no front",
                std::nullopt,
                {},
                0};
    }
  }
  return result;
}

}  // namespace bladesail::optim
