// Torque-driven rotor speed: the coupling of the drivetrain (one dof, Ω) with
// the blades, which stay independent along a given Ω(t).
//
// A fixed-point (waveform relaxation) iteration over the whole run
// (docs/theory/transient.md): run the blades along Ω_k(t), recording what they
// demand of the shaft; integrate the drivetrain with that load to get
// G(Ω_k)(t); stop when max |G(Ω_k) − Ω_k| ≤ tolerance_pct, reporting the run
// along Ω_k; otherwise take the quasi-Newton (IQN-ILS) iterate on the
// drivetrain's time grid. The load is the blades' aerodynamic torque plus the
// rate of their lag momentum (N·m, positive opposing rotation).
#pragma once

#include <functional>
#include <vector>

#include "analysis/simulate.hpp"
#include "operation/drivetrain.hpp"

namespace bladesail::analysis {

/// What a blade demands of the shaft at one instant: its aerodynamic torque
/// (N·m, opposing rotation) and its lag momentum ∫ m r v̇ dr (N·m·s).
struct ShaftSample {
  double time_s = 0.0, aero_N_m = 0.0, lag_momentum_N_m_s = 0.0;
};
/// One time-ordered series per blade.
using ShaftHistory = std::vector<std::vector<ShaftSample>>;

/// Runs every blade along a rotor speed profile, filling their shaft series.
using RunAlong = std::function<Result(const operation::RotorSpeedProfile&, ShaftHistory&)>;

/// The coupled solution: the Result of the last run, with `coupling` set;
/// failed if a run failed or the iteration did not converge in
/// `drivetrain.max_iterations` runs. `blades_inertia_kg_m2`: all blades, rigid,
/// about the shaft.
Result couple_drivetrain(const operation::Drivetrain& drivetrain, double omega0_rad_per_s,
                         double blades_inertia_kg_m2, double duration_s, const RunAlong& run_along);

}  // namespace bladesail::analysis
