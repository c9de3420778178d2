#include "analysis/initial_state.hpp"

#include <cmath>
#include <limits>
#include <vector>

#include "core/units.hpp"
#include "dynamics/fe_blade_system.hpp"
#include "dynamics/modal_blade_system.hpp"
#include "dynamics/static_equilibrium.hpp"

namespace bladesail::analysis {

namespace {

/// Change over one period below which the periodic response has settled, in
/// the units the metrics report: tip deflection (%R) and flap hinge angle
/// (deg) to 0.01, a thousandth of a typical sailing peak; the lag hinge
/// angle to ten times that (at low rotor speed it hops against its stops,
/// repeating to a few hundredths of a degree, which moves the flapwise tip
/// by less than 0.01 %R). Rates are not compared: a blade on a stop spring
/// keeps a small ringing of the contact mode (hundreds of rad/s, amplitude
/// ≈ 0.005 %R) that nothing damps and that no metric resolves, but whose
/// phase at the end of a revolution varies.
constexpr double kPeriodicTolerance = 0.01;
constexpr double kLagPeriodicFactor = 10.0;
/// Longest period (revolutions) recognized as a periodic response.
constexpr int kMaxPeriod = 4;

/// The largest change between two observed states of one blade (the units
/// of kPeriodicTolerance).
double periodic_change(const dynamics::BladeSample& a, const dynamics::BladeSample& b) {
  return std::max({std::abs(a.tip_flap_pct_R - b.tip_flap_pct_R),
                   std::abs(a.flap_hinge_deg - b.flap_hinge_deg),
                   std::abs(a.lag_hinge_deg - b.lag_hinge_deg) / kLagPeriodicFactor});
}

/// A copy of `bc` that refers to another operation.
dynamics::BladeCase with_operation(const dynamics::BladeCase& bc, const operation::Operation& op) {
  return {bc.rotor,
          bc.model,
          bc.environment,
          op,
          bc.quasi_steady,
          bc.density_kg_per_m3,
          bc.gravity_m_per_s2,
          bc.azimuth_offset_rad,
          bc.unsteady};
}

dynamics::MotionState at_rest(Eigen::VectorXd q) {
  dynamics::MotionState s;
  s.v = Eigen::VectorXd::Zero(q.size());
  s.a = Eigen::VectorXd::Zero(q.size());
  s.q = std::move(q);
  return s;
}

/// Static equilibrium in full FE space, from the blade placed just past its
/// droop stop. A blade that nothing holds (singular stiffness: a hinge with
/// neither spring nor stop at rest) starts undeformed.
Eigen::VectorXd full_space_static(const dynamics::BladeCase& held, StartSummary& info) {
  dynamics::FeBladeSystem fe(held);
  dynamics::MotionState s = at_rest(Eigen::VectorXd::Zero(fe.size()));
  if (const auto& beta = held.model.root_dofs().flap_hinge; beta && held.rotor.hub.stops.droop) {
    s.q[*beta] = held.rotor.hub.stops.droop->angle_rad - 1e-3;
  }
  fe.begin_step(s);
  const dynamics::StaticResult r = dynamics::static_equilibrium(fe, s);
  info.static_iterations += r.iterations;
  if (!r.ok && r.singular) return Eigen::VectorXd::Zero(fe.size());
  if (!r.ok) throw StartFailure("static equilibrium at the start: " + r.failure);
  return s.q;
}

/// Static equilibrium in a modal space, solved there: from the blade on its
/// droop stop (with mode swapping, in the set whose contact state that is),
/// and solved again if the solution changes which set it belongs to (a stop
/// that would have to pull releases; a hinged blade that reaches its stop
/// clamps).
Eigen::VectorXd modal_static(const dynamics::BladeCase& held, const SolverOptions& options,
                             const dynamics::ModalBasis& basis, StartSummary& info) {
  const bool swapping = options.space == SolutionSpace::kModalSwapping;
  Eigen::VectorXd q = Eigen::VectorXd::Zero(held.model.size()), v;
  if (held.model.root_dofs().flap_hinge && held.rotor.hub.stops.droop && basis.rigid_flap.size()) {
    q = (held.rotor.hub.stops.droop->angle_rad - 1e-3) * basis.rigid_flap;
  }
  for (int pass = 0; pass < 3; ++pass) {
    dynamics::ModalBladeSystem modal(held, basis, swapping);
    dynamics::MotionState s = at_rest(q);
    modal.enter(s);
    const auto set = modal.clamped_stop();
    modal.begin_step(s);
    const dynamics::StaticResult r = dynamics::static_equilibrium(modal, s);
    info.static_iterations += r.iterations;
    if (!r.ok) throw StartFailure("static equilibrium at the start: " + r.failure);
    modal.physical(s, q, v);
    dynamics::MotionState probe = at_rest(q);
    modal.enter(probe);  // Which set the solution belongs to.
    if (modal.clamped_stop() == set) return q;
  }
  throw StartFailure(
      "static equilibrium at the start: the blade alternates between resting on its stop and "
      "leaving it");
}

Eigen::VectorXd static_state(const dynamics::BladeCase& held, const SolverOptions& options,
                             const dynamics::ModalBasis* basis, StartSummary& info) {
  return basis == nullptr ? full_space_static(held, info)
                          : modal_static(held, options, *basis, info);
}

/// Revolutions at the held speed from the static state until the state at
/// the end of one repeats the one 1 to kMaxPeriod revolutions before.
dynamics::MotionState periodic_state(const dynamics::BladeCase& bc, const InitialCondition& ic,
                                     const SolverOptions& options,
                                     const dynamics::ModalBasis* basis, StartSummary& info) {
  const double omega =
      bc.operation.profile.at(0.0, bc.rotor.hub.rotor_speed_rad_per_s).omega_rad_per_s;
  const double period = omega > 0.0 ? 2.0 * units::kPi / omega : 0.0;
  const operation::Operation held =
      held_at_start(bc.operation, period * (ic.max_revolutions + 1.0));
  const dynamics::BladeCase hc = with_operation(bc, held);
  dynamics::MotionState start = at_rest(static_state(hc, options, basis, info));
  if (omega <= 0.0) return start;
  const std::unique_ptr<dynamics::BladeSystem> system = make_blade_system(hc, options, basis);
  dynamics::MotionState s = start;
  system->enter(s);
  // Revolution-end samples; the response may repeat after k revolutions
  // (at low rotor speed the lag hinge, at a fraction of 1/rev between its
  // stops, settles into a subharmonic), so each new sample is compared with
  // the last kMaxPeriod ones.
  std::vector<dynamics::BladeSample> ends{system->sample(s)};
  const auto rotor_speed = [omega](double) { return omega; };
  double change = 0.0;
  for (info.revolutions = 1; info.revolutions <= static_cast<int>(ic.max_revolutions);
       ++info.revolutions) {
    const dynamics::DriverOutcome out = dynamics::integrate(
        *system, s, info.revolutions * period, rotor_speed, options.driver, [](const auto&) {},
        options.cancel);
    if (options.progress) {
      options.progress("periodic start, revolution " + std::to_string(info.revolutions), -1.0);
    }
    if (!out.ok) {
      throw StartFailure("periodic start, revolution " + std::to_string(info.revolutions) + ": " +
                         out.failure);
    }
    ends.push_back(system->sample(s));
    change = std::numeric_limits<double>::infinity();
    for (int k = 1; k <= kMaxPeriod && k < static_cast<int>(ends.size()); ++k) {
      const double c = periodic_change(ends.back(), ends[ends.size() - 1 - k]);
      if (c < change) {
        change = c;
        info.period_revolutions = k;
      }
    }
    if (change <= kPeriodicTolerance) {
      Eigen::VectorXd q, v;
      system->physical(s, q, v);
      dynamics::MotionState settled = at_rest(q);
      settled.v = v;
      return settled;
    }
  }
  throw StartFailure("periodic start: the response at " +
                     std::to_string(100.0 * held.profile.fraction(0.0)) +
                     " %NR did not repeat within " + std::to_string(ic.max_revolutions) +
                     " revolutions (last change " + std::to_string(change) +
                     " %R or deg; raise initial/max_revolutions or start static)");
}

/// Undeformed blade at the given hinge angles, at rest.
dynamics::MotionState given_state(const dynamics::BladeCase& bc, const InitialCondition& ic) {
  dynamics::MotionState s = at_rest(Eigen::VectorXd::Zero(bc.model.size()));
  if (const Eigen::VectorXd u = dynamics::rigid_flap_rotation(bc.model); u.size()) {
    s.q += ic.flap_hinge_rad * u;
  }
  if (const Eigen::VectorXd u = dynamics::rigid_lag_rotation(bc.model); u.size()) {
    s.q += ic.lag_hinge_rad * u;
  }
  return s;
}

}  // namespace

operation::Operation held_at_start(const operation::Operation& op, double duration_s) {
  operation::Operation held = op;
  held.profile = operation::RotorSpeedProfile(
      operation::ConstantProfile{op.profile.fraction(0.0), duration_s});
  held.duration_s = duration_s;
  held.drivetrain.reset();
  return held;
}

std::unique_ptr<dynamics::BladeSystem> make_blade_system(const dynamics::BladeCase& bc,
                                                         const SolverOptions& options,
                                                         const dynamics::ModalBasis* basis) {
  if (basis == nullptr) return std::make_unique<dynamics::FeBladeSystem>(bc);
  return std::make_unique<dynamics::ModalBladeSystem>(
      bc, *basis, options.space == SolutionSpace::kModalSwapping);
}

dynamics::MotionState initial_state(const dynamics::BladeCase& bc, const InitialCondition& ic,
                                    const SolverOptions& options, const dynamics::ModalBasis* basis,
                                    StartSummary& info) {
  switch (ic.kind) {
    case InitialCondition::Kind::kStatic: {
      const operation::Operation held = held_at_start(bc.operation, 1.0);
      return at_rest(static_state(with_operation(bc, held), options, basis, info));
    }
    case InitialCondition::Kind::kPeriodic:
      return periodic_state(bc, ic, options, basis, info);
    case InitialCondition::Kind::kGiven:
      return given_state(bc, ic);
  }
  throw StartFailure("unknown initial condition");
}

}  // namespace bladesail::analysis
