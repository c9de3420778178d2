#include "dynamics/modal_blade_system.hpp"

#include <algorithm>
#include <cmath>

#include "core/units.hpp"
#include "dynamics/shaft_torque.hpp"

namespace bladesail::dynamics {

namespace {
constexpr double kReleaseBias = 1e-9;  // rad
}  // namespace

ModalBladeSystem::ModalBladeSystem(const BladeCase& c, const ModalBasis& basis, bool swapping)
    : case_(c),
      basis_(basis),
      swapping_(swapping && basis.cantilevered),
      loads_(c, basis.stations),
      hub_(c) {
  const Eigen::Index n = c.model.size();
  q_ = v_ = f_ = Eigen::VectorXd::Zero(n);
  const Eigen::VectorXd lag = lag_inertia_row(c.model, c.rotor);
  lag_row_hinged_ = basis.hinged.modes.shapes.transpose() * lag;
  if (basis.cantilevered)
    lag_row_cantilevered_ = basis.cantilevered->modes.shapes.transpose() * lag;
  motion_.resize(basis.stations.size());
}

const ModalSpace& ModalBladeSystem::space() const {
  return clamped_ ? *basis_.cantilevered : basis_.hinged;
}

double ModalBladeSystem::offset() const { return clamped_ ? hub_.stop(*clamped_).angle_rad : 0.0; }

void ModalBladeSystem::physical(const MotionState& s, Eigen::VectorXd& q,
                                Eigen::VectorXd& v) const {
  const Eigen::MatrixXd& phi = space().modes.shapes;
  q = phi * s.q;
  if (clamped_) q += offset() * basis_.rigid_flap;
  v = phi * s.v;
}

void ModalBladeSystem::mass_times(double, const Eigen::VectorXd&, const Eigen::VectorXd& a,
                                  Eigen::VectorXd& out) const {
  out = a;
}

void ModalBladeSystem::solve_mass(double, const Eigen::VectorXd&, const Eigen::VectorXd& rhs,
                                  Eigen::VectorXd& out) {
  out = rhs;
}

const Eigen::VectorXd& ModalBladeSystem::hinge_row(int dof) const {
  const ModalSpace& sp = space();
  return dof == case_.model.root_dofs().flap_hinge ? sp.flap_hinge_row : sp.lag_hinge_row;
}

structure::HingeState ModalBladeSystem::hinge_state(int dof, const Eigen::VectorXd& p,
                                                    const Eigen::VectorXd& pd) const {
  const Eigen::VectorXd& row = hinge_row(dof);
  double angle = row.dot(p), rate = row.dot(pd);
  if (clamped_) angle += offset() * basis_.rigid_flap[dof];
  return {angle, rate};
}

void ModalBladeSystem::load_hinge_entries(const Eigen::VectorXd& p,
                                          const Eigen::VectorXd& pd) const {
  const structure::RootDofs& root = case_.model.root_dofs();
  for (const auto& dof : {root.flap_hinge, root.lag_hinge}) {
    if (!dof) continue;
    const structure::HingeState h = hinge_state(*dof, p, pd);
    q_[*dof] = h.angle_rad;
    v_[*dof] = h.rate_rad_per_s;
    f_[*dof] = 0.0;
  }
}

void ModalBladeSystem::modal_force(const Instant& at, const Eigen::VectorXd& p,
                                   const Eigen::VectorXd& pd, Eigen::VectorXd& out,
                                   HingeTangent* tangent) const {
  const ModalSpace& sp = space();
  const double omega = at.omega_rad_per_s, w2 = omega * omega, beta_s = offset();
  // Written as in-place products: no allocation per evaluation.
  out = w2 * sp.centrifugal + at.omega_dot_rad_per_s2 * sp.omega_dot;
  out.noalias() += sp.gravity * at.gravity_blade;
  out.noalias() -= sp.k0 * p;
  out.noalias() -= w2 * (sp.k2 * p);
  if (clamped_) out -= beta_s * (sp.k0_u + w2 * sp.k2_u);
  // Coriolis: Ω Σ_k ṗ_k (A_k p + β_s b_k + c_k).
  coriolis_.noalias() = sp.coriolis_c * pd;
  if (clamped_) coriolis_.noalias() += beta_s * (sp.coriolis_b * pd);
  const Eigen::Index m = p.size();
  kron_.resize(m * m);
  for (Eigen::Index k = 0; k < m; ++k) kron_.segment(k * m, m) = pd[k] * p;
  coriolis_.noalias() += sp.coriolis_a_stacked * kron_;
  out += omega * coriolis_;
  if (case_.has_aero() && !motion_.empty()) {
    station_motion(p, pd);
    loads_.aero_loads(at, motion_, station_loads_);
    load_values_.resize(3 * static_cast<Eigen::Index>(station_loads_.size()));
    for (std::size_t i = 0; i < station_loads_.size(); ++i) {
      const auto j = 3 * static_cast<Eigen::Index>(i);
      load_values_[j] = station_loads_[i].flap_N_per_m;
      load_values_[j + 1] = station_loads_[i].lag_N_per_m;
      load_values_[j + 2] = station_loads_[i].torsion_N_m_per_m;
    }
    out.noalias() += sp.station_loads * load_values_;
  }
  // Hinge elements act on the hinge dofs only: set those entries, project back.
  const structure::RootDofs& root = case_.model.root_dofs();
  load_hinge_entries(p, pd);
  const HingeTangent t = hub_.add_moments(at, q_, v_, f_);
  if (tangent) *tangent = t;
  for (const auto& dof : {root.flap_hinge, root.lag_hinge}) {
    if (dof) out += f_[*dof] * hinge_row(*dof);
  }
}

void ModalBladeSystem::station_motion(const Eigen::VectorXd& p, const Eigen::VectorXd& pd) const {
  const ModalSpace& sp = space();
  station_values_.noalias() = sp.station_rows * p;
  if (clamped_) station_values_ += offset() * basis_.rigid_station;
  station_rates_.noalias() = sp.station_rows * pd;
  for (std::size_t i = 0; i < motion_.size(); ++i) {
    const auto v = station_values_.segment<5>(5 * static_cast<Eigen::Index>(i));
    const auto r = station_rates_.segment<5>(5 * static_cast<Eigen::Index>(i));
    motion_[i] = {{v[0], v[1], v[2], v[3], v[4]}, {r[0], r[1], r[2], r[3], r[4]}};
  }
}

void ModalBladeSystem::accept(const MotionState& s) {
  load_hinge_entries(s.q, s.v);
  hub_.observe(q_);
  if (case_.unsteady == nullptr) return;
  station_motion(s.q, s.v);
  loads_.accept_states(instant_at(case_, s.t), motion_);
}

void ModalBladeSystem::force(double t, const Eigen::VectorXd& p, const Eigen::VectorXd& pd,
                             Eigen::VectorXd& out) const {
  modal_force(instant_at(case_, t), p, pd, out, nullptr);
}

void ModalBladeSystem::factor_tangent(double t, const Eigen::VectorXd& p, const Eigen::VectorXd& pd,
                                      double c_m, double c_v, double c_q) {
  const Instant at = hinge_instant_at(case_, t);
  const ModalSpace& sp = space();
  load_hinge_entries(p, pd);
  const HingeTangent h = hub_.add_moments(at, q_, v_, f_);
  if (factored_ && factored_->space == &sp && factored_->t == t && factored_->c_m == c_m &&
      factored_->c_v == c_v && factored_->c_q == c_q && factored_->hinge.k_beta == h.k_beta &&
      factored_->hinge.c_beta == h.c_beta && factored_->hinge.k_zeta == h.k_zeta &&
      factored_->hinge.c_zeta == h.c_zeta) {
    return;  // The same matrix as the last factorization.
  }
  factored_ = Factored{&sp, t, c_m, c_v, c_q, h};
  const double w2 = at.omega_rad_per_s * at.omega_rad_per_s;
  // Formed in a member workspace: no allocation per factorization.
  tangent_ = sp.k0;
  tangent_ += w2 * sp.k2;
  tangent_ *= c_q;
  tangent_.diagonal().array() += c_m;
  const structure::RootDofs& root = case_.model.root_dofs();
  if (root.flap_hinge && !clamped_) {
    const Eigen::VectorXd& row = sp.flap_hinge_row;
    tangent_.noalias() += (c_q * h.k_beta + c_v * h.c_beta) * row * row.transpose();
  }
  if (root.lag_hinge) {
    const Eigen::VectorXd& row = sp.lag_hinge_row;
    tangent_.noalias() += (c_q * h.k_zeta + c_v * h.c_zeta) * row * row.transpose();
  }
  llt_.compute(tangent_);
  use_lu_ = llt_.info() != Eigen::Success;
  if (use_lu_) lu_.compute(tangent_);
}

void ModalBladeSystem::solve_tangent(const Eigen::VectorXd& rhs, Eigen::VectorXd& out) {
  if (use_lu_) {
    out = lu_.solve(rhs);
  } else {
    out = llt_.solve(rhs);
  }
}

double ModalBladeSystem::reaction(double t, const Eigen::VectorXd& p,
                                  const Eigen::VectorXd& pd) const {
  // R = uᵀ (M q̈ − F) with q̈ = Φ p̈ and p̈ the modal force (modal mass I); the
  // modal force evaluation leaves the station loads and hinge moments behind.
  const Instant at = instant_at(case_, t);
  Eigen::VectorXd pdd;
  modal_force(at, p, pd, pdd, nullptr);
  const ModalSpace::RigidRow& u = *space().rigid;
  const double omega = at.omega_rad_per_s, w2 = omega * omega, beta_s = offset();
  double f = -(u.k0.dot(p) + w2 * u.k2.dot(p)) - beta_s * (u.k0_u + w2 * u.k2_u) +
             w2 * u.centrifugal + at.omega_dot_rad_per_s2 * u.omega_dot +
             (u.gravity * at.gravity_blade).value();
  f += omega * (pd.dot(u.coriolis_a * p) + beta_s * pd.dot(u.coriolis_b) + pd.dot(u.coriolis_c));
  if (case_.has_aero() && !motion_.empty()) f += u.station_loads.dot(load_values_);
  f += f_[*case_.model.root_dofs().flap_hinge];  // Hinge moments (u_β = 1, no lag part).
  return u.mass.dot(pdd) - f;
}

double ModalBladeSystem::event(int i, double t, const Eigen::VectorXd& p,
                               const Eigen::VectorXd& pd) const {
  if (clamped_ && *clamped_ == i) {
    // Negative while the stop pushes the blade away (in contact).
    const double r = reaction(t, p, pd);
    return hub_.stop_id(i) == StopId::kDroop ? -r : r;
  }
  // Only the hinge entries of q_ are read by the clearance.
  const structure::RootDofs& root = case_.model.root_dofs();
  for (const auto& dof : {root.flap_hinge, root.lag_hinge}) {
    if (dof) q_[*dof] = hinge_state(*dof, p, pd).angle_rad;
  }
  // A released blade sits exactly at its stop angle; the bias puts it on the free side.
  return hub_.clearance(i, q_) + kReleaseBias;
}

void ModalBladeSystem::project(std::optional<int> stop, const Eigen::VectorXd& q,
                               const Eigen::VectorXd& v, MotionState& s) {
  clamped_ = stop;
  const ModalSpace& sp = space();
  s.q = sp.phi_t_mass * (clamped_ ? Eigen::VectorXd(q - offset() * basis_.rigid_flap) : q);
  s.v = sp.phi_t_mass * v;
}

void ModalBladeSystem::swap_to(std::optional<int> stop, MotionState& s) {
  Eigen::VectorXd q, v;
  physical(s, q, v);
  project(stop, q, v, s);
  ++swaps_;
}

bool ModalBladeSystem::cross_event(int i, MotionState& s) {
  const StopId id = hub_.stop_id(i);
  if (swapping_ && is_flap_stop(id) && clamped_ == i) {
    swap_to(std::nullopt, s);  // The stop would have to pull: release.
    return false;
  }
  Eigen::VectorXd q, v;
  physical(s, q, v);
  if (hub_.clearance(i, q) > 0.0) return false;  // Leaving a spring stop.
  hub_.count_impact(i, v);
  if (swapping_ && is_flap_stop(id) && !clamped_) {
    swap_to(i, s);
    // A blade that the stop would have to hold down bounces off at once: the
    // impact only removed its hinge rate.
    if (event(i, s.t, s.q, s.v) > 0.0) swap_to(std::nullopt, s);
  }
  return true;
}

void ModalBladeSystem::enter(MotionState& s) {
  const Eigen::VectorXd q = s.q, v = s.v;
  project(std::nullopt, q, v, s);
  if (!swapping_) return;
  hub_.update_engagement(rotor_speed_at(case_, s.t).fraction);
  for (int i = 0; i < hub_.stop_count(); ++i) {
    if (is_flap_stop(hub_.stop_id(i)) && hub_.clearance(i, q) <= 0.0) {
      project(i, q, v, s);  // The same projection as an impact, from the full state.
      if (event(i, s.t, s.q, s.v) > 0.0) project(std::nullopt, q, v, s);  // The stop would pull.
      return;
    }
  }
}

bool ModalBladeSystem::begin_step(MotionState& s) {
  const bool changed = hub_.update_engagement(rotor_speed_at(case_, s.t).fraction);
  if (clamped_ && !hub_.engaged(hub_.stop_id(*clamped_))) swap_to(std::nullopt, s);  // Retracted.
  return changed;
}

double ModalBladeSystem::max_frequency(const MotionState& s) const {
  const ModalSpace& sp = space();
  const Instant at = hinge_instant_at(case_, s.t);
  const double omega = at.omega_rad_per_s;
  double lambda = sp.max_stiffness_eigenvalue(omega * omega);
  const structure::RootDofs& root = case_.model.root_dofs();
  // Only a stop in contact at the step's start stiffens it: a contact that
  // begins within the step ends the step there (event location), so no
  // accepted step integrates a spring it did not start on.
  load_hinge_entries(s.q, s.v);
  for (int i = 0; i < hub_.stop_count(); ++i) {
    const bool flap = is_flap_stop(hub_.stop_id(i));
    const auto& dof = flap ? root.flap_hinge : root.lag_hinge;
    if (dof && !(flap && clamped_) && hub_.clearance(i, q_) <= 0.0) {
      lambda += hub_.stop(i).stiffness_N_m_per_rad * sp.modes.shapes.row(*dof).squaredNorm();
    }
  }
  if (const auto& kv = case_.rotor.hub.elastomeric_lag_damper; kv && root.lag_hinge) {
    // Its tangent stiffness, bounded over the small-angle range (|ζ| ≤ 30°).
    const double z = 30.0 * units::kDegToRad;
    lambda +=
        (kv->stiffness_N_m_per_rad + 3.0 * std::abs(kv->cubic_stiffness_N_m_per_rad3) * z * z) *
        sp.modes.shapes.row(*root.lag_hinge).squaredNorm();
  }
  // The hinge dampers: with modal mass I an eigenvalue of λ² + Cλ + K = 0
  // has |λ| ≤ max(x*Cx, √(x*Kx)) for its unit eigenvector x, so the damping
  // ‖C‖ bounds |λ| where √λmax(K) does not (a strong flap damper on a light
  // mode is an overdamped, fast real eigenvalue that RK4 must resolve). The
  // sum of the two bounds both; their tangents at the step's start hold the
  // damper schedule and the elastomer's rate dependence.
  const HingeTangent h = hub_.add_moments(at, q_, v_, f_);
  double damping = 0.0;
  if (root.flap_hinge && !clamped_) {
    damping += std::abs(h.c_beta) * sp.modes.shapes.row(*root.flap_hinge).squaredNorm();
  }
  if (root.lag_hinge) {
    damping += std::abs(h.c_zeta) * sp.modes.shapes.row(*root.lag_hinge).squaredNorm();
  }
  return std::sqrt(std::max(lambda, 0.0)) + damping;
}

double ModalBladeSystem::displacement_error(const Eigen::VectorXd& dp) const {
  // BladeModel::deflection_measure of Φ dp, from the projected rows (rows 0
  // and 1 of sample_rows are the tip's flap and lag displacement).
  const ModalSpace& sp = space();
  auto hinge = [&](const Eigen::VectorXd& row) {
    return row.size() > 0 ? std::optional<double>(row.dot(dp)) : std::nullopt;
  };
  return structure::deflection_measure(sp.sample_rows.row(0).dot(dp), sp.sample_rows.row(1).dot(dp),
                                       case_.model.radius_m(), hinge(sp.flap_hinge_row),
                                       hinge(sp.lag_hinge_row));
}

BladeSample ModalBladeSystem::sample(const MotionState& s) const {
  // HubElements::sample of the physical state, from the projected rows (no
  // full-space product per step).
  const ModalSpace& sp = space();
  Eigen::Matrix<double, 6, 1> x = sp.sample_rows * s.q;
  if (clamped_) x += offset() * basis_.rigid_sample;
  const double rate = sp.sample_rows.row(0).dot(s.v);  // u has no rate: the clamp holds it.
  const double radius = case_.model.radius_m();
  BladeSample out;
  out.tip_flap_pct_R = 100.0 * (x[0] + basis_.tip_flap_at_rest_m) / radius;
  out.tip_flap_rate_pct_R_per_s = 100.0 * rate / radius;
  out.tip_lag_pct_R = 100.0 * x[1] / radius;
  out.tip_twist_deg = x[2] * units::kRadToDeg;
  out.root_flap_moment_N_m = x[3];
  out.root_lag_moment_N_m = x[4];
  out.root_torsion_moment_N_m = x[5];
  load_hinge_entries(s.q, s.v);
  const structure::RootDofs& root = case_.model.root_dofs();
  if (root.flap_hinge) out.flap_hinge_deg = q_[*root.flap_hinge] * units::kRadToDeg;
  if (root.lag_hinge) out.lag_hinge_deg = q_[*root.lag_hinge] * units::kRadToDeg;
  hub_.hinge_root_moments(s.t, q_, v_, f_, out);
  if (clamped_) {
    out.root_flap_moment_N_m = -reaction(s.t, s.q, s.v);  // The clamp's moment.
    // The clamped hinge sits exactly at the stop angle (clearance 0): in contact.
    double& g = hub_.stop_id(*clamped_) == StopId::kDroop ? out.droop_clearance_deg
                                                          : out.flap_clearance_deg;
    g = std::min(g, BladeSample::kClampClearanceDeg);
  }
  return out;
}

double ModalBladeSystem::aero_torque_at(const MotionState& s) {
  if (!case_.has_aero() || motion_.empty()) return 0.0;
  // On the modal strips, as the modal force evaluates the loads.
  station_motion(s.q, s.v);
  return loads_.aero_loads(instant_at(case_, s.t), motion_, station_loads_);
}

}  // namespace bladesail::dynamics
