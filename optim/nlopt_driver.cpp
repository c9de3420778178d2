// The NLopt driver (run_nlopt, optim/driver.hpp): the seven derivative-free
// NLopt algorithms of the study schema on the problem in scaled variables z,
// one design point per objective call (NLopt is sequential).
//
// Decisions (docs/theory/study.md, "Drivers"):
//  * Algorithms: nlopt_cobyla LN_COBYLA, nlopt_bobyqa LN_BOBYQA, nlopt_sbplx
//    LN_SBPLX, nlopt_direct_l GN_DIRECT_L, nlopt_crs2_lm GN_CRS2_LM,
//    nlopt_isres GN_ISRES, nlopt_mlsl G_MLSL_LDS with local_algorithm (one of
//    the three local ones) run to its own ftol_rel / xtol_rel; each local
//    search is bounded by the remaining global budget only.
//  * Constraints: COBYLA and ISRES receive the constraints c_j(z) ≤ 0 as one
//    NLopt inequality mconstraint (tolerance kFeasibilityTolerance). The other
//    algorithms take bounds only; when the problem has constraints they
//    minimize f + w Σ max(0, c_j)² with w = kPenaltyWeight × max(1, |f₀|), f₀
//    the objective of the first point evaluated (constraints are normalized,
//    1 = as large as the limit, so the weight only has to carry the
//    objective's unit). A quadratic penalty leaves the penalized optimum
//    infeasible by about λ / (2w) — the returned best point is judged
//    honestly by BestPoint on the true objective and constraints, so it is
//    the best *feasible* point evaluated whenever one exists.
//  * Worst case over cases with COBYLA: when the problem has several
//    objective terms (the study asks for the max over cases), COBYLA solves
//    the epigraph form itself — variables (z, t), minimize t subject to
//    terms_i(z) − t ≤ 0 and the constraints — since a derivative-free local
//    method on max_i terms_i stalls on the kinks where two cases are equal,
//    which is where a minimax optimum lies. t starts at the largest term of
//    the initial point with an initial step of 10 % of its magnitude (at
//    least 1e-3); the objective callback returns t without evaluating, the
//    constraint callback evaluates z. The other algorithms minimize the max.
//  * Stop criteria: maxeval = max_evaluations (NLopt's own count, and a guard
//    of ours counting every vector passed to evaluate, so an algorithm that
//    overshoots NLopt's count is still stopped); ftol_rel as NLopt's relative
//    objective tolerance; xtol_rel as a fraction of each variable's scale,
//    i.e. NLopt's xtol_abs = xtol_rel in z (a relative tolerance on z would
//    be relative to the distance from the lower bound, z's arbitrary origin,
//    and would never be met by a variable at its lower bound). MLSL itself
//    has no ftol/xtol test: it ends on the budget (or a stop request).
//    DIRECT-L does not get ftol_rel: NLopt's DIRECT stops at the first
//    iteration that improves the best value by less than ftol_rel, which on
//    a multimodal objective ends the global search in whatever basin it is
//    refining (a shifted 2-D Rastrigin: 157 evaluations, a local minimum,
//    with the default 1e-4); DIRECT-L ends on xtol_rel or the budget.
//    NLopt's maxtime is not used: the wall-time budget reaches the driver as
//    should_stop(), checked before every evaluation, so a replay with the same
//    options follows the same path.
//  * Determinism: NLopt's random numbers (CRS2-LM, ISRES) come from its own
//    Mersenne twister (thread-local state), seeded by nlopt::srand(seed)
//    immediately before optimize() in the calling thread; nothing in between
//    draws from it. COBYLA, BOBYQA, Sbplx, DIRECT-L and MLSL-LDS (Sobol'
//    points, deterministic local searches) draw no random numbers: their
//    path does not depend on the seed.
//  * Exceptions: the callbacks catch everything (an exception must not
//    unwind through NLopt's C frames), store it, force NLopt to stop and
//    return; run_nlopt rethrows it once optimize() has returned. After a stop
//    the callbacks answer HUGE_VAL without evaluating (CRS2 does not check
//    the stop flag while building its population).
#include <algorithm>
#include <climits>
#include <cmath>
#include <exception>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlopt.hpp>

#include "optim/driver.hpp"
#include "optim/driver_support.hpp"

namespace bladesail::optim {
namespace {

/// Quadratic-penalty weight (× max(1, |f₀|)) for bound-only algorithms.
constexpr double kPenaltyWeight = 1e3;

struct Algorithm {
  nlopt::algorithm id;
  bool takes_constraints;  ///< Nonlinear inequality constraints natively.
};

Algorithm algorithm_of(const std::string& name) {
  if (name == "nlopt_cobyla") return {nlopt::LN_COBYLA, true};
  if (name == "nlopt_bobyqa") return {nlopt::LN_BOBYQA, false};
  if (name == "nlopt_sbplx") return {nlopt::LN_SBPLX, false};
  if (name == "nlopt_direct_l") return {nlopt::GN_DIRECT_L, false};
  if (name == "nlopt_crs2_lm") return {nlopt::GN_CRS2_LM, false};
  if (name == "nlopt_isres") return {nlopt::GN_ISRES, true};
  if (name == "nlopt_mlsl") return {nlopt::G_MLSL_LDS, false};
  throw std::invalid_argument("run_nlopt: unknown NLopt algorithm \"" + name + "\"");
}

/// ftol_rel (NLopt's) and xtol_rel (fraction of the scale: xtol_abs in z).
void set_tolerances(nlopt::opt& opt, double ftol_rel, double xtol_rel) {
  opt.set_ftol_rel(ftol_rel);
  opt.set_xtol_abs(xtol_rel);
}

/// The local optimizer of MLSL: its algorithm and its own stop criteria
/// (NLopt ignores its objective and bounds; set_local_optimizer copies it).
nlopt::opt local_optimizer(const DriverOptions& options, unsigned n, double ftol_rel,
                           double xtol_rel) {
  const auto name = detail::driver_option<std::string>(options, "local_algorithm");
  const Algorithm local = algorithm_of(name);
  if (local.id != nlopt::LN_COBYLA && local.id != nlopt::LN_BOBYQA && local.id != nlopt::LN_SBPLX) {
    throw std::invalid_argument(
        "run_nlopt: local_algorithm must be nlopt_cobyla, nlopt_bobyqa or "
        "nlopt_sbplx (got \"" +
        name + "\")");
  }
  nlopt::opt opt(local.id, n);
  set_tolerances(opt, ftol_rel, xtol_rel);
  return opt;
}

/// The state NLopt's callbacks share: evaluation count and budget, best
/// point, the reason we stopped, the stored exception.
class Callbacks {
 public:
  Callbacks(const DriverProblem& problem, long max_evaluations, bool penalize, bool epigraph,
            nlopt::opt& opt)
      : problem_(problem),
        max_evaluations_(max_evaluations),
        penalize_(penalize),
        epigraph_(epigraph),
        opt_(opt) {}

  /// Evaluates the initial point before NLopt starts (the epigraph's t₀);
  /// nullptr when the run stops there. May throw (nothing of NLopt's runs yet).
  const PointValue* initial_value(const std::vector<double>& z) {
    return evaluate(static_cast<unsigned>(z.size()), z.data());
  }

  static double objective(unsigned n, const double* z, double* /*grad*/, void* self) {
    return static_cast<Callbacks*>(self)->objective_at(n, z);
  }
  static void constraints(unsigned m, double* c, unsigned n, const double* z, double* /*grad*/,
                          void* self) {
    static_cast<Callbacks*>(self)->constraints_at(m, c, n, z);
  }

  const std::optional<DriverTermination>& stopped() const { return stopped_; }
  const std::string& stop_message() const { return stop_message_; }
  const std::exception_ptr& error() const { return error_; }
  const BestPoint& best() const { return best_; }
  long evaluations() const { return evaluations_; }

 private:
  double objective_at(unsigned n, const double* z) noexcept {
    if (epigraph_) return z[n - 1];  // t: the constraint callback evaluates z
    try {
      const PointValue* v = evaluate(n, z);
      return v ? seen_objective(*v) : HUGE_VAL;
    } catch (...) {
      fail(std::current_exception());
      return HUGE_VAL;
    }
  }

  /// The constraints at the point the objective was just evaluated at (NLopt
  /// evaluates the objective first, at the same z); another z is evaluated.
  void constraints_at(unsigned m, double* c, unsigned n, const double* z) noexcept {
    try {
      const unsigned nz = epigraph_ ? n - 1 : n;
      const bool same = has_last_ && std::equal(z, z + nz, last_z_.begin(), last_z_.end());
      const PointValue* v = same ? (stopped_ || error_ ? nullptr : &last_) : evaluate(nz, z);
      const unsigned k = epigraph_ ? static_cast<unsigned>(problem_.terms) : 0;
      for (unsigned i = 0; i < k; ++i) c[i] = v ? v->terms.at(i) - z[nz] : HUGE_VAL;
      for (unsigned j = k; j < m; ++j) c[j] = v ? v->constraints.at(j - k) : HUGE_VAL;
    } catch (...) {
      fail(std::current_exception());
      std::fill(c, c + m, HUGE_VAL);
    }
  }

  /// Evaluates z as a batch of one, after the stop request and the budget;
  /// nullptr when the run is stopping.
  const PointValue* evaluate(unsigned n, const double* z) {
    if (stopped_ || error_) return nullptr;
    if (detail::stop_requested(problem_)) {
      const DriverTermination why = detail::stop_reason(problem_);
      stop(why, detail::stop_message(why));
      return nullptr;
    }
    if (evaluations_ >= max_evaluations_) {
      stop(DriverTermination::kMaxEvaluations, "the evaluation budget (" +
                                                   std::to_string(max_evaluations_) +
                                                   " design points) is spent");
      return nullptr;
    }
    std::vector<std::vector<double>> batch{std::vector<double>(z, z + n)};
    std::vector<PointValue> values = detail::evaluate_checked(problem_, batch);
    ++evaluations_;
    last_z_ = std::move(batch.front());
    last_ = std::move(values.front());
    has_last_ = true;
    if (!last_.ok) {
      stop(DriverTermination::kEvaluationFailed, last_.failure);
      return nullptr;
    }
    if (last_.constraints.size() != problem_.constraints) {
      throw std::logic_error("run_nlopt: the evaluator returned " +
                             std::to_string(last_.constraints.size()) + " constraints, expected " +
                             std::to_string(problem_.constraints));
    }
    best_.offer(last_z_, last_);
    return &last_;
  }

  /// The objective NLopt sees: the true one, plus the quadratic penalty for
  /// a bound-only algorithm on a constrained problem.
  double seen_objective(const PointValue& v) {
    const double f = v.objective();
    if (!penalize_) return f;
    if (!penalty_scale_) penalty_scale_ = std::isfinite(f) ? std::max(1.0, std::abs(f)) : 1.0;
    double sum = 0.0;
    for (double c : v.constraints) sum += c > 0.0 ? c * c : 0.0;
    return sum > 0.0 ? f + kPenaltyWeight * *penalty_scale_ * sum : f;
  }

  void stop(DriverTermination why, std::string message) {
    stopped_ = why;
    stop_message_ = std::move(message);
    force_stop();
  }
  void fail(std::exception_ptr e) noexcept {
    if (!error_) error_ = std::move(e);
    force_stop();
  }
  void force_stop() noexcept {
    try {
      opt_.force_stop();
    } catch (...) {
      // Cannot happen on a valid opt; the callbacks refuse to evaluate anyway.
    }
  }

  const DriverProblem& problem_;
  const long max_evaluations_;
  const bool penalize_;
  const bool epigraph_;  ///< COBYLA on (z, t) (see the header comment).
  nlopt::opt& opt_;
  long evaluations_ = 0;
  BestPoint best_;
  std::vector<double> last_z_;
  PointValue last_;
  bool has_last_ = false;
  std::optional<double> penalty_scale_;
  std::optional<DriverTermination> stopped_;
  std::string stop_message_;
  std::exception_ptr error_;
};

/// NLopt's result and its words: optimize() reports errors, forced stops and
/// roundoff limits as exceptions.
struct Outcome {
  nlopt::result result = nlopt::FAILURE;
  std::string error;  ///< NLopt's message for FAILURE / INVALID_ARGS.
};

Outcome optimize(nlopt::opt& opt, std::vector<double>& z) {
  Outcome out;
  double f = 0.0;
  try {
    out.result = opt.optimize(z, f);
  } catch (const nlopt::forced_stop&) {
    out.result = nlopt::FORCED_STOP;
  } catch (const nlopt::roundoff_limited&) {
    out.result = nlopt::ROUNDOFF_LIMITED;
  } catch (const std::invalid_argument& e) {
    out.result = nlopt::INVALID_ARGS;
    out.error = e.what();
  } catch (const std::runtime_error& e) {
    out.result = nlopt::FAILURE;
    out.error = e.what();
  }
  return out;
}

/// The termination and message of an NLopt outcome.
void describe(const Outcome& out, const Callbacks& cb, const std::string& algorithm,
              DriverResult& r) {
  const std::string who =
      "NLopt " + algorithm + ": " + nlopt_result_to_string(static_cast<nlopt_result>(out.result));
  switch (out.result) {
    case nlopt::SUCCESS:
    case nlopt::STOPVAL_REACHED:
      r.termination = DriverTermination::kConverged;
      r.message = who;
      return;
    case nlopt::FTOL_REACHED:
      r.termination = DriverTermination::kConverged;
      r.message = who + " (the objective changed by less than ftol_rel)";
      return;
    case nlopt::XTOL_REACHED:
      r.termination = DriverTermination::kConverged;
      r.message = who + " (every variable changed by less than xtol_rel of its scale)";
      return;
    case nlopt::MAXEVAL_REACHED:
      r.termination = DriverTermination::kMaxEvaluations;
      r.message = who + " (the evaluation budget is spent)";
      return;
    case nlopt::MAXTIME_REACHED:  // Not set by this driver; kept for completeness.
      r.termination = DriverTermination::kMaxWallTime;
      r.message = who;
      return;
    case nlopt::FORCED_STOP:
      r.termination = cb.stopped().value_or(DriverTermination::kSolverFailure);
      r.message = cb.stopped() ? cb.stop_message() : who + " (forced stop without a reason)";
      return;
    case nlopt::ROUNDOFF_LIMITED:
      // No further progress is possible in floating point: an answer, not a failure.
      r.termination =
          cb.best().z() ? DriverTermination::kConverged : DriverTermination::kSolverFailure;
      r.message = who + " (limited by roundoff; the best point evaluated is kept)";
      return;
    default:
      r.termination = DriverTermination::kSolverFailure;
      r.message = who + (out.error.empty() ? std::string() : " (" + out.error + ")");
      return;
  }
}

/// COBYLA's box, initial step and mconstraint for the epigraph form (z, t).
void set_epigraph(nlopt::opt& opt, const DriverProblem& problem, Callbacks& cb, double t0) {
  std::vector<double> lower = problem.lower, upper = problem.upper, step;
  for (std::size_t i = 0; i < lower.size(); ++i) {
    step.push_back(upper[i] > lower[i] ? 0.25 * (upper[i] - lower[i]) : 1.0);
  }
  lower.push_back(-HUGE_VAL);
  upper.push_back(HUGE_VAL);
  step.push_back(std::max(1e-3, 0.1 * std::abs(t0)));
  opt.set_lower_bounds(lower);
  opt.set_upper_bounds(upper);
  opt.set_initial_step(step);
  opt.add_inequality_mconstraint(
      &Callbacks::constraints, &cb,
      std::vector<double>(problem.terms + problem.constraints, kFeasibilityTolerance));
}

}  // namespace

DriverResult run_nlopt(const DriverProblem& problem, const DriverOptions& options) {
  detail::check_driver_problem(problem, options, "run_nlopt");
  const Algorithm algorithm = algorithm_of(options.algorithm);
  const auto ftol_rel = detail::driver_option<double>(options, "ftol_rel");
  const auto xtol_rel = detail::driver_option<double>(options, "xtol_rel");
  const bool epigraph = algorithm.id == nlopt::LN_COBYLA && problem.terms > 1;
  const auto n = static_cast<unsigned>(problem.lower.size() + (epigraph ? 1 : 0));

  nlopt::opt opt(algorithm.id, n);
  opt.set_maxeval(static_cast<int>(std::min<long>(options.max_evaluations, INT_MAX)));
  // DIRECT-L: no ftol_rel (see the header comment).
  set_tolerances(opt, algorithm.id == nlopt::GN_DIRECT_L ? 0.0 : ftol_rel, xtol_rel);
  if (algorithm.id == nlopt::G_MLSL_LDS) {
    opt.set_local_optimizer(local_optimizer(options, n, ftol_rel, xtol_rel));
  }

  const bool constrained = problem.constraints > 0;
  Callbacks cb(problem, options.max_evaluations, constrained && !algorithm.takes_constraints,
               epigraph, opt);
  opt.set_min_objective(&Callbacks::objective, &cb);
  std::vector<double> z = problem.initial;
  Outcome outcome{nlopt::FORCED_STOP, ""};
  const PointValue* start = epigraph ? cb.initial_value(z) : nullptr;
  if (epigraph && start != nullptr) {
    set_epigraph(opt, problem, cb, start->objective());
    z.push_back(start->objective());
  } else if (!epigraph) {
    opt.set_lower_bounds(problem.lower);
    opt.set_upper_bounds(problem.upper);
    if (constrained && algorithm.takes_constraints) {
      opt.add_inequality_mconstraint(
          &Callbacks::constraints, &cb,
          std::vector<double>(problem.constraints, kFeasibilityTolerance));
    }
  }
  if (!epigraph || start != nullptr) {
    // Right before optimize: nothing else draws in between. (unsigned long is
    // 64 bits on the LP64 platforms we build on: the whole seed is used.)
    nlopt::srand(static_cast<unsigned long>(options.seed));
    outcome = optimize(opt, z);
  }
  if (cb.error()) std::rethrow_exception(cb.error());

  DriverResult result;
  describe(outcome, cb, nlopt_algorithm_to_string(static_cast<::nlopt_algorithm>(algorithm.id)),
           result);
  result.best_z = cb.best().z();
  result.best = cb.best().value();
  result.evaluations = cb.evaluations();
  return result;
}

}  // namespace bladesail::optim
