// Discrete hinge elements of an articulated hub: stops and dampers, as pure
// functions of the hinge state. The transient adds their moment to the hinge
// dof (BladeModel::root_dofs()) and their tangent to the iteration matrix.
//
// Conventions: angles in rad (flap β positive up, lag ζ positive lead), rates in
// rad/s, moments in N·m acting on the blade about the hinge axis in the
// positive-angle sense. A lower stop (droop, lag) acts while the angle is below
// its stop angle, an upper stop (flap, lead) while it is above:
//   M = −k (angle − angle_stop) − c·rate   while in contact, else 0.
// Contact is decided on the angle alone (a contact damper does not pull the
// blade back on to the stop: the moment is only kept if it pushes away).
#pragma once

#include "rotor/rotor.hpp"

namespace bladesail::structure {

struct HingeState {
  double angle_rad = 0.0;
  double rate_rad_per_s = 0.0;
};

/// Moment and its partial derivatives (the tangent for implicit integrators).
struct HingeMoment {
  double moment_N_m = 0.0;
  double d_angle_N_m_per_rad = 0.0;
  double d_rate_N_m_s_per_rad = 0.0;

  HingeMoment& operator+=(const HingeMoment& o);
};

enum class StopSide { kLower, kUpper };

/// Whether a stop is engaged (extended) at the rotor speed fraction Ω/Ω₀,
/// given whether it was engaged before: it retracts above retract_above and
/// re-engages below reengage_below (hysteresis); no thresholds: always engaged.
bool stop_engaged(const rotor::Stop& stop, double speed_fraction, bool was_engaged);

/// The moment of an engaged stop.
HingeMoment stop_moment(const rotor::Stop& stop, StopSide side, const HingeState& s);

/// Linear viscous damper −c·rate.
HingeMoment damper_moment(double damping_N_m_s_per_rad, const HingeState& s);

/// Which stops are engaged (the transient carries this state).
struct StopEngagement {
  bool droop = true, flap = true, lead = true, lag = true;
};

/// Updates the engagement of every stop of the hub for the rotor speed.
StopEngagement update_engagement(const rotor::Stops& stops, double speed_fraction,
                                 const StopEngagement& before);

/// Total flap hinge moment: droop and flap stops (if engaged) and the flap
/// damper (if active at this speed). The flap spring is in K0, not here.
HingeMoment flap_hinge_moment(const rotor::Hub& hub, const StopEngagement& engaged,
                              double speed_fraction, const HingeState& beta);

/// The elastomeric (nonlinear Kelvin–Voigt) lag damper's moment.
HingeMoment elastomeric_moment(const rotor::ElastomericDamper& d, const HingeState& zeta);

/// Total lag hinge moment: lead and lag stops (if engaged), the viscous lag
/// damper and the elastomeric one (the lag spring is in K0, not here).
HingeMoment lag_hinge_moment(const rotor::Hub& hub, const StopEngagement& engaged,
                             const HingeState& zeta);

}  // namespace bladesail::structure
