#include "dynamics/integrators.hpp"

#include <cmath>

namespace bladesail::dynamics {

// ------------------------------------------------------------------ RK4

void Rk4Stepper::derivative(SecondOrderSystem& system, double t, const Eigen::VectorXd& q,
                            const Eigen::VectorXd& v, Eigen::VectorXd& a) {
  f_.resize(system.size());
  system.force(t, q, v, f_);
  system.solve_mass(t, q, f_, a);
}

void Rk4Stepper::initialize(SecondOrderSystem& system, MotionState& s) {
  s.a.resize(system.size());
  derivative(system, s.t, s.q, s.v, s.a);
}

StepResult Rk4Stepper::step(SecondOrderSystem& system, MotionState& s, double h) {
  const Eigen::Index n = system.size();
  for (auto* k : {&kq_[0], &kq_[1], &kq_[2], &kq_[3], &kv_[0], &kv_[1], &kv_[2], &kv_[3]}) {
    k->resize(n);
  }
  kq_[0] = s.v;
  kv_[0] = s.a;
  const double c[3] = {0.5 * h, 0.5 * h, h};
  for (int i = 1; i < 4; ++i) {
    q_ = s.q + c[i - 1] * kq_[i - 1];
    v_ = s.v + c[i - 1] * kv_[i - 1];
    kq_[i] = v_;
    derivative(system, s.t + c[i - 1], q_, v_, kv_[i]);
  }
  s.q += (h / 6.0) * (kq_[0] + 2.0 * kq_[1] + 2.0 * kq_[2] + kq_[3]);
  s.v += (h / 6.0) * (kv_[0] + 2.0 * kv_[1] + 2.0 * kv_[2] + kv_[3]);
  s.t += h;
  derivative(system, s.t, s.q, s.v, s.a);
  StepResult result;
  if (!s.q.allFinite() || !s.v.allFinite()) {
    result.ok = false;
    result.failure = "non-finite state after an RK4 step";
  }
  return result;
}

// ------------------------------------------------------------------ Newmark

std::string NewmarkOptions::validate() const {
  if (!(bossak_alpha >= -1.0 / 3.0 && bossak_alpha <= 0.0)) {
    return "bossak_alpha must lie in [-1/3, 0]";
  }
  if (max_iterations < 1) return "max_iterations must be at least 1";
  if (!(abs_tolerance > 0.0) || !(rel_tolerance >= 0.0)) return "tolerances must be positive";
  return "";
}

void NewmarkStepper::initialize(SecondOrderSystem& system, MotionState& s) {
  f_.resize(system.size());
  s.a.resize(system.size());
  system.force(s.t, s.q, s.v, f_);
  system.solve_mass(s.t, s.q, f_, s.a);
  h_previous_ = 0.0;  // The acceleration may have jumped (an event): no extrapolation.
}

bool NewmarkStepper::converged(const SecondOrderSystem& system, double h) const {
  const double update = options_.beta() * h * h;
  if (options_.measure_tolerance > 0.0) {
    // da_ is the last update of q̈; β h² da_ the change of q it made.
    const double m = system.displacement_error(da_);
    if (m >= 0.0) return update * m <= options_.measure_tolerance;
  }
  const double dq = update * da_.lpNorm<Eigen::Infinity>();
  return dq <= options_.abs_tolerance + options_.rel_tolerance * q_.lpNorm<Eigen::Infinity>();
}

void NewmarkStepper::predict(const MotionState& s, double h, const Eigen::VectorXd& a_next) {
  const double beta = options_.beta(), gamma = options_.gamma();
  q_ = s.q + h * s.v + (h * h) * ((0.5 - beta) * s.a + beta * a_next);
  v_ = s.v + h * ((1.0 - gamma) * s.a + gamma * a_next);
}

StepResult NewmarkStepper::step(SecondOrderSystem& system, MotionState& s, double h) {
  const double alpha = options_.bossak_alpha;
  const double beta = options_.beta(), gamma = options_.gamma();
  const double t_next = s.t + h;
  const Eigen::Index n = system.size();
  r_.resize(n);
  f_.resize(n);
  ma_.resize(n);
  man_.resize(n);
  da_.resize(n);
  // Predictor: the acceleration extrapolated linearly from the last step
  // (constant after a restart), which saves an iteration on smooth motion.
  a_ = s.a;
  if (h_previous_ > 0.0 && s.t == t_previous_end_ && a_previous_.size() == n) {
    a_ += (h / h_previous_) * (s.a - a_previous_);
  }
  system.mass_times(s.t, s.q, s.a, man_);
  StepResult result;
  for (int it = 1; it <= options_.max_iterations; ++it) {
    predict(s, h, a_);
    if (it == 1 || options_.full_newton) {
      system.factor_tangent(t_next, q_, v_, 1.0 - alpha, gamma * h, beta * h * h);
    }
    system.mass_times(t_next, q_, a_, ma_);
    system.force(t_next, q_, v_, f_);
    r_ = (1.0 - alpha) * ma_ + alpha * man_ - f_;
    system.solve_tangent(r_, da_);
    a_ -= da_;
    result.iterations = it;
    if (!a_.allFinite()) break;
    predict(s, h, a_);
    if (converged(system, h)) {
      error_ = (h * h * (beta - 1.0 / 6.0)) * (a_ - s.a);
      a_previous_ = s.a;
      h_previous_ = h;
      t_previous_end_ = t_next;
      s.q = q_;
      s.v = v_;
      s.a = a_;
      s.t = t_next;
      return result;
    }
  }
  result.ok = false;
  result.failure = a_.allFinite() ? "Newton iterations did not converge in " +
                                        std::to_string(options_.max_iterations) + " iterations"
                                  : "non-finite acceleration in the Newton iterations";
  return result;
}

}  // namespace bladesail::dynamics
