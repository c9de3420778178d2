// What a driver (an NLopt optimizer, Ipopt, a design of experiments) sees of a
// study: a box in scaled variables, a function of a *batch* of design vectors
// that returns, per vector, the objective and the constraint values or a
// failure, and a stop request. Drivers know nothing of rotors, cases,
// recorders or threads; the study runner (optim/solve.hpp) builds the
// DriverProblem from a Study and evaluates batches in parallel.
//
// Conventions:
//  * Variables are the scaled z_i = (x_i − lower_i) / scale_i (study.hpp);
//    a driver never sees variable units.
//  * Objective: minimize objective(). For an aggregated objective (max, mean,
//    KS, CVaR) PointValue::terms has one element; for the epigraph form it has
//    one per case and the objective is their maximum (Ipopt introduces the
//    bound variable t and the constraints terms_i(z) − t ≤ 0).
//  * Constraints: c_j(z) ≤ 0 is feasible; values are normalized by the runner
//    so that a violation of 1 means "as large as the limit" (a tolerance of
//    kFeasibilityTolerance is applied when judging feasibility).
//  * evaluate() never throws and returns one PointValue per input, in order.
//    A PointValue with ok = false is a design point the failure policy could
//    not turn into numbers (policy abort, or every case failed): the driver
//    must stop at once (NLopt: forced stop; Ipopt: return false from the
//    callback) and report DriverTermination::kEvaluationFailed. Its objective
//    and constraints are meaningless and must not be used.
//  * should_stop() becomes true when the study must end early (Ctrl-C, the
//    wall-time budget): the driver stops with kInterrupted or kMaxWallTime as
//    stop_reason() says. Drivers check it before every batch.
//  * Budget: max_evaluations counts design points (every vector passed to
//    evaluate, finite-difference points included). A driver never asks for
//    more; it stops with kMaxEvaluations when the budget is spent.
//  * No exception may unwind through a C solver's frames: a driver's callback
//    catches everything, stores it, stops the solver and rethrows after the
//    solver returned.
//  * Determinism: the same problem and options give the same sequence of
//    evaluate() calls (seeded random numbers, no timing-dependent decisions
//    except max_wall_time_s), so a resumed study replays the same path.
#pragma once

#include <cstddef>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "optim/study.hpp"

namespace bladesail::optim {

/// Constraint values c_j ≤ this count as satisfied.
inline constexpr double kFeasibilityTolerance = 1e-6;

/// One design point as a driver sees it.
struct PointValue {
  bool ok = true;
  std::string failure;              ///< Why not ok.
  std::vector<double> terms;        ///< Objective terms (1, or one per case for the epigraph).
  std::vector<double> constraints;  ///< c_j(z) ≤ 0 is feasible.

  /// The objective: the largest term (+inf when not ok or no term).
  double objective() const;
  /// The largest constraint value clipped at 0 (0 when feasible or none).
  double max_violation() const;
  bool feasible() const { return ok && max_violation() <= kFeasibilityTolerance; }
};

using BatchEvaluator =
    std::function<std::vector<PointValue>(const std::vector<std::vector<double>>& z)>;

enum class DriverTermination {
  kConverged,         ///< The algorithm's own stop criterion (ftol, xtol, tol) was met.
  kCompleted,         ///< A design of experiments evaluated every point.
  kMaxEvaluations,    ///< The evaluation budget is spent.
  kMaxWallTime,       ///< max_wall_time_s elapsed.
  kInterrupted,       ///< should_stop() (Ctrl-C / SIGTERM).
  kEvaluationFailed,  ///< A design point failed under the failure policy.
  kSolverFailure,     ///< The algorithm failed (Ipopt or NLopt error status).
};

/// "converged", "completed", "max_evaluations", ... (for files and messages).
const char* termination_name(DriverTermination t);

/// The problem in scaled variables.
struct DriverProblem {
  std::vector<double> lower, upper;  ///< Box in z (lower is 0 by construction).
  std::vector<double> initial;       ///< The baseline design in z.
  std::size_t terms = 1;             ///< PointValue::terms size.
  std::size_t constraints = 0;       ///< PointValue::constraints size.
  /// Linear constraints a·z + b ≤ 0 among the constraints: their indices in
  /// PointValue::constraints (all others are nonlinear in z).
  std::vector<std::size_t> linear_constraints;
  BatchEvaluator evaluate;
  /// Stop request (may be empty: never stop); stop_reason() then says why:
  /// kInterrupted or kMaxWallTime.
  std::function<bool()> should_stop;
  std::function<DriverTermination()> stop_reason;
};

/// What a driver returns: why it stopped and the best point it evaluated.
/// Best is by feasibility first (a feasible point beats any infeasible one),
/// then by objective among feasible points, by max_violation among infeasible
/// ones; ties keep the earlier point.
struct DriverResult {
  DriverTermination termination = DriverTermination::kCompleted;
  std::string message;  ///< The algorithm's own words (NLopt/Ipopt status), or the failure.
  std::optional<std::vector<double>> best_z;  ///< Unset when nothing was evaluated.
  PointValue best;
  long evaluations = 0;  ///< Design points passed to evaluate().
};

/// True when `candidate` is better than `incumbent` by the order of
/// DriverResult (a point that is not ok is never better).
bool better_point(const PointValue& candidate, const PointValue& incumbent);

/// Keeps the best of the points offered (the order of DriverResult).
class BestPoint {
 public:
  void offer(const std::vector<double>& z, const PointValue& v);
  const std::optional<std::vector<double>>& z() const { return z_; }
  const PointValue& value() const { return value_; }

 private:
  std::optional<std::vector<double>> z_;
  PointValue value_;
};

/// Runs the study's driver (options.algorithm) on the problem: dispatches to
/// the functions below. Throws std::invalid_argument for an unknown algorithm.
DriverResult run_driver(const DriverProblem& problem, const DriverOptions& options);

/// NLopt: nlopt_cobyla, nlopt_bobyqa, nlopt_sbplx, nlopt_direct_l,
/// nlopt_crs2_lm, nlopt_isres, nlopt_mlsl (optim/nlopt_driver.cpp).
DriverResult run_nlopt(const DriverProblem& problem, const DriverOptions& options);
/// Ipopt on the epigraph form with finite-difference gradients evaluated as
/// one batch per gradient (optim/ipopt_driver.cpp).
DriverResult run_ipopt(const DriverProblem& problem, const DriverOptions& options);
/// Designs of experiments: doe_full_factorial, doe_lhs, doe_oat, evaluated as
/// batches (optim/doe_driver.cpp).
DriverResult run_doe(const DriverProblem& problem, const DriverOptions& options);

}  // namespace bladesail::optim
