#include "structure/hinge_elements.hpp"

namespace bladesail::structure {

HingeMoment& HingeMoment::operator+=(const HingeMoment& o) {
  moment_N_m += o.moment_N_m;
  d_angle_N_m_per_rad += o.d_angle_N_m_per_rad;
  d_rate_N_m_s_per_rad += o.d_rate_N_m_s_per_rad;
  return *this;
}

bool stop_engaged(const rotor::Stop& stop, double speed_fraction, bool was_engaged) {
  if (!stop.retract_above) return true;
  const double reengage = stop.reengage_below.value_or(*stop.retract_above);
  if (was_engaged) return speed_fraction <= *stop.retract_above;
  return speed_fraction < reengage;
}

HingeMoment stop_moment(const rotor::Stop& stop, StopSide side, const HingeState& s) {
  const double penetration = s.angle_rad - stop.angle_rad;  // < 0 below the stop
  const bool contact = side == StopSide::kLower ? penetration < 0.0 : penetration > 0.0;
  if (!contact) return {};
  HingeMoment m{-stop.stiffness_N_m_per_rad * penetration, -stop.stiffness_N_m_per_rad, 0.0};
  const double damping = -stop.damping_N_m_s_per_rad * s.rate_rad_per_s;
  // Keep the total pushing the blade off the stop, never pulling it on.
  const double total = m.moment_N_m + damping;
  const bool pushes_off = side == StopSide::kLower ? total > 0.0 : total < 0.0;
  if (pushes_off) {
    m.moment_N_m = total;
    m.d_rate_N_m_s_per_rad = -stop.damping_N_m_s_per_rad;
  } else {
    m = {};
  }
  return m;
}

HingeMoment damper_moment(double c, const HingeState& s) {
  return {-c * s.rate_rad_per_s, 0.0, -c};
}

StopEngagement update_engagement(const rotor::Stops& stops, double speed,
                                 const StopEngagement& before) {
  auto one = [speed](const std::optional<rotor::Stop>& s, bool was) {
    return s ? stop_engaged(*s, speed, was) : false;
  };
  return {one(stops.droop, before.droop), one(stops.flap, before.flap),
          one(stops.lead, before.lead), one(stops.lag, before.lag)};
}

HingeMoment flap_hinge_moment(const rotor::Hub& hub, const StopEngagement& engaged,
                              double speed_fraction, const HingeState& beta) {
  HingeMoment m;
  if (hub.stops.droop && engaged.droop) m += stop_moment(*hub.stops.droop, StopSide::kLower, beta);
  if (hub.stops.flap && engaged.flap) m += stop_moment(*hub.stops.flap, StopSide::kUpper, beta);
  if (hub.flap_damper && speed_fraction < hub.flap_damper->active_below) {
    m += damper_moment(hub.flap_damper->damping_N_m_s_per_rad, beta);
  }
  return m;
}

HingeMoment elastomeric_moment(const rotor::ElastomericDamper& d, const HingeState& zeta) {
  const double z = zeta.angle_rad, r = zeta.rate_rad_per_s;
  HingeMoment m;
  m.moment_N_m = -(d.stiffness_N_m_per_rad + d.cubic_stiffness_N_m_per_rad3 * z * z) * z -
                 (d.damping_N_m_s_per_rad + d.cubic_damping_N_m_s3_per_rad3 * r * r) * r;
  m.d_angle_N_m_per_rad = -(d.stiffness_N_m_per_rad + 3.0 * d.cubic_stiffness_N_m_per_rad3 * z * z);
  m.d_rate_N_m_s_per_rad =
      -(d.damping_N_m_s_per_rad + 3.0 * d.cubic_damping_N_m_s3_per_rad3 * r * r);
  return m;
}

HingeMoment lag_hinge_moment(const rotor::Hub& hub, const StopEngagement& engaged,
                             const HingeState& zeta) {
  HingeMoment m = damper_moment(hub.lag_damping_N_m_s_per_rad, zeta);
  if (hub.elastomeric_lag_damper) m += elastomeric_moment(*hub.elastomeric_lag_damper, zeta);
  if (hub.stops.lead && engaged.lead) m += stop_moment(*hub.stops.lead, StopSide::kUpper, zeta);
  if (hub.stops.lag && engaged.lag) m += stop_moment(*hub.stops.lag, StopSide::kLower, zeta);
  return m;
}

}  // namespace bladesail::structure
