// The torque-driven drivetrain against closed-form solutions of
// I Ω̇ = Q_e − Q_L − Q_b with the stick (brake) and governor switching:
// constant torque (linear run-up, governor capture), quadratic drag (tanh run-up,
// second-order convergence), brake-only run-down (rest at I Ω₀/Q_b), brake-on
// start (breakaway where Q_e(t) = Q_b, then the quadratic ramp), brake release,
// a speed-scheduled engine (exponential approach) and loads that would turn the
// rotor backwards (Ω ≥ 0 always). Heun's method is exact when Ω is a quadratic
// in t (the acceleration is affine in t and independent of Ω), so those cases
// are checked to rounding; the others by their convergence order.
#include <algorithm>
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "operation/drivetrain.hpp"

namespace bladesail::operation {
namespace {

constexpr double kOmega0 = 27.65;  // rad/s (H-46); any positive value would do
constexpr double kId = 1000.0;     // kg·m², drivetrain
constexpr double kIb = 500.0;      // kg·m², blades
constexpr double kI = kId + kIb;

double no_load(double, double) { return 0.0; }

Drivetrain engine(double torque_N_m, double step_s) {
  Drivetrain d;
  d.inertia_kg_m2 = kId;
  d.engine_torque_N_m = Schedule(torque_N_m);
  d.time_step_s = step_s;
  return d;
}

double event_time(const DrivetrainSolution& s, DrivetrainEvent::Kind kind) {
  for (const auto& e : s.events) {
    if (e.kind == kind) return e.time_s;
  }
  return -1.0;
}

int event_count(const DrivetrainSolution& s, DrivetrainEvent::Kind kind) {
  return static_cast<int>(std::count_if(s.events.begin(), s.events.end(),
                                        [kind](const auto& e) { return e.kind == kind; }));
}

/// max over the solution points of |f − exact(t)|.
template <class F>
double max_point_error(const DrivetrainSolution& s, const F& exact) {
  double e = 0.0;
  for (std::size_t i = 0; i < s.time_s.size(); ++i) {
    e = std::max(e, std::abs(s.fraction[i] - exact(s.time_s[i])));
  }
  return e;
}

void expect_within_bounds(const DrivetrainSolution& s, double governed) {
  for (std::size_t i = 0; i < s.time_s.size(); ++i) {
    ASSERT_GE(s.fraction[i], 0.0) << s.time_s[i];
    ASSERT_LE(s.fraction[i], governed) << s.time_s[i];
    if (i > 0) {
      ASSERT_GT(s.time_s[i], s.time_s[i - 1]);
    }
  }
}

TEST(Drivetrain, ConstantTorqueRunsUpLinearlyThenTheGovernorHolds) {
  // Ω = Q t / I until Ω₀ at t_g = I Ω₀ / Q = 20.7375 s, then held. The step
  // 0.013 s does not divide t_g, so the capture is located inside a step.
  const double q = 2000.0, tg = kI * kOmega0 / q;
  const DrivetrainSolution s = integrate_drivetrain(engine(q, 0.013), kOmega0, kIb, no_load, 30.0);
  expect_within_bounds(s, 1.0);
  EXPECT_NEAR(event_time(s, DrivetrainEvent::Kind::kGovernorCapture), tg, 1e-12);
  EXPECT_EQ(s.events.size(), 2u);  // breakaway at t = 0 (no brake), capture
  EXPECT_EQ(event_time(s, DrivetrainEvent::Kind::kBreakaway), 0.0);
  const double err =
      max_point_error(s, [&](double t) { return std::min(1.0, q * t / (kI * kOmega0)); });
  EXPECT_LT(err, 1e-13);
  EXPECT_EQ(s.time_s.back(), 30.0);
  EXPECT_EQ(s.fraction.back(), 1.0);
  // The profile reproduces the line away from the capture step (PCHIP of
  // collinear points) and is flat after it.
  const RotorSpeedProfile p = s.profile();
  EXPECT_NEAR(p.fraction(7.3456), q * 7.3456 / (kI * kOmega0), 1e-13);
  EXPECT_NEAR(p.fraction_rate(7.3456), q / (kI * kOmega0), 1e-13);
  EXPECT_EQ(p.fraction(25.0), 1.0);
  EXPECT_EQ(p.fraction_rate(25.0), 0.0);
  EXPECT_EQ(p.end_s(), 30.0);
}

/// Ω = Ω∞ tanh(t/τ) for I Ω̇ = Q − kΩ², Ω∞ = √(Q/k), τ = I/√(Qk).
struct QuadraticDrag {
  double q = 3000.0, omega_inf;
  double k() const { return q / (omega_inf * omega_inf); }
  double tau() const { return kI * omega_inf / q; }
  double fraction(double t) const { return omega_inf * std::tanh(t / tau()) / kOmega0; }
  double rate(double t) const {
    const double c = std::cosh(t / tau());
    return omega_inf / (tau() * c * c) / kOmega0;
  }
  DrivetrainSolution solve(double h, double duration) const {
    const double kk = k();
    return integrate_drivetrain(
        engine(q, h), kOmega0, kIb, [kk](double, double w) { return kk * w * w; }, duration);
  }
};

TEST(Drivetrain, QuadraticDragGivesTheTanhRunUpAtSecondOrder) {
  // Ω∞ = 0.9 Ω₀ (governor never reached), τ = 12.44 s, over 40 s. The error
  // is required to fall by 4 ± 10 % per halving of the step (Heun: order 2)
  // and to be below 1e-5 (0.001 %NR, 1/50 of the default fixed-point
  // tolerance) at the default step of 0.01 s.
  const QuadraticDrag drag{3000.0, 0.9 * kOmega0};
  double previous_points = 0.0, previous_profile = 0.0, previous_rate = 0.0;
  for (double h : {0.04, 0.02, 0.01, 0.005}) {
    const DrivetrainSolution s = drag.solve(h, 40.0);
    expect_within_bounds(s, 1.0);
    const double points = max_point_error(s, [&](double t) { return drag.fraction(t); });
    // Between the points: the PCHIP profile and its derivative, at the step mid-points.
    const RotorSpeedProfile p = s.profile();
    double profile = 0.0, rate = 0.0;
    for (double t = 0.5 * h; t < 40.0; t += h) {
      profile = std::max(profile, std::abs(p.fraction(t) - drag.fraction(t)));
      if (t > 4 * h) rate = std::max(rate, std::abs(p.fraction_rate(t) - drag.rate(t)));
    }
    if (previous_points > 0.0) {
      EXPECT_NEAR(previous_points / points, 4.0, 0.4) << h;
      EXPECT_NEAR(previous_profile / profile, 4.0, 0.4) << h;
      EXPECT_NEAR(previous_rate / rate, 4.0, 0.4) << h;
    }
    if (h == 0.01) {
      EXPECT_LT(points, 1e-5);
      EXPECT_LT(profile, 1e-5);
    }
    previous_points = points;
    previous_profile = profile;
    previous_rate = rate;
  }
}

TEST(Drivetrain, QuadraticDragGovernorCaptureTimeConvergesAtSecondOrder) {
  // Ω∞ = 1.2 Ω₀: the governor catches the tanh run-up at t_g = τ atanh(1/1.2).
  const QuadraticDrag drag{3000.0, 1.2 * kOmega0};
  const double tg = drag.tau() * std::atanh(kOmega0 / drag.omega_inf);
  double previous = 0.0;
  for (double h : {0.04, 0.02, 0.01}) {
    const DrivetrainSolution s = drag.solve(h, 30.0);
    expect_within_bounds(s, 1.0);
    const double err = std::abs(event_time(s, DrivetrainEvent::Kind::kGovernorCapture) - tg);
    if (previous > 0.0) {
      EXPECT_NEAR(previous / err, 4.0, 0.4) << h;
    }
    if (h == 0.01) {
      EXPECT_LT(err, 1e-4);  // s; vs a step of 1e-2 s
    }
    previous = err;
    // Held at exactly Ω₀ after the capture.
    for (std::size_t i = 0; i < s.time_s.size(); ++i) {
      if (s.time_s[i] > tg + 1e-3) {
        ASSERT_EQ(s.fraction[i], 1.0);
      }
    }
  }
}

TEST(Drivetrain, ALoadPulseAtTheGovernedSpeedReleasesAndRecaptures) {
  // Q_e = 2000 N·m holds Ω₀ (reached at 20.74 s); a load pulse
  // Q_L = 4000 sin(π(t − 25)/4) on [25, 29] s exceeds it from t_r = 25 + 2/3 s
  // (sin = 1/2): the governor releases, I Ω̇ = Q_e − Q_L, and Ω returns to Ω₀
  // at the root t_c of ∫_{t_r}^{t} (Q_e − Q_L) = 0, where it is caught again.
  // The load has kinks at 25 and 29 s, which are step boundaries.
  // Ω does not enter the equation: Heun is the trapezoidal rule, whose error in
  // Ω is (h²/12)(Ω̈(t) − Ω̈(t_r)), ≤ (h²/12)·2·1000π/I, i.e. a time error of
  // that over Ω̇(t_c); allowed: that bound, and order 2 between h and h/2.
  const double pi = std::numbers::pi, qe = 2000.0, tr = 25.0 + 2.0 / 3.0;
  auto phase = [pi](double t) { return pi * (t - 25.0) / 4.0; };
  auto load = [&](double t, double) {
    return t > 25.0 && t < 29.0 ? 4000.0 * std::sin(phase(t)) : 0.0;
  };
  // ∫_{t_r}^{29} (Q_e − Q_L) dτ < 0: the speed is still below Ω₀ when the
  // pulse ends; after it Q_e alone restores it, at t_c = 29 − impulse / Q_e.
  const double impulse =
      qe * (29.0 - tr) + (16000.0 / pi) * (std::cos(phase(29.0)) - std::cos(pi / 6.0));
  ASSERT_LT(impulse, 0.0);
  const double tc = 29.0 - impulse / qe;  // 30.42 s
  const double rate_c = qe / kI;          // Ω̇ at t_c, rad/s²
  double previous = 0.0;
  for (double h : {0.02, 0.01}) {
    const DrivetrainSolution s = integrate_drivetrain(engine(qe, h), kOmega0, kIb, load, 35.0);
    expect_within_bounds(s, 1.0);
    ASSERT_EQ(event_count(s, DrivetrainEvent::Kind::kGovernorRelease), 1);
    ASSERT_EQ(event_count(s, DrivetrainEvent::Kind::kGovernorCapture), 2);
    EXPECT_NEAR(event_time(s, DrivetrainEvent::Kind::kGovernorRelease), tr, 1e-9);
    const double capture = s.events.back().time_s;
    const double err = std::abs(capture - tc);
    EXPECT_LT(err, (h * h / 12.0) * 2.0 * 1000.0 * pi / kI / rate_c) << h;
    if (previous > 0.0) {
      EXPECT_NEAR(previous / err, 4.0, 0.4);
    }
    previous = err;
  }
}

TEST(Drivetrain, BrakeOnlyRunDownStopsAtIOmegaOverQAndStaysAtRest) {
  // Disengagement, engine declutched, constant brake: Ω = Ω₀ − Q_b t / I, rest
  // at I Ω₀ / Q_b = 13.825 s (mid-step for h = 0.01), then static friction.
  Drivetrain d = engine(0.0, 0.01);
  d.brake_torque_N_m = Schedule(3000.0);
  d.initial_fraction = 1.0;
  const double rest = kI * kOmega0 / 3000.0;
  const DrivetrainSolution s = integrate_drivetrain(d, kOmega0, kIb, no_load, 20.0);
  expect_within_bounds(s, 1.0);
  ASSERT_EQ(s.events.size(), 2u);  // leaves the governed speed at t = 0, comes to rest
  EXPECT_EQ(s.events[0].kind, DrivetrainEvent::Kind::kGovernorRelease);
  EXPECT_EQ(s.events[0].time_s, 0.0);
  EXPECT_EQ(s.events[1].kind, DrivetrainEvent::Kind::kRest);
  EXPECT_NEAR(s.events[1].time_s, rest, 1e-12);
  const double err = max_point_error(
      s, [&](double t) { return std::max(0.0, 1.0 - 3000.0 * t / (kI * kOmega0)); });
  EXPECT_LT(err, 1e-13);
  const RotorSpeedProfile p = s.profile();
  for (double t = 0.0; t <= 20.0; t += 0.001) {
    ASSERT_GE(p.fraction(t), 0.0) << t;
    if (t >= rest) {
      ASSERT_EQ(p.fraction(t), 0.0) << t;
    }
  }
  EXPECT_GT(p.fraction(rest - 1e-6), 0.0);
}

TEST(Drivetrain, BrakeOnStartBreaksAwayWhenTheEngineTorqueExceedsTheBrake) {
  // Q_e = r t (r = 1000 N·m/s) against a brake of 5123 N·m: stuck until
  // t_b = Q_b / r = 5.123 s, then I Ω̇ = r (t − t_b), Ω = r (t − t_b)² / (2I),
  // caught by the governor at t_b + √(2 I Ω₀ / r). Ω is quadratic in t, so
  // Heun and its dense output are exact.
  Drivetrain d = engine(0.0, 0.01);
  d.engine_torque_N_m = Schedule(Schedule::Against::kTime, {0.0, 100.0}, {0.0, 1e5});
  d.brake_torque_N_m = Schedule(5123.0);
  const double r = 1000.0, tb = 5.123, tg = tb + std::sqrt(2.0 * kI * kOmega0 / r);
  const DrivetrainSolution s = integrate_drivetrain(d, kOmega0, kIb, no_load, 20.0);
  expect_within_bounds(s, 1.0);
  ASSERT_EQ(s.events.size(), 2u);
  EXPECT_NEAR(event_time(s, DrivetrainEvent::Kind::kBreakaway), tb, 1e-12);
  EXPECT_NEAR(event_time(s, DrivetrainEvent::Kind::kGovernorCapture), tg, 1e-12);
  auto exact = [&](double t) {
    if (t <= tb) return 0.0;
    return std::min(1.0, r * (t - tb) * (t - tb) / (2.0 * kI * kOmega0));
  };
  EXPECT_LT(max_point_error(s, exact), 1e-13);
  for (std::size_t i = 0; i < s.time_s.size() && s.time_s[i] < tb; ++i) {
    ASSERT_EQ(s.fraction[i], 0.0);  // the brake holds: no creep, no oscillation
  }
}

TEST(Drivetrain, BrakeReleasedInTimeAgainstAConstantEngineTorque) {
  // Q_e = 4000 N·m; brake 6000 N·m until 2 s, released linearly to 0 at 4 s:
  // breakaway where 6000 − 3000 (t − 2) = 4000, t_b = 8/3 s; then
  // I Ω̇ = 3000 (t − t_b) up to 4 s and I Ω̇ = 4000 after.
  Drivetrain d = engine(4000.0, 0.01);
  d.brake_torque_N_m = Schedule(Schedule::Against::kTime, {0.0, 2.0, 4.0}, {6000.0, 6000.0, 0.0});
  const double tb = 8.0 / 3.0, w4 = 1500.0 * (4.0 - tb) * (4.0 - tb) / kI;
  auto exact = [&](double t) {
    if (t <= tb) return 0.0;
    if (t <= 4.0) return 1500.0 * (t - tb) * (t - tb) / kI / kOmega0;
    return (w4 + 4000.0 * (t - 4.0) / kI) / kOmega0;
  };
  const DrivetrainSolution s = integrate_drivetrain(d, kOmega0, kIb, no_load, 10.0);
  expect_within_bounds(s, 1.0);
  EXPECT_NEAR(event_time(s, DrivetrainEvent::Kind::kBreakaway), tb, 1e-12);
  EXPECT_LT(max_point_error(s, exact), 1e-12);
}

TEST(Drivetrain, SpeedScheduledEngineApproachesExponentially) {
  // Q_e = Q₀ (1 − Ω/Ω∞) given against %NR (breakpoints 0 and 100 %NR, values
  // Q₀ and 0.2 Q₀ for Ω∞ = 1.25 Ω₀): Ω = Ω∞ (1 − e^(−t/τ)), τ = I Ω∞ / Q₀;
  // governed at 90 %NR, reached at t_g = τ ln(1/(1 − 0.9/1.25)).
  const double q0 = 5000.0, winf = 1.25 * kOmega0, tau = kI * winf / q0;
  Drivetrain d = engine(0.0, 0.01);
  d.engine_torque_N_m = Schedule(Schedule::Against::kRotorSpeedPct, {0.0, 100.0}, {q0, 0.2 * q0});
  d.governed_fraction = 0.9;
  const double tg = tau * std::log(1.0 / (1.0 - 0.9 / 1.25));
  const DrivetrainSolution s = integrate_drivetrain(d, kOmega0, kIb, no_load, 30.0);
  expect_within_bounds(s, 0.9);
  const double err = max_point_error(
      s, [&](double t) { return std::min(0.9, winf * (1.0 - std::exp(-t / tau)) / kOmega0); });
  // Heun's global error for ẏ = (y∞ − y)/τ to leading order: the per-step
  // error (h/τ)³/6 of the decaying part accumulates to t h² e^(−t/τ) y∞/(6τ³),
  // at most h² y∞/(6e τ²) (at t = τ) = 7.1e-8; at t_g it is 6.9e-8, a capture
  // time error of that over the slope (y∞ − 0.9)/τ, 2.0e-6 s. Allowed: 10 %
  // above these leading-order values.
  const double h = d.time_step_s;
  const double bound = h * h * 1.25 / (6.0 * std::numbers::e * tau * tau);
  const double at_tg = tg * h * h * std::exp(-tg / tau) * 1.25 / (6.0 * tau * tau * tau);
  EXPECT_LT(err, 1.1 * bound);
  EXPECT_NEAR(event_time(s, DrivetrainEvent::Kind::kGovernorCapture), tg,
              1.1 * at_tg / ((1.25 - 0.9) / tau));
}

TEST(Drivetrain, ALoadThatWouldTurnTheRotorBackwardsLeavesItAtRest) {
  // A constant opposing torque of 2000 N·m (no brake, no engine) stops the
  // rotor at I Ω₀ / Q_L and would then turn it backwards: it stays at rest.
  Drivetrain d = engine(0.0, 0.01);
  d.initial_fraction = 1.0;
  const DrivetrainSolution s = integrate_drivetrain(
      d, kOmega0, kIb, [](double, double) { return 2000.0; }, 40.0);
  expect_within_bounds(s, 1.0);
  EXPECT_NEAR(event_time(s, DrivetrainEvent::Kind::kRest), kI * kOmega0 / 2000.0, 1e-12);
  EXPECT_EQ(event_count(s, DrivetrainEvent::Kind::kBreakaway), 0);
  EXPECT_EQ(event_count(s, DrivetrainEvent::Kind::kRest), 1);
  EXPECT_EQ(s.fraction.back(), 0.0);
}

TEST(Drivetrain, AnAlternatingLoadRectifiesTheRotorSpeed) {
  // From rest, no brake, Q_L = A sin ωt: held at rest while the load pushes
  // backwards (t < π/ω), then Ω = A (1 + cos ωt) / (I ω), which touches 0
  // tangentially at 3π/ω (and every 2π/ω after) and rises again: the solution
  // must stay ≥ 0 without chattering at the touch points. Ω does not enter the
  // equation, so Heun is the trapezoidal rule on Ω̇ = −(A/I) sin ωt, whose error
  // is (h²/12)(Ω̈(t) − Ω̈(π/ω)) + O(h⁴), at most h² A ω / (6I) = 1.67e-5 rad/s;
  // allowed: 5 % above that.
  const double a = 3000.0, w = 0.5;
  Drivetrain d = engine(0.0, 0.01);
  const DrivetrainSolution s = integrate_drivetrain(
      d, kOmega0, kIb, [=](double t, double) { return a * std::sin(w * t); }, 40.0);
  expect_within_bounds(s, 1.0);
  auto exact = [&](double t) {
    const double pi = std::numbers::pi;
    return t < pi / w ? 0.0 : a * (1.0 + std::cos(w * t)) / (kI * w * kOmega0);
  };
  EXPECT_NEAR(event_time(s, DrivetrainEvent::Kind::kBreakaway), std::numbers::pi / w, 1e-9);
  EXPECT_LT(max_point_error(s, exact) * kOmega0, 1.05 * 0.01 * 0.01 * a * w / (6.0 * kI));
  // No chattering: at most one stick (and breakaway) per touch point, 3π/ω and 5π/ω.
  EXPECT_LE(event_count(s, DrivetrainEvent::Kind::kRest), 2);
  EXPECT_LE(event_count(s, DrivetrainEvent::Kind::kBreakaway), 3);
}

TEST(Drivetrain, UnloadedFirstGuessAndSpeedDifference) {
  // The unloaded solution ignores the blades: Ω = Q t / I_d.
  const Drivetrain d = engine(2000.0, 0.01);
  const RotorSpeedProfile p = drive_unloaded(d, kOmega0, 20.0);
  EXPECT_NEAR(p.fraction(5.0), 2000.0 * 5.0 / (kId * kOmega0), 1e-13);
  const RotorSpeedProfile loaded = drive(d, kOmega0, kIb, no_load, 20.0);
  EXPECT_NEAR(loaded.fraction(5.0), 2000.0 * 5.0 / (kI * kOmega0), 1e-13);
  // Largest difference up to 13.825 s (unloaded capture) is there: 100 % − loaded.
  const double tg = kId * kOmega0 / 2000.0;
  EXPECT_NEAR(max_speed_difference_pct(p, loaded, 20.0, 0.01),
              100.0 * (1.0 - 2000.0 * tg / (kI * kOmega0)), 0.05);
}

TEST(Drivetrain, ValidateExplainsWhatIsWrong) {
  Drivetrain d = engine(100.0, 0.01);
  EXPECT_EQ(d.validate(), "");
  d.inertia_kg_m2 = -1.0;
  EXPECT_NE(d.validate().find("inertia must be positive"), std::string::npos);
  d = engine(100.0, 0.01);
  d.initial_fraction = 1.1;
  EXPECT_NE(d.validate().find("initial speed"), std::string::npos);
  d = engine(100.0, 0.01);
  d.brake_torque_N_m = Schedule(-5.0);
  EXPECT_NE(d.validate().find("brake torque must be finite and nonnegative"), std::string::npos);
  EXPECT_THROW((void)integrate_drivetrain(d, kOmega0, 0.0, no_load, 1.0), std::invalid_argument);
  EXPECT_THROW((void)integrate_drivetrain(engine(1.0, 0.01), kOmega0, -1.0, no_load, 1.0),
               std::invalid_argument);
}

}  // namespace
}  // namespace bladesail::operation
