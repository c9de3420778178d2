#include "dynamics/hub_elements.hpp"

#include <algorithm>

#include "core/units.hpp"
#include "dynamics/modal_basis.hpp"

namespace bladesail::dynamics {

HubElements::HubElements(const BladeCase& c) : case_(c) {
  const rotor::Stops& st = c.rotor.hub.stops;
  const structure::RootDofs& root = c.model.root_dofs();
  if (root.flap_hinge) {
    if (st.droop) stops_.push_back({StopId::kDroop, &*st.droop});
    if (st.flap) stops_.push_back({StopId::kFlap, &*st.flap});
  }
  if (root.lag_hinge) {
    if (st.lead) stops_.push_back({StopId::kLead, &*st.lead});
    if (st.lag) stops_.push_back({StopId::kLag, &*st.lag});
  }
  flight_.assign(stops_.size(), 0.0);
  if (!stops_.empty()) {
    const auto rotation = [&](const Eigen::VectorXd& u, Eigen::VectorXd& mu, double& inertia) {
      if (u.size() == 0) return;
      mu = c.model.mass() * u;
      inertia = u.dot(mu);
    };
    rotation(rigid_flap_rotation(c.model), flap_momentum_row_, flap_inertia_kg_m2_);
    rotation(rigid_lag_rotation(c.model), lag_momentum_row_, lag_inertia_kg_m2_);
  }
}

void HubElements::observe(const Eigen::VectorXd& q) {
  for (int i = 0; i < stop_count(); ++i) {
    double& f = flight_[static_cast<std::size_t>(i)];
    f = std::max(f, clearance(i, q));
  }
}

HingeTangent HubElements::add_moments(const Instant& at, const Eigen::VectorXd& q,
                                      const Eigen::VectorXd& v, Eigen::VectorXd& f) const {
  const structure::RootDofs& root = case_.model.root_dofs();
  const rotor::Hub& hub = case_.rotor.hub;
  HingeTangent t;
  if (root.flap_hinge) {
    const int i = *root.flap_hinge;
    const structure::HingeMoment m =
        structure::flap_hinge_moment(hub, engaged_, at.speed_fraction, {q[i], v[i]});
    f[i] += m.moment_N_m;
    t.k_beta = -m.d_angle_N_m_per_rad;
    t.c_beta = -m.d_rate_N_m_s_per_rad;
    // A flap damper schedule scales the damper where it is active (fraction 1,
    // the default, leaves the moment above bitwise unchanged).
    const double fraction = at.controls.flap_damper_fraction;
    if (fraction != 1.0 && hub.flap_damper && at.speed_fraction < hub.flap_damper->active_below) {
      const structure::HingeMoment d = structure::damper_moment(
          (fraction - 1.0) * hub.flap_damper->damping_N_m_s_per_rad, {q[i], v[i]});
      f[i] += d.moment_N_m;
      t.c_beta -= d.d_rate_N_m_s_per_rad;
    }
  }
  if (root.lag_hinge) {
    const int i = *root.lag_hinge;
    const structure::HingeMoment m = structure::lag_hinge_moment(hub, engaged_, {q[i], v[i]});
    f[i] += m.moment_N_m;
    t.k_zeta = -m.d_angle_N_m_per_rad;
    t.c_zeta = -m.d_rate_N_m_s_per_rad;
  }
  return t;
}

bool HubElements::engaged(StopId id) const {
  switch (id) {
    case StopId::kDroop:
      return engaged_.droop;
    case StopId::kFlap:
      return engaged_.flap;
    case StopId::kLead:
      return engaged_.lead;
    case StopId::kLag:
      return engaged_.lag;
  }
  return false;
}

double HubElements::clearance(int i, const Eigen::VectorXd& q) const {
  const StopRef& s = stops_[static_cast<std::size_t>(i)];
  if (!engaged(s.id)) return 1.0;
  const structure::RootDofs& root = case_.model.root_dofs();
  switch (s.id) {
    case StopId::kDroop:
      return q[*root.flap_hinge] - s.stop->angle_rad;
    case StopId::kFlap:
      return s.stop->angle_rad - q[*root.flap_hinge];
    case StopId::kLag:
      return q[*root.lag_hinge] - s.stop->angle_rad;
    case StopId::kLead:
      return s.stop->angle_rad - q[*root.lag_hinge];
  }
  return 1.0;
}

void HubElements::stop_clearances(const Eigen::VectorXd& q, BladeSample& out) const {
  for (int i = 0; i < stop_count(); ++i) {
    if (!engaged(stop_id(i))) continue;
    const double g = clearance(i, q) * units::kRadToDeg;
    switch (stop_id(i)) {
      case StopId::kDroop:
        out.droop_clearance_deg = g;
        break;
      case StopId::kFlap:
        out.flap_clearance_deg = g;
        break;
      case StopId::kLag:
        out.lag_clearance_deg = g;
        break;
      case StopId::kLead:
        out.lead_clearance_deg = g;
        break;
    }
  }
}

void HubElements::count_impact(int i, const Eigen::VectorXd& v) {
  const StopId id = stop_id(i);
  const bool flap = is_flap_stop(id);
  const double inertia = flap ? flap_inertia_kg_m2_ : lag_inertia_kg_m2_;
  const double rate = (flap ? flap_momentum_row_ : lag_momentum_row_).dot(v) / inertia;
  double& flight = flight_[static_cast<std::size_t>(i)];
  const bool flew = flight >= kImpactFlight;
  flight = 0.0;  // Touched: a new flight starts.
  // Lower stops (droop, lag) are approached with a negative rate.
  const bool lower = id == StopId::kDroop || id == StopId::kLag;
  const double approach = lower ? -rate : rate;
  if (!flew || approach < kImpactRate) return;
  const double energy = 0.5 * inertia * approach * approach;
  const double rate_deg = approach * units::kRadToDeg;
  switch (id) {
    case StopId::kDroop:
      impacts_.droop.add(rate_deg, energy);
      break;
    case StopId::kFlap:
      impacts_.flap.add(rate_deg, energy);
      break;
    case StopId::kLead:
      impacts_.lead.add(rate_deg, energy);
      break;
    case StopId::kLag:
      impacts_.lag.add(rate_deg, energy);
      break;
  }
}

bool HubElements::update_engagement(double speed_fraction) {
  const structure::StopEngagement before = engaged_;
  engaged_ = structure::update_engagement(case_.rotor.hub.stops, speed_fraction, engaged_);
  // A stop retraction schedule (against rotor speed; the loader rejects time
  // breakpoints, which this call cannot evaluate) replaces the droop and flap
  // stops' own retraction speeds.
  if (const auto& sched = case_.operation.controls.stop_retraction_fraction) {
    const bool retracted = sched->value(0.0, 100.0 * speed_fraction) >= 0.5;
    engaged_.droop = case_.rotor.hub.stops.droop && !retracted;
    engaged_.flap = case_.rotor.hub.stops.flap && !retracted;
  }
  return before.droop != engaged_.droop || before.flap != engaged_.flap ||
         before.lead != engaged_.lead || before.lag != engaged_.lag;
}

BladeSample HubElements::sample(const Eigen::VectorXd& q, const Eigen::VectorXd& v) const {
  const structure::BladeModel& model = case_.model;
  const structure::RootDofs& root = model.root_dofs();
  const double radius = model.radius_m();
  BladeSample out;
  out.tip_flap_pct_R = model.tip_flap_pct_radius(q);
  // tip_flap is affine in q (precone adds a constant): its rate is the linear part at v.
  out.tip_flap_rate_pct_R_per_s = 100.0 * model.displacement_at(v, radius).w_m / radius;
  const structure::SectionDisplacement tip = model.displacement_at(q, radius);
  out.tip_lag_pct_R = 100.0 * tip.v_m / radius;
  out.tip_twist_deg = tip.phi_rad * units::kRadToDeg;
  if (root.flap_hinge) out.flap_hinge_deg = q[*root.flap_hinge] * units::kRadToDeg;
  if (root.lag_hinge) out.lag_hinge_deg = q[*root.lag_hinge] * units::kRadToDeg;
  const structure::SectionMoments m = model.root_moments(q);
  out.root_flap_moment_N_m = m.flap_N_m;
  out.root_lag_moment_N_m = m.lag_N_m;
  out.root_torsion_moment_N_m = m.torsion_N_m;
  return out;
}

BladeSample HubElements::sample(double t, const Eigen::VectorXd& q,
                                const Eigen::VectorXd& v) const {
  BladeSample out = sample(q, v);
  Eigen::VectorXd f(q.size());
  hinge_root_moments(t, q, v, f, out);
  return out;
}

void HubElements::hinge_root_moments(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                     Eigen::VectorXd& f, BladeSample& out) const {
  const structure::RootDofs& root = case_.model.root_dofs();
  if (!root.flap_hinge && !root.lag_hinge) return;
  stop_clearances(q, out);
  const Instant at = hinge_instant_at(case_, t);
  for (const auto& dof : {root.flap_hinge, root.lag_hinge}) {
    if (dof) f[*dof] = 0.0;
  }
  add_moments(at, q, v, f);
  const rotor::Hub& hub = case_.rotor.hub;
  // The moment the blade's root carries is minus the one the hinge exerts on it.
  if (root.flap_hinge) {
    const int b = *root.flap_hinge;
    out.root_flap_moment_N_m = -(f[b] - hub.flap_spring_N_m_per_rad * q[b]);
  }
  if (root.lag_hinge) {
    const int z = *root.lag_hinge;
    out.root_lag_moment_N_m = -(f[z] - hub.lag_spring_N_m_per_rad * q[z]);
  }
}

}  // namespace bladesail::dynamics
