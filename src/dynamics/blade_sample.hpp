// What is observed of one blade (and of a teetering or gimballed hub) at one
// instant, and the stop impact counters.
// Conventions: tip flap deflection relative to the undeflected rotor plane,
// including the hinge rotation, in %R, positive up; lag positive lead; angles
// in degrees; root moments (N·m) conjugate to the curvatures (structure module).
// Stop contact: the solver's own stop state (hub_elements.hpp: an engaged
// stop whose clearance is negative, or a modal-swapping clamp), -1 on the
// lower stop (droop, lag), +1 on the upper (flap, lead), 0 free. The sample
// carries the clearances, which are linear in the hinge angles: interpolated
// between two samples they are the clearances at the interpolated angles
// (but in the one step over which a stop retracts or re-engages).
#pragma once

namespace bladesail::dynamics {

struct BladeSample {
  double tip_flap_pct_R = 0.0;
  double tip_flap_rate_pct_R_per_s = 0.0;  ///< d/dt of tip_flap_pct_R (peak interpolation).
  double tip_lag_pct_R = 0.0;
  double tip_twist_deg = 0.0;  ///< Elastic twist at the tip, positive nose up.
  double flap_hinge_deg = 0.0;
  double lag_hinge_deg = 0.0;
  double root_flap_moment_N_m = 0.0;
  double root_lag_moment_N_m = 0.0;
  double root_torsion_moment_N_m = 0.0;
  /// Signed clearance of each stop (deg, negative in contact; kNoStop where
  /// there is no stop or it is retracted).
  double droop_clearance_deg = kNoStop, flap_clearance_deg = kNoStop;
  double lag_clearance_deg = kNoStop, lead_clearance_deg = kNoStop;
  static constexpr double kNoStop = 90.0;
  /// A clamped hinge (modal swapping) sits at the stop angle: this clearance marks its contact.
  static constexpr double kClampClearanceDeg = -1e-9;

  /// −1 on the droop stop, +1 on the flap (anti-flap) stop, 0 free.
  int flap_stop_contact() const {
    return droop_clearance_deg < 0.0 ? -1 : flap_clearance_deg < 0.0 ? 1 : 0;
  }
  /// −1 on the lag stop, +1 on the lead stop, 0 free.
  int lag_stop_contact() const {
    return lag_clearance_deg < 0.0 ? -1 : lead_clearance_deg < 0.0 ? 1 : 0;
  }
};

/// What is observed of the hub at one instant.
struct HubSample {
  /// Gimbal: hub-plane tilt (βc, βs); teeter: (β_T, 0). Degrees.
  double tilt_cos_deg = 0.0, tilt_sin_deg = 0.0;
  double tilt_deg = 0.0;             ///< |g|: the tilt magnitude or |β_T|.
  double tilt_rate_deg_per_s = 0.0;  ///< d|g|/dt.
  /// Moment the hub transmits to the shaft through its spring, damper and
  /// restraint (magnitude, N·m).
  double hub_moment_N_m = 0.0;
  /// Clearance of the restraint (teeter stop): its angle − tilt_deg (deg,
  /// negative in contact); BladeSample::kNoStop without one or retracted.
  double restraint_clearance_deg = BladeSample::kNoStop;
};

/// The impacts on one stop: arrivals after a real flight phase (hub_elements.hpp).
struct StopImpactRecord {
  int count = 0;
  double max_rate_deg_per_s = 0.0;  ///< Largest approach speed of the hinge.
  double max_energy_J = 0.0;        ///< Largest ½ I ω² of the rigid rotation about the hinge.
  double total_energy_J = 0.0;      ///< Sum over the impacts.
  void add(double rate_deg_per_s, double energy_J);
};

struct StopImpacts {
  StopImpactRecord droop, flap, lead, lag;
};

inline void StopImpactRecord::add(double rate_deg_per_s, double energy_J) {
  ++count;
  max_rate_deg_per_s = rate_deg_per_s > max_rate_deg_per_s ? rate_deg_per_s : max_rate_deg_per_s;
  max_energy_J = energy_J > max_energy_J ? energy_J : max_energy_J;
  total_energy_J += energy_J;
}

}  // namespace bladesail::dynamics
