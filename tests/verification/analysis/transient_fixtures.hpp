// Building blocks of the transient verification cases: the uniform fixture
// blades with edits, a still-air environment and constant-speed operations.
#pragma once

#include <filesystem>
#include <memory>

#include "analysis/simulate.hpp"
#include "core/units.hpp"
#include "dynamics/blade_loads.hpp"
#include "rotor/rotor.hpp"

namespace bladesail::testing {

inline const std::filesystem::path kRoot = BLADESAIL_SOURCE_DIR;

inline rotor::Rotor uniform_blade(bool articulated) {
  return rotor::load_rotor(kRoot / (articulated ? "data/verification/uniform_articulated.json"
                                                : "data/verification/uniform_hingeless.json"));
}

/// Scales every station's flap and lag stiffness (to make a blade nearly rigid).
inline void set_stiffness(rotor::Rotor& r, double ei_flap, double ei_lag) {
  for (auto& s : r.blade.stations) {
    s.ei_flap_N_m2 = ei_flap;
    s.ei_lag_N_m2 = ei_lag;
  }
}

/// Still air, no ship motion.
inline std::shared_ptr<const environment::ShipEnvironment> still_air(const rotor::Rotor& r) {
  environment::ShipEnvironment::Definition d;
  d.rotor_radius_m = r.hub.radius_m;
  return std::make_shared<const environment::ShipEnvironment>(d);
}

/// Constant rotor speed (fraction of Ω₀) for `duration_s`.
inline operation::Operation constant_speed(double fraction, double duration_s) {
  operation::Operation op;
  op.type = operation::OperationType::kConstant;
  op.profile = operation::RotorSpeedProfile(operation::ConstantProfile{fraction, duration_s});
  op.duration_s = duration_s;
  return op;
}

/// Newton converged to 1e-10 + 1e-9 ‖q‖∞: the convergence studies resolve
/// differences below the default tolerance (1e-8 + 1e-6 ‖q‖∞, chosen far
/// below the discretization error of a transient, not of these studies).
inline void tight_newton(dynamics::EventDriverOptions& o) {
  o.newmark.abs_tolerance = 1e-10;
  o.newmark.rel_tolerance = 1e-9;
  o.newmark.measure_tolerance = 0.0;  // The two above, not the default measure.
}

/// A vacuum case (no aerodynamics) at constant speed.
inline analysis::Case vacuum_case(const rotor::Rotor& r, double fraction, double duration_s,
                                  double gravity) {
  analysis::Case c;
  c.name = "verification";
  c.operation = constant_speed(fraction, duration_s);
  c.environment = still_air(r);
  c.atmosphere.gravity_m_per_s2 = gravity;
  c.aero = analysis::AeroModel::kNone;
  c.history_rate_hz = 1000.0;
  return c;
}

/// The BladeCase of blade 1 of a case (references into the arguments).
inline dynamics::BladeCase blade_case(const rotor::Rotor& r, const structure::BladeModel& m,
                                      const analysis::Case& c) {
  return dynamics::BladeCase{r,
                             m,
                             *c.environment,
                             c.operation,
                             nullptr,
                             c.atmosphere.density_kg_per_m3,
                             c.atmosphere.gravity_m_per_s2,
                             0.0};
}

/// The smooth problem of the convergence tests, made of a loaded H-46 case:
/// one blade at constant 20 %NR for 2 revolutions in vacuum with the shaft
/// tilted 10° (gravity then forces the blade once per revolution), stops
/// removed, from static equilibrium. The solver settings are the caller's.
inline void make_smooth_problem(analysis::LoadedCase& lc) {
  lc.rotor.hub.blades = 1;
  lc.rotor.hub.stops = {};
  const double omega = 0.2 * lc.rotor.hub.rotor_speed_rad_per_s;
  lc.c = vacuum_case(lc.rotor, 0.2, 2.0 * 2.0 * units::kPi / omega, 9.81);
  environment::ShipEnvironment::Definition tilted;
  tilted.rotor_radius_m = lc.rotor.hub.radius_m;
  tilted.ship.shaft_tilt_rad = units::deg(10.0);
  lc.c.environment = std::make_shared<const environment::ShipEnvironment>(tilted);
  lc.c.initial.kind = analysis::InitialCondition::Kind::kStatic;
  lc.c.history_rate_hz = 1e-3;  // Only the first row.
  tight_newton(lc.solver.driver);
}

}  // namespace bladesail::testing
