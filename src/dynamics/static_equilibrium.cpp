#include "dynamics/static_equilibrium.hpp"

#include <algorithm>
#include <limits>

namespace bladesail::dynamics {

namespace {
constexpr double kRoundoffLevel = 1e-7;  // Relative Δq below which stagnation is rounding.
// The pseudo time step stops growing at 1 s: M/τ² then regularizes the
// directions nothing stiffens yet (a lag hinge between its stops at rest),
// so the blade moves towards a stop in bounded steps instead of a singular
// Newton step throwing it across and back (cycling); on stiff directions
// (ω² ≫ 1/s²) the iteration is Newton's to within ω⁻².
constexpr double kMaxPseudoStep = 1.0;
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
    const double c_m = 1.0 / (tau * tau);
    model.factor_tangent(s.t, s.q, s.v, c_m, 0.0, 1.0);
    model.solve_tangent(f, dq);
    if (!dq.allFinite()) {
      r.failure = "singular stiffness: nothing holds the blade at rest";
      r.singular = true;
      return r;
    }
    s.q += dq;
    // Final phase: converged at the tolerance, or where the correction has
    // stopped shrinking at a level rounding explains (on fine meshes the
    // conditioning keeps ‖Δq‖ above 1e-10 ‖q‖; quadratic convergence would
    // have halved it at least).
    const double step = dq.lpNorm<Eigen::Infinity>(), scale = 1.0 + s.q.lpNorm<Eigen::Infinity>();
    const bool final_phase = tau >= kMaxPseudoStep;
    if (final_phase &&
        (step <= tolerance * scale || (step <= kRoundoffLevel * scale && step > 0.5 * previous))) {
      r.ok = true;
      s.a = Eigen::VectorXd::Zero(n);
      return r;
    }
    if (final_phase) previous = step;
    tau = std::min(1.5 * tau, kMaxPseudoStep);
  }
  r.failure = "static equilibrium did not converge in " + std::to_string(max_iterations) +
              " iterations (a hinge may have no stop to rest on)";
  return r;
}

}  // namespace bladesail::dynamics
