#include "operation/drivetrain.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace bladesail::operation {

namespace {

/// Mode switches allowed inside one step before the rest of the step is held
/// (guards against chattering when the net torque hovers at a switching level).
constexpr int kMaxSwitchesPerStep = 6;

/// A root of f in the bracket [a, b] (f(a) ≤ 0 < f(b) or the reverse sign pattern),
/// by the Illinois variant of regula falsi: exact in one step for an affine f,
/// superlinear otherwise, and the bracket is never lost.
template <class F>
double bracketed_root(const F& f, double a, double b, double fa, double fb) {
  double c = a;
  const double tol = 1e-14 * std::max({1.0, std::abs(a), std::abs(b)});
  for (int i = 0; i < 100; ++i) {
    c = b - fb * (b - a) / (fb - fa);
    if (!(std::abs(b - a) > tol)) return c;
    const double fc = f(c);
    if (fc == 0.0) return c;
    if ((fc > 0.0) == (fb > 0.0)) {
      fa *= 0.5;  // Illinois: the retained end is down-weighted
    } else {
      a = b;
      fa = fb;
    }
    b = c;
    fb = fc;
  }
  return c;
}

enum class Mode { kRest, kFree, kGoverned };

/// The integration of one drivetrain problem. State: the speed fraction f = Ω/Ω₀
/// and the mode; the free equation is ḟ = (Q_e − Q_L − Q_b)/(I Ω₀).
class Integrator {
 public:
  Integrator(const Drivetrain& d, double omega0, double inertia, const LoadTorque& load)
      : d_(d), omega0_(omega0), inertia_(inertia), load_(load) {}

  DrivetrainSolution run(double duration_s) {
    f_ = d_.initial_fraction;
    mode_ = f_ <= 0.0 ? Mode::kRest : (f_ >= d_.governed_fraction ? Mode::kGoverned : Mode::kFree);
    merge_gap_ = 1e-9 * d_.time_step_s;
    append(0.0, f_);
    const double h = d_.time_step_s;
    const auto steps = static_cast<long>(std::max(1.0, std::ceil(duration_s / h - 1e-9)));
    for (long k = 0; k < steps; ++k) {
      const double t0 = static_cast<double>(k) * h;
      const double t1 = k + 1 == steps ? duration_s : static_cast<double>(k + 1) * h;
      advance(t0, t1);
      append(t1, f_);
    }
    return std::move(out_);
  }

 private:
  /// Free acceleration ḟ at (t, f), the brake acting against forward rotation.
  double rate(double t, double f) const {
    const double pct = 100.0 * f;
    const double net = d_.engine_torque_N_m.value(t, pct) - load_(t, f * omega0_) -
                       d_.brake_torque_N_m.value(t, pct);
    return net / (inertia_ * omega0_);
  }

  void append(double t, double f) {
    if (!out_.time_s.empty() && t - out_.time_s.back() <= merge_gap_) {
      out_.fraction.back() = f;
      return;
    }
    out_.time_s.push_back(t);
    out_.fraction.push_back(f);
  }

  void event(DrivetrainEvent::Kind kind, double t, double f) {
    out_.events.push_back({kind, t});
    append(t, f);
  }

  /// Advances from t to t1, switching modes where the solution does.
  void advance(double t, double t1) {
    for (int switches = 0; t < t1; ++switches) {
      if (switches >= kMaxSwitchesPerStep) {
        return;  // hold the current level for the rest of the step
      }
      t = mode_ == Mode::kFree ? free_step(t, t1) : held_step(t, t1);
    }
  }

  /// At rest or at the governed speed: held while the free acceleration points
  /// into the bound (≤ 0 at rest, ≥ 0 at Ω_g). Returns the time reached.
  double held_step(double t, double t1) {
    const bool rest = mode_ == Mode::kRest;
    const double level = rest ? 0.0 : d_.governed_fraction;
    const double sign = rest ? 1.0 : -1.0;  // leaves when sign·ḟ > 0
    auto leave = [&](double s) { return sign * rate(s, level); };
    const double g0 = leave(t);
    double te = t;
    if (!(g0 > 0.0)) {
      const double g1 = leave(t1);
      if (!(g1 > 0.0)) return t1;  // held to the end of the step
      te = bracketed_root(leave, t, t1, g0, g1);
    }
    mode_ = Mode::kFree;
    f_ = level;
    event(rest ? DrivetrainEvent::Kind::kBreakaway : DrivetrainEvent::Kind::kGovernorRelease, te,
          level);
    return te;
  }

  /// One Heun step from (t, f_) to t1, cut at the first bound it crosses.
  /// Heun's dense output f(t + σ) = f + k1 σ + c σ², c = (k2 − k1)/(2s), is a
  /// second-order approximation inside the step; it locates the crossing.
  double free_step(double t, double t1) {
    const double s = t1 - t, f = f_, fg = d_.governed_fraction;
    const double k1 = rate(t, f);
    // Not clamped to [0, Ω_g]: the free equation is smooth across the bounds, and
    // a clamped predictor would spoil the dense output (and the second-order
    // location of the crossing) in exactly the steps that cross a bound.
    const double predictor = f + s * k1;
    const double k2 = rate(t1, predictor);
    const double f1 = f + 0.5 * s * (k1 + k2);
    if (f1 > 0.0 && f1 < fg) {
      f_ = f1;
      return t1;
    }
    const bool to_rest = f1 <= 0.0;
    const double level = to_rest ? 0.0 : fg;
    const Mode bound = to_rest ? Mode::kRest : Mode::kGoverned;
    const auto kind =
        to_rest ? DrivetrainEvent::Kind::kRest : DrivetrainEvent::Kind::kGovernorCapture;
    const double c = (k2 - k1) / (2.0 * s);
    auto distance = [&](double sigma) { return f + sigma * (k1 + c * sigma) - level; };
    const double d0 = distance(0.0);
    mode_ = bound;
    f_ = level;
    if (d0 == 0.0) {
      // Just left this bound, and the step's net impulse brings it back: held
      // for the rest of the step (the net torque hovers at the switching level).
      event(kind, t, level);
      return t1;
    }
    const double sigma = bracketed_root(distance, 0.0, s, d0, f1 - level);
    event(kind, t + sigma, level);
    return t + sigma;
  }

  const Drivetrain& d_;
  double omega0_, inertia_;
  const LoadTorque& load_;
  double f_ = 0.0, merge_gap_ = 0.0;
  Mode mode_ = Mode::kRest;
  DrivetrainSolution out_;
};

std::string check_torque(const Schedule& s, const char* name) {
  for (double v : s.table().y()) {
    if (!(v >= 0.0) || !std::isfinite(v)) {
      return std::string(name) + " must be finite and nonnegative (got " + std::to_string(v) + ")";
    }
  }
  return "";
}

}  // namespace

std::string Drivetrain::validate() const {
  if (!(inertia_kg_m2 > 0.0) || !std::isfinite(inertia_kg_m2)) {
    return "drivetrain inertia must be positive, got " + std::to_string(inertia_kg_m2);
  }
  if (!(governed_fraction > 0.0 && governed_fraction <= 2.0)) {
    return "governed speed must lie in (0, 200] %NR";
  }
  if (!(initial_fraction >= 0.0 && initial_fraction <= governed_fraction)) {
    return "initial speed must lie between 0 and the governed speed";
  }
  if (!(time_step_s > 0.0) || !std::isfinite(time_step_s)) return "time step must be positive";
  if (!(tolerance_pct > 0.0)) return "fixed-point tolerance must be positive";
  if (max_iterations < 1) return "at least one fixed-point iteration is needed";
  if (std::string why = check_torque(engine_torque_N_m, "engine torque"); !why.empty()) return why;
  return check_torque(brake_torque_N_m, "brake torque");
}

RotorSpeedProfile DrivetrainSolution::profile() const {
  return RotorSpeedProfile(TabulatedProfile{PiecewiseCubic::pchip(time_s, fraction)});
}

DrivetrainSolution integrate_drivetrain(const Drivetrain& drivetrain, double omega0_rad_per_s,
                                        double blade_inertia_kg_m2, const LoadTorque& load,
                                        double duration_s) {
  if (const std::string why = drivetrain.validate(); !why.empty()) {
    throw std::invalid_argument("drivetrain: " + why);
  }
  if (!(omega0_rad_per_s > 0.0) || !(blade_inertia_kg_m2 >= 0.0) || !(duration_s > 0.0) || !load) {
    throw std::invalid_argument(
        "drivetrain: needs Ω₀ > 0, blade inertia ≥ 0, a duration > 0 and a load function");
  }
  Integrator integrator(drivetrain, omega0_rad_per_s,
                        drivetrain.inertia_kg_m2 + blade_inertia_kg_m2, load);
  return integrator.run(duration_s);
}

RotorSpeedProfile drive(const Drivetrain& drivetrain, double omega0_rad_per_s,
                        double blade_inertia_kg_m2, const LoadTorque& load, double duration_s) {
  return integrate_drivetrain(drivetrain, omega0_rad_per_s, blade_inertia_kg_m2, load, duration_s)
      .profile();
}

RotorSpeedProfile drive_unloaded(const Drivetrain& drivetrain, double omega0_rad_per_s,
                                 double duration_s) {
  return drive(
      drivetrain, omega0_rad_per_s, 0.0, [](double, double) { return 0.0; }, duration_s);
}

double max_speed_difference_pct(const RotorSpeedProfile& a, const RotorSpeedProfile& b,
                                double duration_s, double sample_s) {
  double worst = 0.0;
  const auto n = static_cast<long>(std::ceil(duration_s / sample_s));
  for (long i = 0; i <= n; ++i) {
    const double t = std::min(duration_s, static_cast<double>(i) * sample_s);
    worst = std::max(worst, std::abs(a.fraction(t) - b.fraction(t)));
  }
  return 100.0 * worst;
}

}  // namespace bladesail::operation
