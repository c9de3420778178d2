// Bounded work: inputs that are schema-valid but would make a run unbounded
// or meaningless are refused before any computation (InputError naming the
// case file and the JSON pointer, exit 2), with what to change.
//
// The limits (docs/file-formats.md, "Limits on the work of one input"):
//  * Steps: the driver's step is h = min(max_time_step_s, Δψ/Ω(t)), so one
//    blade takes about ∫ max(1/max_time_step_s, Ω(t)/Δψ) dt steps over the
//    case, plus the revolutions of a periodic start. More than
//    kMaxStepsPerBlade is refused (at /solver). A torque-driven case repeats
//    the blades' run once per coupling iteration: the limit is on one pass.
//  * History: history.csv rows between two steps are only interpolated; a
//    history rate above the highest step rate of the run is refused (at
//    /output/history_rate_hz).
//  * Engagement: an engagement (operation type "engage") must reach 100 %NR
//    (within kFullSpeedTolerancePct): a prescribed profile whose highest speed
//    is lower, or a torque-driven one governed below it, is refused. A part-speed
//    run is a constant operation; a run-down is a disengagement.
//  * Tip Mach number: (Ω_max R + V_wind) / a with a = kSpeedOfSound_m_per_s.
//    At or above 1 the case is refused (a supersonic tip is outside every
//    airfoil table and usually a unit mistake); above the airfoil's max_mach
//    (when its descriptor gives one) it is a warning, recorded in the results:
//    the quasi-steady tables carry no Mach dependence, and blade sailing
//    happens at low rotor speed, where the tip is slow.
#pragma once

#include <string>
#include <vector>

#include "analysis/simulate.hpp"

namespace bladesail::analysis {

inline constexpr double kMaxStepsPerBlade = 1e7;
inline constexpr double kFullSpeedTolerancePct = 0.5;
inline constexpr double kSpeedOfSound_m_per_s = 340.3;  ///< ISA sea level, 15 °C.

/// The work of one transient, estimated from the case and solver settings.
struct WorkEstimate {
  double steps_per_blade = 0.0;
  double max_step_rate_hz = 0.0;  ///< 1 / smallest step.
  double max_rotor_speed_pct = 0.0;
};

WorkEstimate estimate_work(const rotor::Rotor& rotor, const Case& c, const SolverOptions& options);

/// Refuses a case whose work is unbounded or meaningless (the list above);
/// `max_wind_kt` is the highest wind it runs in, `history` whether it writes
/// history.csv. Returns the warnings (tip Mach number beyond the airfoil's).
std::vector<std::string> check_work(const rotor::Rotor& rotor, const Case& c,
                                    const SolverOptions& options, double max_wind_kt, bool history,
                                    const std::string& file);

}  // namespace bladesail::analysis
