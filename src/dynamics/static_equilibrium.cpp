#include "dynamics/static_equilibrium.hpp"

#include <limits>

namespace bladesail::dynamics {

namespace {
constexpr double kRoundoffLevel = 1e-7;  // Relative Δq below which stagnation is rounding.
}  // namespace

StaticResult static_equilibrium(EventModel& model, MotionState& s, int max_iterations,
                                double tolerance) {
  StaticResult r;
  const Eigen::Index n = model.size();
  s.v = Eigen::VectorXd::Zero(n);
  Eigen::VectorXd f(n), dq(n);
  double tau = 0.01;  // Pseudo time step (s): M/τ² dominates K at first.
  double previous = std::numeric_limits<double>::infinity();
  for (r.iterations = 1; r.iterations <= max_iterations; ++r.iterations) {
    model.force(s.t, s.q, s.v, f);
    const double c_m = tau < 1e6 ? 1.0 / (tau * tau) : 0.0;
    model.factor_tangent(s.t, s.q, s.v, c_m, 0.0, 1.0);
    model.solve_tangent(f, dq);
    if (!dq.allFinite()) {
      r.failure = "singular stiffness: nothing holds the blade at rest";
      r.singular = true;
      return r;
    }
    s.q += dq;
    // Newton phase: converged at the tolerance, or where the correction has
    // stopped shrinking at a level rounding explains (on fine meshes the
    // conditioning keeps ‖Δq‖ above 1e-10 ‖q‖; quadratic convergence would
    // have halved it at least).
    const double step = dq.lpNorm<Eigen::Infinity>(), scale = 1.0 + s.q.lpNorm<Eigen::Infinity>();
    if (c_m == 0.0 &&
        (step <= tolerance * scale || (step <= kRoundoffLevel * scale && step > 0.5 * previous))) {
      r.ok = true;
      s.a = Eigen::VectorXd::Zero(n);
      return r;
    }
    if (c_m == 0.0) previous = step;
    tau *= 1.5;
  }
  r.failure = "static equilibrium did not converge in " + std::to_string(max_iterations) +
              " iterations (a hinge may have no stop to rest on)";
  return r;
}

}  // namespace bladesail::dynamics
