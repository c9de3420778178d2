#include "dynamics/event_driver.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace bladesail::dynamics {

std::string EventDriverOptions::validate() const {
  if (!(azimuth_step_rad > 0.0)) return "azimuth_step_rad must be positive";
  if (!(max_time_step_s > 0.0)) return "max_time_step_s must be positive";
  if (!(min_time_step_s > 0.0 && min_time_step_s < max_time_step_s)) {
    return "min_time_step_s must be positive and below max_time_step_s";
  }
  if (!(event_time_tolerance_s > 0.0)) return "event_time_tolerance_s must be positive";
  if (!std::isfinite(step_error_tolerance)) return "step_error_tolerance must be finite";
  return scheme == Scheme::kNewmark ? newmark.validate() : "";
}

namespace {

constexpr double kTarget = 0.5;
constexpr double kGrowth = 1.5;

/// One step of the chosen scheme, the two steppers behind one call.
class Stepper {
 public:
  explicit Stepper(const EventDriverOptions& o) : scheme_(o.scheme), newmark_(o.newmark) {
    // Error-controlled steps: Newton converges to a hundredth of the step's
    // error tolerance in the same measure, not to a fixed fraction of ‖q‖.
    double& newton = newmark_.options().measure_tolerance;
    if (o.step_error_tolerance > 0.0 && newton > 0.0) {
      newton = std::min(newton, 0.01 * o.step_error_tolerance);
    }
  }
  void initialize(SecondOrderSystem& m, MotionState& s) {
    scheme_ == Scheme::kRk4 ? rk4_.initialize(m, s) : newmark_.initialize(m, s);
  }
  StepResult step(SecondOrderSystem& m, MotionState& s, double h) {
    return scheme_ == Scheme::kRk4 ? rk4_.step(m, s, h) : newmark_.step(m, s, h);
  }
  /// The last step's error in the model's measure, or a negative number if
  /// there is no estimate (RK4, or a model without a measure).
  double error(const EventModel& m) const {
    return scheme_ == Scheme::kRk4 ? -1.0 : m.displacement_error(newmark_.local_error());
  }

 private:
  Scheme scheme_;
  Rk4Stepper rk4_;
  NewmarkStepper newmark_;
};

struct Crossing {
  int index = -1;
  double fraction = 2.0;  ///< Linear estimate of where in the step it happens.
};

/// The event whose sign changed first (by linear interpolation), if any.
Crossing first_crossing(const std::vector<double>& g0, const std::vector<double>& g1) {
  Crossing c;
  for (std::size_t i = 0; i < g0.size(); ++i) {
    if ((g0[i] > 0.0) == (g1[i] > 0.0)) continue;
    const double f = g0[i] / (g0[i] - g1[i]);
    if (f < c.fraction) c = Crossing{static_cast<int>(i), f};
  }
  return c;
}

void evaluate_events(const EventModel& m, const MotionState& s, std::vector<double>& g) {
  g.resize(static_cast<std::size_t>(m.event_count()));
  for (int i = 0; i < m.event_count(); ++i)
    g[static_cast<std::size_t>(i)] = m.event(i, s.t, s.q, s.v);
}

}  // namespace

DriverOutcome integrate(EventModel& model, MotionState& s, double t_end,
                        const std::function<double(double)>& rotor_speed,
                        const EventDriverOptions& options,
                        const std::function<void(const MotionState&)>& observe,
                        const std::atomic<bool>* cancel) {
  DriverOutcome out;
  Stepper stepper(options);
  model.begin_step(s);
  model.accept(s);
  stepper.initialize(model, s);
  observe(s);
  std::vector<double> g0, g1;
  MotionState trial;
  // The error controller's proposal for the next step. It aims at half the
  // tolerance, so the step-to-step scatter of the estimate rarely rejects a
  // step; the bounds keep a smooth stretch from growing the step by more
  // than kGrowth per step and an outlier from cutting it by more than 5×.
  double h_err = options.max_time_step_s;
  const bool controlled = options.step_error_tolerance > 0.0 && options.scheme == Scheme::kNewmark;
  auto factor = [&](double err) {
    const double ratio = err > 0.0 ? kTarget * options.step_error_tolerance / err : 1e3;
    return std::clamp(std::cbrt(ratio), 0.2, kGrowth);
  };
  auto fail = [&](std::string why) {
    out.ok = false;
    out.failure = std::move(why);
    out.failure_time_s = s.t;
    return out;
  };
  while (s.t < t_end - 1e-12) {
    if (model.begin_step(s)) stepper.initialize(model, s);
    model.accept(s);
    const double omega = std::max(rotor_speed(s.t), 0.0);
    double h = std::min(options.max_time_step_s, t_end - s.t);
    if (omega > 0.0) h = std::min(h, options.azimuth_step_rad / omega);
    if (controlled) h = std::min(h, h_err);
    if (options.scheme == Scheme::kRk4) {
      if (const double w = model.max_frequency(s); w > 0.0)
        h = std::min(h, options.explicit_stability / w);
    }
    evaluate_events(model, s, g0);
    // Take the step, halving it while it fails.
    StepResult r;
    for (;;) {
      trial = s;
      r = stepper.step(model, trial, h);
      out.stats.newton_iterations += r.iterations;
      if (r.ok && controlled) {
        const double err = stepper.error(model);
        const bool above_minimum = h > 2.0 * options.min_time_step_s;
        if (err > options.step_error_tolerance && above_minimum) {
          ++out.stats.rejected_steps;
          h *= std::min(factor(err), 0.9);
          continue;
        }
        if (err >= 0.0) h_err = h * factor(err);
      }
      if (r.ok) break;
      ++out.stats.rejected_steps;
      h *= 0.5;
      if (h < options.min_time_step_s) return fail(r.failure + " (step cut below the minimum)");
    }
    evaluate_events(model, trial, g1);
    Crossing c = first_crossing(g0, g1);
    if (c.index >= 0) {
      // Illinois iterations on the step length: lo keeps the old sign, hi the new.
      const auto i = static_cast<std::size_t>(c.index);
      double lo = 0.0, hi = h, g_lo = g0[i], g_hi = g1[i];
      int side = 0;
      MotionState at_hi = trial;
      for (int it = 0;
           it < options.max_event_iterations && hi - lo > options.event_time_tolerance_s; ++it) {
        double mid = lo + (hi - lo) * g_lo / (g_lo - g_hi);
        mid = std::clamp(mid, lo + 0.01 * (hi - lo), hi - 0.01 * (hi - lo));
        trial = s;
        r = stepper.step(model, trial, mid);
        out.stats.newton_iterations += r.iterations;
        if (!r.ok) return fail("event location: " + r.failure);
        const double g = model.event(c.index, trial.t, trial.q, trial.v);
        if ((g > 0.0) == (g_lo > 0.0)) {
          lo = mid;
          g_lo = g;
          if (side == -1) g_hi *= 0.5;
          side = -1;
        } else {
          hi = mid;
          g_hi = g;
          at_hi = trial;
          if (side == 1) g_lo *= 0.5;
          side = 1;
        }
      }
      trial = at_hi;
      s = trial;
      ++out.stats.events;
      if (model.cross_event(c.index, s)) ++out.stats.impacts;
      stepper.initialize(model, s);
    } else {
      s = trial;
    }
    ++out.stats.steps;
    if (!s.q.allFinite() || !s.v.allFinite()) return fail("non-finite state");
    observe(s);
    if (cancel != nullptr && cancel->load(std::memory_order_relaxed)) return fail("interrupted");
  }
  return out;
}

}  // namespace bladesail::dynamics
