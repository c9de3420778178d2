// Time integration of a model whose force law switches at events (a blade
// touching or leaving a stop, a mode swap), with each event located inside
// the step that crosses it.
//
// Within one step the model's discrete state (which stops are in contact,
// which mode set is active) is frozen, so the residual the integrator solves
// is smooth. After each step the driver evaluates the event functions gᵢ; if
// one changed sign it re-takes the step with a shorter length, found by the
// Illinois (modified regula falsi) method, until the crossing is bracketed to
// `event_time_tolerance_s`, accepts the step that ends just past the crossing
// and lets the model switch (cross_event). This avoids the chattering a stiff
// stop spring sampled too coarsely produces.
//
// Steps: h = min(Δψ / Ω(t), h_max, h_err), cut by halving on a failed step.
// With the implicit scheme h_err is error controlled: after each step the
// local displacement error of Newmark's rule, e = h² (β − 1/6) (q̈ₙ₊₁ − q̈ₙ)
// (Zienkiewicz & Xie 1991), is measured by the model (tip deflection over R,
// hinge angles); a step whose error exceeds the tolerance is taken again
// shorter, and the next step is h (tol/err)^(1/3) with a safety factor and
// growth bounds. Δψ and h_max are then upper bounds, not the step.
#pragma once

#include <atomic>
#include <functional>
#include <string>

#include "dynamics/integrators.hpp"

namespace bladesail::dynamics {

class EventModel : public SecondOrderSystem {
 public:
  virtual int event_count() const = 0;
  /// gᵢ(t, q, v): its sign says on which side of event i the state lies.
  virtual double event(int i, double t, const Eigen::VectorXd& q,
                       const Eigen::VectorXd& v) const = 0;
  /// Event i was crossed at `s`: switch the force law, possibly map the state
  /// into another space (resizing it). Returns true if it counts as an impact.
  virtual bool cross_event(int i, MotionState& s) = 0;
  /// Discrete changes scheduled in time (stops retracting with rotor speed),
  /// applied at the start of each step. Returns true if anything changed.
  virtual bool begin_step(MotionState& s) = 0;
  /// `s` is where the next step starts (after any event or scheduled change):
  /// the model commits whatever internal state it integrates alongside
  /// (unsteady aerodynamic states). Trial steps never change the model.
  virtual void accept(const MotionState&) {}
  /// An upper bound of the highest natural frequency at (t, s) (rad/s), for
  /// the stability limit of explicit schemes; 0 if unknown.
  virtual double max_frequency(const MotionState&) const { return 0.0; }
};

enum class Scheme { kRk4, kNewmark };

struct EventDriverOptions {
  Scheme scheme = Scheme::kNewmark;
  NewmarkOptions newmark;
  double azimuth_step_rad = 0.035;  ///< Δψ per step at the current rotor speed (2°).
  double max_time_step_s = 0.005;   ///< Governs at low rotor speed.
  double min_time_step_s = 1e-8;    ///< Below this a failing step ends the run.
  double event_time_tolerance_s = 1e-6;
  /// Newmark: largest local displacement error per step in the model's
  /// measure (dimensionless: tip deflection / R, hinge angles in rad); ≤ 0
  /// turns the error control off (fixed steps min(Δψ/Ω, h_max)).
  double step_error_tolerance = 0.0;
  /// Explicit schemes: h·ω_max is kept below this (RK4 is stable to ≈ 2.78).
  double explicit_stability = 2.0;
  int max_event_iterations = 40;
  std::string validate() const;
};

struct DriverStats {
  long steps = 0;
  long rejected_steps = 0;  ///< Failed steps and steps over the error tolerance.
  long newton_iterations = 0;
  long events = 0;
  long impacts = 0;
};

struct DriverOutcome {
  bool ok = true;
  std::string failure;
  double failure_time_s = 0.0;
  DriverStats stats;
};

/// Integrates `model` from `s` to `t_end`. `rotor_speed(t)` (rad/s, ≥ 0) sets
/// the step; `observe(s)` is called after every accepted step (and once at the
/// start). Never throws for a diverging run: the outcome says why it stopped.
/// Once `cancel` (may be null) is true it stops after the step it is taking,
/// failed with the reason "interrupted" (Ctrl-C).
DriverOutcome integrate(EventModel& model, MotionState& s, double t_end,
                        const std::function<double(double)>& rotor_speed,
                        const EventDriverOptions& options,
                        const std::function<void(const MotionState&)>& observe,
                        const std::atomic<bool>* cancel = nullptr);

}  // namespace bladesail::dynamics
