#include "dynamics/blade_loads.hpp"

#include <algorithm>
#include <cmath>

#include "core/units.hpp"
#include "environment/frames.hpp"

namespace bladesail::dynamics {

operation::RotorSpeedSample rotor_speed_at(const BladeCase& c, double t_s) {
  return c.operation.profile.at(t_s, c.rotor.hub.rotor_speed_rad_per_s);
}

Instant hinge_instant_at(const BladeCase& c, double t_s) {
  Instant at;
  at.t_s = t_s;
  const operation::RotorSpeedSample rs = rotor_speed_at(c, t_s);
  at.omega_rad_per_s = rs.omega_rad_per_s;
  at.omega_dot_rad_per_s2 = rs.omega_dot_rad_per_s2;
  at.speed_fraction = rs.fraction;
  at.psi_rad = c.operation.initial_azimuth_rad + rs.azimuth_rad + c.azimuth_offset_rad;
  at.controls = c.operation.controls.at(t_s, 100.0 * rs.fraction);
  return at;
}

Instant instant_at(const BladeCase& c, double t_s) {
  Instant at = hinge_instant_at(c, t_s);
  at.snapshot = c.environment.snapshot(t_s);
  const environment::HubMotion hub = c.environment.hub_motion(t_s);
  const Eigen::Vector3d g_h = c.gravity_m_per_s2 * hub.gravity_direction_h;
  const Eigen::Vector3d a_hub_h =
      at.snapshot.hub_to_level.transpose() * hub.acceleration_level_mps2;
  at.gravity_blade = environment::hub_to_blade(g_h - a_hub_h, at.psi_rad);
  return at;
}

std::vector<AeroStation> gauss_stations(const structure::BladeModel& model,
                                        const rotor::Rotor& rotor) {
  std::vector<AeroStation> out;
  const auto& gauss = model.gauss_points();
  for (std::size_t i = 0; i < gauss.size(); ++i) {
    if (gauss[i].r_m >= rotor.blade.root_cutout_m) {
      // Its share of the span, centred on it (the elements' Gauss points are
      // spaced so that these nearly tile it).
      const double r = gauss[i].r_m, w = gauss[i].weight_m;
      out.push_back({r, w, r - 0.5 * w, r + 0.5 * w, static_cast<int>(i)});
    }
  }
  return out;
}

std::vector<AeroStation> strip_stations(const rotor::Rotor& rotor, int count) {
  const double r0 = std::max(rotor.blade.root_cutout_m, rotor.hub.blade_root_m());
  const double radius = rotor.hub.radius_m;
  // Pieces between the span's ends and the band's ends inside it.
  std::vector<double> edges{r0};
  if (const auto& band = rotor.blade.spoiler) {
    for (const double e : {band->r_start_m, band->r_end_m}) {
      if (e > edges.back() && e < radius) edges.push_back(e);
    }
  }
  edges.push_back(radius);
  // Panels per piece in proportion to its length, at least one each; the
  // rounding remainder goes to the longest pieces.
  const int total = std::max((count + 1) / 2, static_cast<int>(edges.size()) - 1);
  const std::size_t pieces = edges.size() - 1;
  std::vector<int> panels(pieces, 1);
  for (int assigned = static_cast<int>(pieces); assigned < total; ++assigned) {
    std::size_t best = 0;
    for (std::size_t k = 1; k < pieces; ++k) {
      if ((edges[k + 1] - edges[k]) / panels[k] > (edges[best + 1] - edges[best]) / panels[best])
        best = k;
    }
    ++panels[best];
  }
  // Two Gauss points at the panel centre ± w/(2√3), weight w/2 each; each
  // stands for its half of the panel.
  const double g = 0.5 / std::sqrt(3.0);
  std::vector<AeroStation> out;
  for (std::size_t k = 0; k < pieces; ++k) {
    const double w = (edges[k + 1] - edges[k]) / panels[k];
    for (int i = 0; i < panels[k]; ++i) {
      const double lo = edges[k] + i * w, c = lo + 0.5 * w;
      out.push_back({c - g * w, 0.5 * w, lo, c, -1});
      out.push_back({c + g * w, 0.5 * w, c, lo + w, -1});
    }
  }
  return out;
}

BladeLoads::BladeLoads(const BladeCase& c, std::vector<AeroStation> stations) : case_(c) {
  section_loads_.resize(c.model.gauss_points().size());
  for (const AeroStation& a : stations) {
    const rotor::Section s = c.rotor.blade.at(a.r_m);
    Station st;
    st.gauss = a.gauss;
    st.r_m = a.r_m;
    st.weight_m = a.weight_m;
    st.twist_rad = s.twist_rad;
    const auto& band = c.rotor.blade.spoiler;
    if (band && a.hi_m > a.lo_m) {
      const double lo = std::max(a.lo_m, band->r_start_m), hi = std::min(a.hi_m, band->r_end_m);
      st.spoiler_coverage = std::clamp((hi - lo) / (a.hi_m - a.lo_m), 0.0, 1.0);
    }
    st.geometry.chord_m = s.chord_m;
    // The aerodynamic centre (quarter chord) lies aero_offset_m ahead of the elastic axis.
    st.geometry.elastic_axis_over_c = 0.25 + s.aero_offset_m / s.chord_m;
    stations_.push_back(st);
  }
  if (c.unsteady != nullptr) {
    committed_.resize(stations_.size());
    // Every state relaxes at (2V/c)·(a rate in semichords): the indicial b's
    // (scaled by β² ≤ 1), 1/T_p, 1/T_f and 1/T_v (halved time constants in
    // stall) and the vortex clock (1). Their largest bounds the fastest state.
    const aero::LbConstants& lb = c.unsteady->airfoil().lb();
    max_decay_per_speed_ = std::max(
        {lb.b1, lb.b2, lb.b1_inc, lb.b2_inc, 1.0 / lb.t_p, 2.0 / lb.t_f, 2.0 / lb.t_v, 1.0});
  }
}

void BladeLoads::fill_motion(const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
  motion_.resize(stations_.size());
  for (std::size_t i = 0; i < stations_.size(); ++i) {
    motion_[i] = {case_.model.displacement_at(q, stations_[i].r_m),
                  case_.model.displacement_at(v, stations_[i].r_m)};
  }
}

void BladeLoads::add(const Instant& at, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                     Eigen::VectorXd& f) {
  const structure::BladeModel& model = case_.model;
  const double omega = at.omega_rad_per_s;
  f += (omega * omega) * model.centrifugal_load_per_omega2() +
       at.omega_dot_rad_per_s2 * model.omega_dot_load() + model.gravity_load(at.gravity_blade);
  torque_ = 0.0;
  if (!case_.has_aero()) return;
  fill_motion(q, v);
  torque_ = aero_loads(at, motion_, station_loads_);
  for (auto& l : section_loads_) l = structure::SectionLoad{};
  for (std::size_t i = 0; i < stations_.size(); ++i) {
    if (stations_[i].gauss >= 0) {
      section_loads_[static_cast<std::size_t>(stations_[i].gauss)] = station_loads_[i];
    }
  }
  model.add_section_loads(section_loads_, f);
}

BladeLoads::Frame BladeLoads::frame(const Instant& at) const {
  const double cos_psi = std::cos(at.psi_rad), sin_psi = std::sin(at.psi_rad);
  const auto& c = at.controls;
  return {cos_psi, sin_psi,
          c.collective_rad + c.cyclic_cos_rad * cos_psi + c.cyclic_sin_rad * sin_psi,
          at.omega_rad_per_s * (-c.cyclic_cos_rad * sin_psi + c.cyclic_sin_rad * cos_psi)};
}

aero::SectionKinematics BladeLoads::kinematics(const Instant& at, const Frame& fr,
                                               const Station& st, const StationMotion& m) const {
  const structure::SectionDisplacement& d = m.d;
  const structure::SectionDisplacement& dd = m.dd;
  const double omega = at.omega_rad_per_s;
  // Blade axes → hub axes at azimuth ψ (rotation about z), and back for the air.
  const Eigen::Vector3d p_h(fr.cos_psi * st.r_m - fr.sin_psi * d.v_m,
                            fr.sin_psi * st.r_m + fr.cos_psi * d.v_m, d.w_m);
  const Eigen::Vector3d air_h = case_.environment.air_velocity(at.snapshot, p_h);
  const Eigen::Vector3d air(fr.cos_psi * air_h.x() + fr.sin_psi * air_h.y(),
                            -fr.sin_psi * air_h.x() + fr.cos_psi * air_h.y(), air_h.z());
  // Relative air velocity: minus the section's own velocity Ω ẑ × p + ṗ.
  const Eigen::Vector3d u(air.x() + omega * d.v_m, air.y() - omega * st.r_m - dd.v_m,
                          air.z() - dd.w_m);
  aero::SectionKinematics k;
  k.density_kg_per_m3 = case_.density_kg_per_m3;
  k.u_t_mps = d.dv * u.x() - u.y();
  k.u_p_mps = d.dw * u.x() - u.z();
  k.u_r_mps = u.x();
  k.theta_rad = fr.pitch0 + st.twist_rad + d.phi_rad;
  k.theta_dot_rad_per_s = fr.pitch_rate + dd.phi_rad;
  k.spoiler_fraction = st.spoiler_coverage * at.controls.spoiler_fraction;
  return k;
}

double BladeLoads::spoiled_span_m() const {
  double span = 0.0;
  for (const Station& st : stations_) span += st.spoiler_coverage * st.weight_m;
  return span;
}

BladeLoads::LbState BladeLoads::states_at(const Committed& c, const aero::SectionKinematics& k,
                                          double tau, const aero::SectionGeometry& g) const {
  if (!(tau > 0.0)) return c.x;
  const aero::LeishmanBeddoesModel& lb = *case_.unsteady;
  // Kinematics linear from (t_n, c.k) to (t_n + τ, k); their rates are constant.
  const aero::SectionKinematics& k0 = c.k;
  const double u_t_dot = (k.u_t_mps - k0.u_t_mps) / tau;
  const double u_p_dot = (k.u_p_mps - k0.u_p_mps) / tau;
  const double theta_ddot = (k.theta_dot_rad_per_s - k0.theta_dot_rad_per_s) / tau;
  auto at = [&](double s) {
    aero::SectionKinematics m = k0;
    m.u_t_mps += s * (k.u_t_mps - k0.u_t_mps);
    m.u_p_mps += s * (k.u_p_mps - k0.u_p_mps);
    m.u_r_mps += s * (k.u_r_mps - k0.u_r_mps);
    m.theta_rad += s * (k.theta_rad - k0.theta_rad);
    m.theta_dot_rad_per_s += s * (k.theta_dot_rad_per_s - k0.theta_dot_rad_per_s);
    m.spoiler_fraction += s * (k.spoiler_fraction - k0.spoiler_fraction);
    m.u_t_dot_mps2 = u_t_dot;
    m.u_p_dot_mps2 = u_p_dot;
    m.theta_ddot_rad_per_s2 = theta_ddot;
    return m;
  };
  const double speed = std::max({std::hypot(k0.u_t_mps, k0.u_p_mps),
                                 std::hypot(k.u_t_mps, k.u_p_mps), lb.options().min_speed_mps});
  const double lambda = 2.0 * speed / g.chord_m * max_decay_per_speed_;
  const int n = std::max(1, static_cast<int>(std::ceil(lambda * tau)));
  const double h = tau / n;
  LbState x = c.x;
  for (int i = 0; i < n; ++i) {
    const LbState d0 = lb.derivatives(x, at(static_cast<double>(i) / n), g);
    const LbState d1 = lb.derivatives(x + h * d0, at(static_cast<double>(i + 1) / n), g);
    x += 0.5 * h * (d0 + d1);
  }
  return x;
}

double BladeLoads::aero_loads(const Instant& at, const std::vector<StationMotion>& motion,
                              std::vector<structure::SectionLoad>& loads) const {
  loads.resize(stations_.size());
  const Frame fr = frame(at);
  const double tau = at.t_s - committed_t_s_;
  double torque = 0.0;
  for (std::size_t i = 0; i < stations_.size(); ++i) {
    const Station& st = stations_[i];
    const aero::SectionKinematics k = kinematics(at, fr, st, motion[i]);
    const aero::SectionLoads l =
        case_.unsteady != nullptr
            ? case_.unsteady->loads(has_committed_ ? states_at(committed_[i], k, tau, st.geometry)
                                                   : case_.unsteady->initial_state(k, st.geometry),
                                    k, st.geometry)
            : case_.quasi_steady->loads({}, k, st.geometry);
    loads[i] = {l.up_N_per_m, l.lead_N_per_m, l.moment_N_m_per_m};
    torque -= st.r_m * l.lead_N_per_m * st.weight_m;
  }
  return torque;
}

void BladeLoads::accept_states(const Instant& at, const std::vector<StationMotion>& motion) {
  if (case_.unsteady == nullptr) return;
  const Frame fr = frame(at);
  const double tau = at.t_s - committed_t_s_;
  const bool restart = !has_committed_ || tau < 0.0;
  for (std::size_t i = 0; i < stations_.size(); ++i) {
    const Station& st = stations_[i];
    const aero::SectionKinematics k = kinematics(at, fr, st, motion[i]);
    Committed& c = committed_[i];
    c.x =
        restart ? case_.unsteady->initial_state(k, st.geometry) : states_at(c, k, tau, st.geometry);
    c.k = k;
  }
  committed_t_s_ = at.t_s;
  has_committed_ = true;
}

void BladeLoads::accept_states(const Instant& at, const Eigen::VectorXd& q,
                               const Eigen::VectorXd& v) {
  if (case_.unsteady == nullptr) return;
  fill_motion(q, v);
  accept_states(at, motion_);
}

}  // namespace bladesail::dynamics
