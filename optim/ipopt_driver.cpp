// The Ipopt driver: Ipopt's interior-point method on the epigraph form of the
// study, with finite-difference gradients evaluated as one batch per Jacobian.
//
// Problem given to Ipopt, in the scaled variables z (driver.hpp) and one more
// variable t (free):
//   minimize t  subject to  terms_i(z) − t ≤ 0  (i < problem.terms),
//                           c_j(z) ≤ 0          (j < problem.constraints),
//                           lower ≤ z ≤ upper.
// With one aggregated term this is min f(z) written as f ≤ t; with one term
// per case it is the smooth form of min max_i terms_i. The objective and its
// gradient (e_t) and the Jacobian column of t (−1 in the term rows) are exact;
// nothing of t costs an evaluation. t starts at the largest term at the
// starting point. The Hessian is Ipopt's limited-memory (L-BFGS) approximation
// in z only (t enters linearly).
//
// Derivatives in z are forward differences: one evaluate() batch holds the
// base point z (unless it was the last point evaluated: a small cache of the
// recent base points means Ipopt's repeated requests at one x never evaluate
// the same z twice) and z + h e_k for every free variable k, so a Jacobian
// costs n (+1) design points evaluated in parallel by the runner. Why forward
// and not central: central differences cost 2n points per Jacobian for an
// error term that, at the step chosen below, the evaluation noise dominates
// anyway. The step h = fd_step_over_scale (in z, so a fraction of each
// variable's scale; default 0.01) is an estimate for the transient metrics:
// they are maxima over time of a sampled signal, computed with a Newton
// tolerance of 1e-6 in tip deflection / R and time steps that change in
// discrete jumps, so they carry a noise ε of order 1e-4..1e-3 of their value.
// The forward-difference error is about h|f''|/2 + 2ε/h, least at
// h ≈ 2√(ε/|f''|), i.e. ≈ 0.02 for ε ~ 1e-4 (relative) and a curvature of
// order one per unit of z; 0.01 is the default on that estimate, and the study
// may tune it. The step goes backward (z − h e_k) when z + h e_k would leave
// the box, and shrinks to the larger room left when neither fits (a box
// narrower than h); a fixed variable (lower = upper) gets no point and a zero
// derivative.
//
// The box is never left: bound_relax_factor = 0 and honor_original_bounds =
// yes, and Ipopt keeps its iterates strictly inside the bounds (fraction to
// the boundary). Ipopt may still move a bound by a rounding-size amount when
// a slack becomes tiny, so every x is clipped into the box before it is
// evaluated (a change of order 1e-12 in z at most) and the finite-difference
// points are built inside the box. The starting point is the baseline pushed
// off the bounds as Ipopt would push it (slightly further), so that Ipopt
// starts where the first batch was evaluated.
//
// Budget and stops: before each batch, should_stop() is checked (→
// stop_reason()) and the batch is refused when it would take the evaluations
// past max_evaluations (→ kMaxEvaluations). An ok = false point stops with
// kEvaluationFailed. A stop is a callback returning false plus
// intermediate_callback returning false, after which no callback evaluates
// anything; Ipopt then returns (User_Requested_Stop, or an error status from
// a cut-back line search) and the driver reports its own reason with Ipopt's
// status in the message. Nothing may unwind through Ipopt's frames: every
// callback catches everything, stores it and stops Ipopt; run_ipopt rethrows
// it after OptimizeTNLP returned. Ipopt prints nothing: no console journalist,
// print_level 0, no banner, and no options file is read (an ipopt.opt in the
// working directory would otherwise change the run).
//
// Determinism: Ipopt is deterministic given identical values, the cache and
// the batches depend only on the points, so the same problem gives the same
// sequence of evaluate() calls. The best point is over every point evaluated,
// finite-difference points included (BestPoint, driver.hpp).
#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

#include <algorithm>
#include <cmath>
#include <deque>
#include <exception>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "optim/driver.hpp"
#include "optim/driver_support.hpp"

namespace bladesail::optim {
namespace {

using Ipopt::Index;
using Ipopt::Number;

/// Ipopt's bound_push and bound_frac, set explicitly: the starting point is
/// pushed by the same rule (times kOwnPush) before Ipopt sees it.
constexpr double kBoundPush = 1e-2;
constexpr double kBoundFrac = 1e-2;
constexpr double kOwnPush = 1.5;
/// No bound, for the constraints' lower bounds and t (Ipopt's
/// nlp_lower_bound_inf is −1e19: anything beyond is no bound).
constexpr double kInfinity = 1e20;
/// Recent base points kept (Ipopt revisits the last few trial points).
constexpr std::size_t kCacheSize = 8;

struct Settings {
  double tol = 1e-4;
  double fd_step = 0.01;
  long budget = 0;
};

Settings read_settings(const DriverOptions& options) {
  Settings s;
  s.budget = options.max_evaluations;
  s.tol = detail::driver_option<double>(options, "tol");
  s.fd_step = detail::driver_option<double>(options, "fd_step_over_scale");
  if (!(s.tol > 0.0) || !std::isfinite(s.tol)) {
    throw std::invalid_argument("ipopt: tol must be a positive number");
  }
  if (!(s.fd_step > 0.0) || !(s.fd_step <= 0.5)) {
    throw std::invalid_argument("ipopt: fd_step_over_scale must be in (0, 0.5]");
  }
  return s;
}

void check_problem(const DriverProblem& p) {
  const std::size_t n = p.lower.size();
  if (n == 0 || p.upper.size() != n || p.initial.size() != n) {
    throw std::invalid_argument("ipopt: lower, upper and initial must have the same size > 0");
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!(p.lower[i] <= p.upper[i]) || !std::isfinite(p.lower[i]) || !std::isfinite(p.upper[i])) {
      throw std::invalid_argument("ipopt: the box must be finite with lower ≤ upper");
    }
  }
  if (p.terms == 0) throw std::invalid_argument("ipopt: the objective needs at least one term");
  if (!p.evaluate) throw std::invalid_argument("ipopt: no evaluator");
}

/// The starting point: the baseline clipped into the box and pushed off its
/// bounds a little further than Ipopt would push it, so Ipopt keeps it.
std::vector<double> starting_point(const DriverProblem& p) {
  std::vector<double> z = p.initial;
  for (std::size_t i = 0; i < z.size(); ++i) {
    const double l = p.lower[i], u = p.upper[i];
    const double push_l =
        kOwnPush * std::min(kBoundPush * std::max(1.0, std::abs(l)), kBoundFrac * (u - l));
    const double push_u =
        kOwnPush * std::min(kBoundPush * std::max(1.0, std::abs(u)), kBoundFrac * (u - l));
    z[i] = std::clamp(z[i], l + push_l, u - push_u);
  }
  return z;
}

/// Everything about evaluating design points: the stop checks, the budget,
/// the cache of base points, the finite-difference batches and the best
/// point. Knows nothing of Ipopt.
class Evaluations {
 public:
  Evaluations(const DriverProblem& p, const Settings& s) : p_(p), s_(s) {}

  /// The value at z (in the box), evaluated unless cached; nullptr once stopped.
  const PointValue* value_at(const std::vector<double>& z);
  /// d(row r)/dz_k at z, row-major (terms then constraints) × n; nullptr once stopped.
  const std::vector<double>* jacobian_at(const std::vector<double>& z);

  bool stopped() const { return stopped_; }
  DriverTermination reason() const { return reason_; }
  const std::string& why() const { return why_; }
  long evaluations() const { return evaluations_; }
  const BestPoint& best() const { return best_; }
  /// Stop because of something outside the evaluations (an exception).
  void stop(DriverTermination reason, std::string why);

 private:
  /// Evaluates the points as one batch; false (and stopped) when refused or failed.
  bool run(const std::vector<std::vector<double>>& points, std::vector<PointValue>& values);
  bool may_run(std::size_t size);
  void check_sizes(const std::vector<PointValue>& values) const;
  const PointValue* cached(const std::vector<double>& z) const;
  void remember(const std::vector<double>& z, const PointValue& v);
  /// The signed step of variable k at z (0 for a fixed variable).
  double step(const std::vector<double>& z, std::size_t k) const;

  const DriverProblem& p_;
  Settings s_;
  std::deque<std::pair<std::vector<double>, PointValue>> cache_;
  std::vector<double> jac_z_, jac_;
  bool have_jac_ = false;
  bool stopped_ = false;
  DriverTermination reason_ = DriverTermination::kConverged;
  std::string why_;
  long evaluations_ = 0;
  BestPoint best_;
};

void Evaluations::stop(DriverTermination reason, std::string why) {
  if (stopped_) return;
  stopped_ = true;
  reason_ = reason;
  why_ = std::move(why);
}

bool Evaluations::may_run(std::size_t size) {
  if (stopped_) return false;
  if (detail::stop_requested(p_)) {
    const DriverTermination r = detail::stop_reason(p_);
    stop(r, detail::stop_message(r));
    return false;
  }
  if (evaluations_ + static_cast<long>(size) > s_.budget) {
    stop(DriverTermination::kMaxEvaluations,
         "evaluation budget spent: " + std::to_string(evaluations_) + " of " +
             std::to_string(s_.budget) + " design points evaluated, the next batch has " +
             std::to_string(size));
    return false;
  }
  return true;
}

void Evaluations::check_sizes(const std::vector<PointValue>& values) const {
  for (const PointValue& v : values) {
    if (v.ok && (v.terms.size() != p_.terms || v.constraints.size() != p_.constraints)) {
      throw std::logic_error("ipopt: the evaluator returned a value of the wrong size");
    }
  }
}

bool Evaluations::run(const std::vector<std::vector<double>>& points,
                      std::vector<PointValue>& values) {
  if (!may_run(points.size())) return false;
  evaluations_ += static_cast<long>(points.size());
  values = detail::evaluate_checked(p_, points);
  check_sizes(values);
  for (std::size_t i = 0; i < points.size(); ++i) best_.offer(points[i], values[i]);
  for (const PointValue& v : values) {
    if (!v.ok) {
      stop(DriverTermination::kEvaluationFailed, v.failure);
      return false;
    }
  }
  return true;
}

const PointValue* Evaluations::cached(const std::vector<double>& z) const {
  for (const auto& [cz, v] : cache_) {
    if (cz == z) return &v;
  }
  return nullptr;
}

void Evaluations::remember(const std::vector<double>& z, const PointValue& v) {
  if (cached(z)) return;
  if (cache_.size() == kCacheSize) cache_.pop_front();
  cache_.emplace_back(z, v);
}

const PointValue* Evaluations::value_at(const std::vector<double>& z) {
  if (stopped_) return nullptr;
  if (const PointValue* v = cached(z)) return v;
  std::vector<PointValue> values;
  if (!run({z}, values)) return nullptr;
  remember(z, values[0]);
  return cached(z);
}

double Evaluations::step(const std::vector<double>& z, std::size_t k) const {
  const double l = p_.lower[k], u = p_.upper[k], h = s_.fd_step;
  if (z[k] + h <= u) return h;
  if (z[k] - h >= l) return -h;
  return (u - z[k] >= z[k] - l) ? u - z[k] : l - z[k];
}

const std::vector<double>* Evaluations::jacobian_at(const std::vector<double>& z) {
  if (stopped_) return nullptr;
  if (have_jac_ && jac_z_ == z) return &jac_;
  const std::size_t n = z.size(), rows = p_.terms + p_.constraints;
  const PointValue* base = cached(z);
  std::vector<std::vector<double>> points;
  if (!base) points.push_back(z);
  std::vector<std::size_t> moved;
  std::vector<double> steps;
  for (std::size_t k = 0; k < n; ++k) {
    std::vector<double> zk = z;
    zk[k] = std::clamp(zk[k] + step(z, k), p_.lower[k], p_.upper[k]);  // rounding never leaves
    const double dk = zk[k] - z[k];  // the step actually taken, after rounding
    if (dk == 0.0) continue;
    moved.push_back(k);
    steps.push_back(dk);
    points.push_back(std::move(zk));
  }
  std::vector<PointValue> values;
  if (!points.empty() && !run(points, values)) return nullptr;
  if (!base) remember(z, values[0]);
  base = cached(z);
  const std::size_t first = points.size() - moved.size();
  jac_.assign(rows * n, 0.0);
  auto row_value = [&](const PointValue& v, std::size_t r) {
    return r < p_.terms ? v.terms[r] : v.constraints[r - p_.terms];
  };
  for (std::size_t m = 0; m < moved.size(); ++m) {
    const PointValue& v = values[first + m];
    for (std::size_t r = 0; r < rows; ++r) {
      jac_[r * n + moved[m]] = (row_value(v, r) - row_value(*base, r)) / steps[m];
    }
  }
  jac_z_ = z;
  have_jac_ = true;
  return &jac_;
}

/// The epigraph problem as Ipopt's TNLP: x = (z, t), g = (terms − t, c).
class EpigraphNlp : public Ipopt::TNLP {
 public:
  EpigraphNlp(const DriverProblem& p, Evaluations& ev, std::vector<double> z0, double t0)
      : p_(p), ev_(ev), z0_(std::move(z0)), t0_(t0), n_(p.lower.size()) {}

  std::exception_ptr error() const { return error_; }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = static_cast<Index>(n_ + 1);
    m = static_cast<Index>(p_.terms + p_.constraints);
    nnz_jac_g = static_cast<Index>(p_.terms * (n_ + 1) + p_.constraints * n_);
    nnz_h_lag = 0;
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index, Number* x_l, Number* x_u, Index m, Number* g_l,
                       Number* g_u) override {
    for (std::size_t i = 0; i < n_; ++i) {
      x_l[i] = p_.lower[i];
      x_u[i] = p_.upper[i];
    }
    x_l[n_] = -kInfinity;
    x_u[n_] = kInfinity;
    for (Index j = 0; j < m; ++j) {
      g_l[j] = -kInfinity;
      g_u[j] = 0.0;
    }
    return true;
  }

  bool get_starting_point(Index, bool init_x, Number* x, bool init_z, Number*, Number*, Index,
                          bool init_lambda, Number*) override {
    if (!init_x || init_z || init_lambda) return false;
    std::copy(z0_.begin(), z0_.end(), x);
    x[n_] = t0_;
    return true;
  }

  bool eval_f(Index, const Number* x, bool, Number& obj_value) override {
    obj_value = x[n_];
    return true;
  }

  bool eval_grad_f(Index, const Number*, bool, Number* grad_f) override {
    std::fill(grad_f, grad_f + n_, 0.0);
    grad_f[n_] = 1.0;
    return true;
  }

  bool eval_g(Index, const Number* x, bool, Index, Number* g) override {
    return guarded([&] {
      const PointValue* v = ev_.value_at(in_box(x));
      if (!v) return false;
      for (std::size_t i = 0; i < p_.terms; ++i) g[i] = v->terms[i] - x[n_];
      for (std::size_t j = 0; j < p_.constraints; ++j) g[p_.terms + j] = v->constraints[j];
      return true;
    });
  }

  bool eval_jac_g(Index, const Number* x, bool, Index, Index, Index* i_row, Index* j_col,
                  Number* values) override {
    if (!values) {
      structure(i_row, j_col);
      return true;
    }
    return guarded([&] {
      const std::vector<double>* d = ev_.jacobian_at(in_box(x));
      if (!d) return false;
      std::size_t e = 0;
      for (std::size_t r = 0; r < p_.terms + p_.constraints; ++r) {
        for (std::size_t k = 0; k < n_; ++k) values[e++] = (*d)[r * n_ + k];
        if (r < p_.terms) values[e++] = -1.0;
      }
      return true;
    });
  }

  bool intermediate_callback(Ipopt::AlgorithmMode, Index, Number, Number, Number, Number, Number,
                             Number, Number, Number, Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override {
    return !ev_.stopped();
  }

  // The quasi-Newton approximation only in z: t enters linearly.
  Index get_number_of_nonlinear_variables() override { return static_cast<Index>(n_); }
  bool get_list_of_nonlinear_variables(Index num, Index* pos) override {
    for (Index i = 0; i < num; ++i) pos[i] = i;
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn, Index, const Number*, const Number*, const Number*,
                         Index, const Number*, const Number*, Number, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {}

 private:
  /// Runs a callback body; an exception is stored and stops Ipopt.
  template <class F>
  bool guarded(F&& body) {
    if (ev_.stopped()) return false;
    try {
      return body();
    } catch (...) {
      error_ = std::current_exception();
      ev_.stop(DriverTermination::kSolverFailure, "exception in the evaluation");
      return false;
    }
  }

  /// z from Ipopt's x, clipped into the box (see the header comment).
  std::vector<double> in_box(const Number* x) const {
    std::vector<double> z(x, x + n_);
    for (std::size_t i = 0; i < n_; ++i) z[i] = std::clamp(z[i], p_.lower[i], p_.upper[i]);
    return z;
  }

  void structure(Index* i_row, Index* j_col) const {
    std::size_t e = 0;
    for (std::size_t r = 0; r < p_.terms + p_.constraints; ++r) {
      const std::size_t cols = r < p_.terms ? n_ + 1 : n_;
      for (std::size_t k = 0; k < cols; ++k, ++e) {
        i_row[e] = static_cast<Index>(r);
        j_col[e] = static_cast<Index>(k);
      }
    }
  }

  const DriverProblem& p_;
  Evaluations& ev_;
  std::vector<double> z0_;
  double t0_;
  std::size_t n_;
  std::exception_ptr error_;
};

const char* status_name(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded:
      return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level:
      return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected:
      return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small:
      return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates:
      return "Diverging_Iterates";
    case Ipopt::User_Requested_Stop:
      return "User_Requested_Stop";
    case Ipopt::Feasible_Point_Found:
      return "Feasible_Point_Found";
    case Ipopt::Maximum_Iterations_Exceeded:
      return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed:
      return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation:
      return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded:
      return "Maximum_CpuTime_Exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom:
      return "Not_Enough_Degrees_Of_Freedom";
    case Ipopt::Invalid_Problem_Definition:
      return "Invalid_Problem_Definition";
    case Ipopt::Invalid_Option:
      return "Invalid_Option";
    case Ipopt::Invalid_Number_Detected:
      return "Invalid_Number_Detected";
    case Ipopt::Unrecoverable_Exception:
      return "Unrecoverable_Exception";
    case Ipopt::NonIpopt_Exception_Thrown:
      return "NonIpopt_Exception_Thrown";
    case Ipopt::Insufficient_Memory:
      return "Insufficient_Memory";
    case Ipopt::Internal_Error:
      return "Internal_Error";
  }
  return "unknown Ipopt status";
}

/// A silent application with the driver's options; throws std::logic_error
/// if Ipopt refuses one (a programming error, not an input error).
Ipopt::SmartPtr<Ipopt::IpoptApplication> make_application(const Settings& s) {
  // No console journalist: nothing can reach stdout, whatever print_level.
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = new Ipopt::IpoptApplication(false);
  Ipopt::OptionsList& o = *app->Options();
  const long max_iter =
      std::min<long>(std::numeric_limits<Index>::max(), std::max<long>(1000, 10 * s.budget));
  bool ok = o.SetIntegerValue("print_level", 0) && o.SetStringValue("sb", "yes") &&
            o.SetNumericValue("tol", s.tol) &&
            o.SetNumericValue("constr_viol_tol", kFeasibilityTolerance) &&
            o.SetNumericValue("acceptable_tol", 10.0 * s.tol) &&
            o.SetNumericValue("acceptable_constr_viol_tol", kFeasibilityTolerance) &&
            o.SetIntegerValue("max_iter", static_cast<Index>(max_iter)) &&
            o.SetStringValue("mu_strategy", "adaptive") &&
            o.SetStringValue("hessian_approximation", "limited-memory") &&
            o.SetStringValue("honor_original_bounds", "yes") &&
            o.SetNumericValue("bound_relax_factor", 0.0) &&
            o.SetNumericValue("bound_push", kBoundPush) &&
            o.SetNumericValue("bound_frac", kBoundFrac);
  if (!ok) throw std::logic_error("ipopt: an option was refused");
  std::istringstream no_options_file;  // never read ipopt.opt from the working directory
  if (app->Initialize(no_options_file) != Ipopt::Solve_Succeeded) {
    throw std::logic_error("ipopt: initialization failed");
  }
  return app;
}

/// Ipopt's own verdict, when the driver did not stop it.
void judge(Ipopt::ApplicationReturnStatus status, DriverResult& r) {
  switch (status) {
    case Ipopt::Solve_Succeeded:
    case Ipopt::Solved_To_Acceptable_Level:
      r.termination = DriverTermination::kConverged;
      break;
    default:
      r.termination = DriverTermination::kSolverFailure;
      break;
  }
}

DriverResult finish(const Evaluations& ev, DriverResult r) {
  r.evaluations = ev.evaluations();
  r.best_z = ev.best().z();
  r.best = ev.best().value();
  return r;
}

}  // namespace

DriverResult run_ipopt(const DriverProblem& problem, const DriverOptions& options) {
  check_problem(problem);
  const Settings s = read_settings(options);
  Evaluations ev(problem, s);
  // The first batch: the starting point with its finite differences, which
  // Ipopt asks for first; t starts at the largest term there.
  const std::vector<double> z0 = starting_point(problem);
  if (!ev.jacobian_at(z0)) {
    DriverResult r;
    r.termination = ev.reason();
    r.message = ev.why() + " (before Ipopt started)";
    return finish(ev, r);
  }
  const double t0 = ev.value_at(z0)->objective();

  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = make_application(s);
  Ipopt::SmartPtr<EpigraphNlp> nlp = new EpigraphNlp(problem, ev, z0, t0);
  const Ipopt::SmartPtr<Ipopt::TNLP> tnlp = GetRawPtr(nlp);
  const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(tnlp);
  if (nlp->error()) std::rethrow_exception(nlp->error());

  DriverResult r;
  if (ev.stopped()) {
    r.termination = ev.reason();
    r.message = ev.why() + " (Ipopt, stopped by the driver, returned " + status_name(status) + ")";
  } else {
    judge(status, r);
    const Index iterations =
        IsValid(app->Statistics()) ? app->Statistics()->IterationCount() : Index{-1};
    r.message = std::string("Ipopt ") + status_name(status) + " after " +
                std::to_string(iterations) + " iterations";
  }
  return finish(ev, r);
}

}  // namespace bladesail::optim
