// One-step time integrators for a SecondOrderSystem.
//
//  * RK4: classical fourth-order Runge–Kutta on the first-order form
//    y = (q, q̇); explicit, so the step must resolve the stiffest retained
//    mode (a blade pressed on a stiff stop included).
//  * Newmark / Bossak–Newmark (implicit, second order): with Bossak
//    parameter α_B ∈ [−1/3, 0], γ = 1/2 − α_B, β = (1 − α_B)²/4, and the
//    inertia evaluated as (1 − α_B) M q̈ₙ₊₁ + α_B M q̈ₙ. α_B = 0 is the average
//    acceleration rule (β = 1/4, γ = 1/2): unconditionally stable and
//    non-dissipative for linear systems. α_B < 0 damps high frequencies; the
//    spectral radius at ωh → ∞ is (1 + α_B)/(1 − α_B).
//    Each step solves the nonlinear residual for q̈ₙ₊₁ by Newton iterations.
//
// Steppers own their workspace (no allocation per step after the first).
#pragma once

#include <string>

#include "dynamics/second_order_system.hpp"

namespace bladesail::dynamics {

/// Outcome of one step.
struct StepResult {
  bool ok = true;
  int iterations = 0;   ///< Newton iterations (0 for explicit schemes).
  std::string failure;  ///< Why the step failed, if it did.
};

class Rk4Stepper {
 public:
  /// Advances `s` (with s.a consistent with s.q, s.v) by h; updates s.a too.
  StepResult step(SecondOrderSystem& system, MotionState& s, double h);
  /// Sets s.a = M⁻¹ F(t, q, v).
  void initialize(SecondOrderSystem& system, MotionState& s);

 private:
  void derivative(SecondOrderSystem& system, double t, const Eigen::VectorXd& q,
                  const Eigen::VectorXd& v, Eigen::VectorXd& a);
  Eigen::VectorXd q_, v_, kq_[4], kv_[4], f_;
};

struct NewmarkOptions {
  double bossak_alpha = 0.0;  ///< α_B ∈ [−1/3, 0]; 0 = average acceleration.
  int max_iterations = 25;
  /// Converged when ‖Δq‖∞ ≤ abs_tolerance + rel_tolerance ‖q‖∞.
  double abs_tolerance = 1e-8;
  double rel_tolerance = 1e-6;
  /// If positive and the system has an accuracy measure: converged when the
  /// last update β h² Δq̈ measures at most this (replaces the two above).
  /// For the blade systems the measure is the tip deflection over R and the
  /// hinge angles (rad): 1e-6 is 0.0001 %R, a thousandth of the accuracy the
  /// metrics are reported to, where ‖q‖-relative tolerances on modal
  /// amplitudes asked for a hundred times more (one Newton iteration per step).
  double measure_tolerance = 1e-6;
  /// Refactor the tangent every iteration (full Newton) or once per step.
  bool full_newton = true;

  double beta() const { return 0.25 * (1.0 - bossak_alpha) * (1.0 - bossak_alpha); }
  double gamma() const { return 0.5 - bossak_alpha; }
  /// Empty if valid, else what is wrong.
  std::string validate() const;
};

class NewmarkStepper {
 public:
  explicit NewmarkStepper(NewmarkOptions options = {}) : options_(options) {}
  /// Advances `s` by h. On failure `s` is left unchanged.
  StepResult step(SecondOrderSystem& system, MotionState& s, double h);
  /// Sets s.a from equilibrium M a = F at (t, q, v).
  void initialize(SecondOrderSystem& system, MotionState& s);
  const NewmarkOptions& options() const { return options_; }
  NewmarkOptions& options() { return options_; }
  /// The local displacement error of the last successful step,
  /// h² (β − 1/6) (q̈ₙ₊₁ − q̈ₙ) (Zienkiewicz & Xie 1991).
  const Eigen::VectorXd& local_error() const { return error_; }

 private:
  void predict(const MotionState& s, double h, const Eigen::VectorXd& a_next);
  bool converged(const SecondOrderSystem& system, double h) const;
  NewmarkOptions options_;
  Eigen::VectorXd a_, q_, v_, r_, f_, ma_, da_, man_, error_;
  // The last successful step's start acceleration, length and end time: a
  // step that starts where it ended extrapolates the acceleration linearly
  // (a re-taken step, or one after initialize, predicts it constant).
  Eigen::VectorXd a_previous_;
  double h_previous_ = 0.0, t_previous_end_ = 0.0;
};

}  // namespace bladesail::dynamics
