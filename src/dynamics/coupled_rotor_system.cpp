#include "dynamics/coupled_rotor_system.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "core/units.hpp"
#include "dynamics/blade_loads.hpp"
#include "dynamics/hub_elements.hpp"
#include "structure/hinge_elements.hpp"
#include "structure/modes.hpp"

namespace bladesail::dynamics {

CoupledBladeBasis build_coupled_basis(const structure::BladeModel& model, double omega_ref,
                                      int elastic_modes, std::vector<AeroStation> stations) {
  const Eigen::VectorXd u = rigid_flap_rotation(model);
  if (u.size() == 0) throw ComputationError("the coupled blade model has no flap hinge");
  structure::ModeSet set;
  set.omega_rad_per_s = omega_ref;
  set.root = structure::RootCondition::kClamped;
  structure::ModeSet clamped;
  if (elastic_modes > 0) {
    clamped = structure::compute_modes(model, omega_ref, structure::RootCondition::kClamped,
                                       elastic_modes);
  }
  const Eigen::Index m = clamped.shapes.cols();
  set.shapes.resize(model.size(), 1 + m);
  set.shapes.col(0) = u;
  set.frequencies_rad_per_s.resize(1 + m);
  set.frequencies_rad_per_s[0] = 0.0;
  set.types.push_back(structure::ModeType::kFlap);
  set.energy_shares.push_back({1.0, 0.0, 0.0});
  for (Eigen::Index k = 0; k < m; ++k) {
    set.shapes.col(1 + k) = clamped.shapes.col(k);
    set.frequencies_rad_per_s[1 + k] = clamped.frequencies_rad_per_s[k];
    set.types.push_back(clamped.types[static_cast<std::size_t>(k)]);
    set.energy_shares.push_back(clamped.energy_shares[static_cast<std::size_t>(k)]);
  }
  CoupledBladeBasis b;
  b.mass = set.shapes.transpose() * (model.mass() * set.shapes);
  b.mass = 0.5 * (b.mass + b.mass.transpose()).eval();
  b.tip_flap_at_rest_m = model.tip_flap_m(Eigen::VectorXd::Zero(model.size()));
  b.space = project_space(model, std::move(set), stations, omega_ref);
  b.stations = std::move(stations);
  return b;
}

struct CoupledRotorSystem::Blade {
  BladeCase bc;
  BladeLoads loads;
  int index = 0;
  double sign = 1.0;  ///< Teeter: β_k = sign · β_T.
  // Scratch (one evaluation at a time: a system belongs to one run).
  mutable std::vector<StationMotion> motion;
  mutable std::vector<structure::SectionLoad> station_loads;
  mutable Eigen::VectorXd xi, xid, f, values, rates, load_values, coriolis, kron;
  Blade(const BladeCase& c, const std::vector<AeroStation>& stations, int k)
      : bc(c), loads(bc, stations), index(k), sign(k == 0 ? 1.0 : -1.0), motion(stations.size()) {}
};

CoupledRotorSystem::CoupledRotorSystem(const CoupledRotorCase& c) : case_(c) {
  const rotor::Hub& hub = c.rotor.hub;
  if (!hub.coupled) throw ComputationError(c.rotor.name + " has no teetering or gimballed hub");
  hub_dofs_ = hub.type == rotor::HubType::kGimballed ? 2 : 1;
  modes_ = c.basis.size() - 1;
  const int n = hub.blades;
  size_ = hub_dofs_ + n * modes_;
  for (int k = 0; k < n; ++k) {
    const BladeCase bc{c.blade_rotor,      c.model,
                       c.environment,      c.operation,
                       c.quasi_steady,     c.density_kg_per_m3,
                       c.gravity_m_per_s2, 2.0 * units::kPi * k / n,
                       c.unsteady};
    blades_.push_back(std::make_unique<Blade>(bc, c.basis.stations, k));
  }
  if (hub.coupled->restraint) restraint_ = &*hub.coupled->restraint;
  mass_ = c.basis.mass;
  if (!gimballed() && hub.coupled->undersling_m > 0.0) {
    // The blades lie h below the teeter hinge: teetering by β moves each
    // blade radially by h β_k. Its mass M_b and the lag modes' ∫ m v dr.
    undersling_ = hub.coupled->undersling_m;
    lag_mass_row_ = Eigen::VectorXd::Zero(modes_);
    for (const structure::GaussPoint& g : c.model.gauss_points()) {
      const double m = c.blade_rotor.blade.at(g.r_m).mass_kg_per_m * g.weight_m;
      blade_mass_kg_ += m;
      for (Eigen::Index k = 0; k < modes_; ++k) {
        lag_mass_row_[k] +=
            m * c.model.displacement_at(c.basis.space.modes.shapes.col(1 + k), g.r_m).v_m;
      }
    }
    mass_(0, 0) += blade_mass_kg_ * undersling_ * undersling_;
  }
  const double ib = c.basis.mass(0, 0);  // uᵀ M u: a blade's flap inertia about the axis.
  tilt_inertia_kg_m2_ =
      (gimballed() ? 0.5 * n : static_cast<double>(n)) * ib + hub.coupled->hub_inertia_kg_m2;
  if (gimballed()) {
    const double kappa = hub.coupled->joint == rotor::DriveJoint::kShaft       ? 1.0
                         : hub.coupled->joint == rotor::DriveJoint::kHubNormal ? 0.0
                                                                               : 0.5;
    spin_up_extra_ = (2.0 * kappa - 1.0) * 0.5 * n * ib;
    kappa_ = kappa;
  }
  tangent_.resize(size_, size_);
}

CoupledRotorSystem::~CoupledRotorSystem() = default;

Eigen::Index CoupledRotorSystem::blade_offset(int k) const { return hub_dofs_ + k * modes_; }

Eigen::Vector2d CoupledRotorSystem::hub_coordinates(const Eigen::VectorXd& z) const {
  return gimballed() ? Eigen::Vector2d(z[0], z[1]) : Eigen::Vector2d(z[0], 0.0);
}

CoupledRotorSystem::Kinematics CoupledRotorSystem::kinematics(const Blade& b, double t) const {
  const operation::RotorSpeedSample rs = rotor_speed_at(b.bc, t);
  const double psi = case_.operation.initial_azimuth_rad + rs.azimuth_rad + b.bc.azimuth_offset_rad;
  const double omega = rs.omega_rad_per_s, omega_dot = rs.omega_dot_rad_per_s2;
  Kinematics k;
  if (!gimballed()) {
    k.t[0] = b.sign;
    return k;
  }
  const double c = std::cos(psi), s = std::sin(psi);
  k.t = {c, s};
  k.td = {-omega * s, omega * c};
  k.tdd = {-omega * omega * c - omega_dot * s, -omega * omega * s + omega_dot * c};
  return k;
}

void CoupledRotorSystem::blade_coordinates(const Blade& b, const Kinematics& k,
                                           const Eigen::VectorXd& z, const Eigen::VectorXd& zd,
                                           Eigen::VectorXd& xi, Eigen::VectorXd& xid,
                                           double& beta_rest) const {
  const Eigen::Vector2d g = hub_coordinates(z), gd = hub_coordinates(zd);
  xi.resize(1 + modes_);
  xid.resize(1 + modes_);
  xi[0] = k.t.dot(g);
  xid[0] = k.t.dot(gd) + k.td.dot(g);
  beta_rest = 2.0 * k.td.dot(gd) + k.tdd.dot(g);
  if (modes_ == 0) return;
  xi.tail(modes_) = z.segment(blade_offset(b.index), modes_);
  xid.tail(modes_) = zd.segment(blade_offset(b.index), modes_);
}

Instant CoupledRotorSystem::blade_instant(const Blade& b, double t, double beta) const {
  Instant at = instant_at(b.bc, t);
  if (swashplate_ != nullptr) {
    const Eigen::Vector3d sw = swashplate_->position(t);
    at.controls.collective_rad = sw[0];
    at.controls.cyclic_cos_rad = sw[1];
    at.controls.cyclic_sin_rad = sw[2];
  }
  at.controls.collective_rad -= std::tan(case_.rotor.hub.coupled->delta3_rad) * beta;
  return at;
}

void CoupledRotorSystem::station_motion(const Blade& b, const Eigen::VectorXd& xi,
                                        const Eigen::VectorXd& xid) const {
  const ModalSpace& sp = case_.basis.space;
  b.values.noalias() = sp.station_rows * xi;
  b.rates.noalias() = sp.station_rows * xid;
  for (std::size_t i = 0; i < b.motion.size(); ++i) {
    const auto v = b.values.segment<5>(5 * static_cast<Eigen::Index>(i));
    const auto r = b.rates.segment<5>(5 * static_cast<Eigen::Index>(i));
    b.motion[i] = {{v[0], v[1], v[2], v[3], v[4]}, {r[0], r[1], r[2], r[3], r[4]}};
  }
}

double CoupledRotorSystem::blade_force(const Blade& b, const Instant& at, const Eigen::VectorXd& xi,
                                       const Eigen::VectorXd& xid, Eigen::VectorXd& out) const {
  const ModalSpace& sp = case_.basis.space;
  const double omega = at.omega_rad_per_s, w2 = omega * omega;
  out = w2 * sp.centrifugal + at.omega_dot_rad_per_s2 * sp.omega_dot;
  out.noalias() += sp.gravity * at.gravity_blade;
  out.noalias() -= sp.k0 * xi;
  out.noalias() -= w2 * (sp.k2 * xi);
  // Coriolis: Ω Σ_j ξ̇_j (A_j ξ + c_j).
  const Eigen::Index m = xi.size();
  b.coriolis.noalias() = sp.coriolis_c * xid;
  b.kron.resize(m * m);
  for (Eigen::Index j = 0; j < m; ++j) b.kron.segment(j * m, m) = xid[j] * xi;
  b.coriolis.noalias() += sp.coriolis_a_stacked * b.kron;
  out += omega * b.coriolis;
  if (undersling_ > 0.0) add_undersling(at, xi, xid, out);
  if (!b.bc.has_aero()) return 0.0;
  station_motion(b, xi, xid);
  const double torque = b.loads.aero_loads(at, b.motion, b.station_loads);
  b.load_values.resize(3 * static_cast<Eigen::Index>(b.station_loads.size()));
  for (std::size_t i = 0; i < b.station_loads.size(); ++i) {
    const auto j = 3 * static_cast<Eigen::Index>(i);
    b.load_values[j] = b.station_loads[i].flap_N_per_m;
    b.load_values[j + 1] = b.station_loads[i].lag_N_per_m;
    b.load_values[j + 2] = b.station_loads[i].torsion_N_m_per_m;
  }
  out.noalias() += sp.station_loads * b.load_values;
  return torque;
}

void CoupledRotorSystem::add_undersling(const Instant& at, const Eigen::VectorXd& xi,
                                        const Eigen::VectorXd& xid, Eigen::VectorXd& out) const {
  // With x = r + h β the centrifugal potential −½Ω²∫m x² gives M_b h² Ω² β,
  // gravity M_b h (g_x + g_z β) (the pendulum below the hinge), and the
  // radial rate h β̇ the Coriolis pair: −2Ω h β̇ ∫m v on the lag, +2Ω h ∫m v̇ on β.
  const double h = undersling_, w = at.omega_rad_per_s, mb = blade_mass_kg_;
  out[0] +=
      mb * h * h * w * w * xi[0] + mb * h * (at.gravity_blade.x() + at.gravity_blade.z() * xi[0]);
  if (modes_ == 0) return;
  out[0] += 2.0 * w * h * lag_mass_row_.dot(xid.tail(modes_));
  out.tail(modes_) -= 2.0 * w * h * xid[0] * lag_mass_row_;
}

double CoupledRotorSystem::restraint_clearance(const Eigen::VectorXd& z) const {
  if (!restraint_engaged()) return 1.0;
  return restraint_->angle_rad - hub_coordinates(z).norm();
}

Eigen::Vector2d CoupledRotorSystem::transmitted_moment(double t, const Eigen::VectorXd& z,
                                                       const Eigen::VectorXd& zd,
                                                       Eigen::Matrix2d* k,
                                                       Eigen::Matrix2d* c) const {
  const rotor::CoupledHub& h = *case_.rotor.hub.coupled;
  const Eigen::Vector2d g = hub_coordinates(z), gd = hub_coordinates(zd);
  // The spring and damper sit between the hub and the rotating mast: the
  // damper sees the tilt rate relative to the mast, ġ + Ω J g with
  // J (βc, βs) = (βs, −βc) (the teeter angle is measured on the mast already).
  const double omega = gimballed() ? rotor_speed_at(blades_.front()->bc, t).omega_rad_per_s : 0.0;
  Eigen::Matrix2d j;
  j << 0.0, 1.0, -1.0, 0.0;
  const Eigen::Vector2d relative = gd + omega * (j * g);
  Eigen::Vector2d f = -h.spring_N_m_per_rad * g - h.damping_N_m_s_per_rad * relative;
  Eigen::Matrix2d kk =
      h.spring_N_m_per_rad * Eigen::Matrix2d::Identity() + h.damping_N_m_s_per_rad * omega * j;
  Eigen::Matrix2d cc = h.damping_N_m_s_per_rad * Eigen::Matrix2d::Identity();
  const double r = g.norm();
  if (restraint_engaged() && r > restraint_->angle_rad) {
    // A stiff spring (and damper) on the magnitude, along the tilt direction.
    const Eigen::Vector2d n = g / r;
    const double pen = r - restraint_->angle_rad;
    f -= (restraint_->stiffness_N_m_per_rad * pen + restraint_->damping_N_m_s_per_rad * n.dot(gd)) *
         n;
    const Eigen::Matrix2d nn = n * n.transpose();
    kk += restraint_->stiffness_N_m_per_rad * (nn + (pen / r) * (Eigen::Matrix2d::Identity() - nn));
    cc += restraint_->damping_N_m_s_per_rad * nn;
  }
  if (k) *k = kk;
  if (c) *c = cc;
  return f;
}

void CoupledRotorSystem::hub_force(double t, const Eigen::VectorXd& z, const Eigen::VectorXd& zd,
                                   Eigen::VectorXd& out, Eigen::Matrix2d* k,
                                   Eigen::Matrix2d* c) const {
  Eigen::Vector2d f = transmitted_moment(t, z, zd, k, c);
  const operation::RotorSpeedSample rs = rotor_speed_at(blades_.front()->bc, t);
  const double omega = rs.omega_rad_per_s, omega_dot = rs.omega_dot_rad_per_s2;
  const Eigen::Vector2d g = hub_coordinates(z), gd = hub_coordinates(zd);
  const rotor::CoupledHub& h = *case_.rotor.hub.coupled;
  if (gimballed()) {
    // The blades' spin-up correction (2κ − 1) I_d Ω̇ and the hub's own
    // gyroscopic and spin-up moments I_hp (Ω J ġ + κ Ω̇ J g).
    Eigen::Matrix2d j;
    j << 0.0, 1.0, -1.0, 0.0;
    const double a = spin_up_extra_ + kappa_ * h.hub_polar_inertia_kg_m2;
    f -= a * omega_dot * (j * g) + h.hub_polar_inertia_kg_m2 * omega * (j * gd);
    if (k) *k += a * omega_dot * j;
    if (c) *c += h.hub_polar_inertia_kg_m2 * omega * j;
  } else if (h.hub_inertia_kg_m2 > 0.0) {
    // The yoke teeters with the blades: a slender bar along them, whose
    // centrifugal stiffness equals its inertia times Ω².
    f[0] -= h.hub_inertia_kg_m2 * omega * omega * g[0];
    if (k) (*k)(0, 0) += h.hub_inertia_kg_m2 * omega * omega;
  }
  out.head(hub_dofs_) += f.head(hub_dofs_);
}

void CoupledRotorSystem::force(double t, const Eigen::VectorXd& z, const Eigen::VectorXd& zd,
                               Eigen::VectorXd& out) const {
  out.setZero(size_);
  const Eigen::MatrixXd& mass = mass_;
  for (std::size_t k = 0; k < blades_.size(); ++k) {
    const Blade& b = *blades_[k];
    const Kinematics kin = kinematics(b, t);
    double rest = 0.0;
    blade_coordinates(b, kin, z, zd, b.xi, b.xid, rest);
    const Instant at = blade_instant(b, t, b.xi[0]);
    blade_force(b, at, b.xi, b.xid, b.f);
    b.f.noalias() -= rest * mass.col(0);
    out.head(hub_dofs_) += kin.t.head(hub_dofs_) * b.f[0];
    if (modes_ > 0) out.segment(blade_offset(static_cast<int>(k)), modes_) += b.f.tail(modes_);
  }
  hub_force(t, z, zd, out);
}

void CoupledRotorSystem::assemble_mass(double t, Eigen::MatrixXd& m) const {
  const Eigen::MatrixXd& mp = mass_;
  m.setZero(size_, size_);
  const auto h = hub_dofs_;
  for (std::size_t k = 0; k < blades_.size(); ++k) {
    const Blade& b = *blades_[k];
    const Eigen::VectorXd tk = kinematics(b, t).t.head(h);
    m.topLeftCorner(h, h) += mp(0, 0) * tk * tk.transpose();
    if (modes_ == 0) continue;
    const Eigen::Index o = blade_offset(static_cast<int>(k));
    m.block(0, o, h, modes_) += tk * mp.row(0).tail(modes_);
    m.block(o, 0, modes_, h) += mp.col(0).tail(modes_) * tk.transpose();
    m.block(o, o, modes_, modes_) += mp.bottomRightCorner(modes_, modes_);
  }
  m.topLeftCorner(h, h).diagonal().array() += case_.rotor.hub.coupled->hub_inertia_kg_m2;
}

void CoupledRotorSystem::mass_times(double t, const Eigen::VectorXd&, const Eigen::VectorXd& a,
                                    Eigen::VectorXd& out) const {
  assemble_mass(t, mass_scratch_);  // In a member: no allocation per Newton iteration.
  out.noalias() = mass_scratch_ * a;
}

void CoupledRotorSystem::solve_mass(double t, const Eigen::VectorXd&, const Eigen::VectorXd& rhs,
                                    Eigen::VectorXd& out) {
  assemble_mass(t, mass_scratch_);
  out = mass_scratch_.ldlt().solve(rhs);
}

void CoupledRotorSystem::factor_tangent(double t, const Eigen::VectorXd& z,
                                        const Eigen::VectorXd& zd, double c_m, double c_v,
                                        double c_q) {
  const ModalSpace& sp = case_.basis.space;
  const Eigen::MatrixXd& mp = mass_;
  const auto h = hub_dofs_;
  assemble_mass(t, tangent_);
  tangent_ *= c_m;
  for (std::size_t k = 0; k < blades_.size(); ++k) {
    const Blade& b = *blades_[k];
    const double w = rotor_speed_at(b.bc, t).omega_rad_per_s;
    const Kinematics kin = kinematics(b, t);
    const Eigen::VectorXd tk = kin.t.head(h), tdk = kin.td.head(h), tddk = kin.tdd.head(h);
    // Blade stiffness K_ψ = K0 + Ω²K2 in ξ, and the hub kinematics' rate
    // (2ṫ) and displacement (ẗ) terms of M_ψ C̈ z: ξ = C z, so
    // S_ξ = C_kᵀ [c_q K_ψ C_k + M_ψ e₀ (c_v 2ṫᵀ + c_q ẗᵀ)] on the g columns.
    const Eigen::MatrixXd kp = sp.k0 + w * w * sp.k2;
    Eigen::MatrixXd ck = Eigen::MatrixXd::Zero(1 + modes_, size_);  // C_k
    ck.block(0, 0, 1, h) = tk.transpose();
    if (modes_ > 0) {
      ck.block(1, blade_offset(static_cast<int>(k)), modes_, modes_).setIdentity();
    }
    Eigen::MatrixXd kx = kp;
    Eigen::MatrixXd cx = Eigen::MatrixXd::Zero(1 + modes_, 1 + modes_);
    if (undersling_ > 0.0) {
      const double g_z = instant_at(b.bc, t).gravity_blade.z(), hh = undersling_;
      kx(0, 0) -= blade_mass_kg_ * hh * (hh * w * w + g_z);
      if (modes_ > 0) {
        cx.block(0, 1, 1, modes_) = -2.0 * w * hh * lag_mass_row_.transpose();
        cx.block(1, 0, modes_, 1) = 2.0 * w * hh * lag_mass_row_;
      }
    }
    Eigen::MatrixXd inner = (c_q * kx + c_v * cx) * ck;
    inner.leftCols(h) += mp.col(0) * (2.0 * c_v * tdk + c_q * tddk).transpose();
    tangent_.noalias() += ck.transpose() * inner;
  }
  Eigen::VectorXd scratch = Eigen::VectorXd::Zero(size_);
  Eigen::Matrix2d kh, chh;
  hub_force(t, z, zd, scratch, &kh, &chh);
  tangent_.topLeftCorner(h, h) += (c_q * kh + c_v * chh).topLeftCorner(h, h);
  lu_.compute(tangent_);
}

void CoupledRotorSystem::solve_tangent(const Eigen::VectorXd& rhs, Eigen::VectorXd& out) {
  out = lu_.solve(rhs);
}

double CoupledRotorSystem::displacement_error(const Eigen::VectorXd& dz) const {
  // The hub angles move every tip by R times (rad = tip/R); the modes' tips.
  double e = dz.head(hub_dofs_).cwiseAbs().maxCoeff();
  const double radius = case_.rotor.hub.radius_m;
  const auto tip = case_.basis.space.sample_rows.row(0);
  for (int k = 0; k < blades() && modes_ > 0; ++k) {
    e = std::max(e, std::abs(tip.tail(modes_).dot(dz.segment(blade_offset(k), modes_))) / radius);
  }
  return e;
}

double CoupledRotorSystem::event(int, double, const Eigen::VectorXd& z,
                                 const Eigen::VectorXd&) const {
  return restraint_clearance(z);
}

bool CoupledRotorSystem::cross_event(int, MotionState& s) {
  if (restraint_clearance(s.q) > 0.0) return false;
  const Eigen::Vector2d g = hub_coordinates(s.q), gd = hub_coordinates(s.v);
  const double rate = g.norm() > 0.0 ? g.dot(gd) / g.norm() : 0.0;
  const bool impact = flight_ >= HubElements::kImpactFlight && rate >= HubElements::kImpactRate;
  if (impact) impacts_.add(rate * units::kRadToDeg, 0.5 * tilt_inertia_kg_m2_ * rate * rate);
  flight_ = 0.0;
  return impact;
}

bool CoupledRotorSystem::begin_step(MotionState& s) {
  if (!restraint_) return false;
  const bool before = restraint_on_;
  restraint_on_ = structure::stop_engaged(
      *restraint_, rotor_speed_at(blades_.front()->bc, s.t).fraction, restraint_on_);
  return restraint_on_ != before;
}

void CoupledRotorSystem::accept(const MotionState& s) {
  const double clearance = restraint_clearance(s.q);
  flight_ = clearance <= 0.0 ? 0.0 : std::max(flight_, clearance);
  if (case_.unsteady == nullptr) return;
  for (const auto& bp : blades_) {
    Blade& b = *bp;
    double rest = 0.0;
    blade_coordinates(b, kinematics(b, s.t), s.q, s.v, b.xi, b.xid, rest);
    station_motion(b, b.xi, b.xid);
    b.loads.accept_states(blade_instant(b, s.t, b.xi[0]), b.motion);
  }
}

double CoupledRotorSystem::blade_flap(int k, double t, const Eigen::VectorXd& z) const {
  const Blade& b = *blades_[static_cast<std::size_t>(k)];
  return kinematics(b, t).t.dot(hub_coordinates(z));
}

BladeSample CoupledRotorSystem::blade_sample(int k, const MotionState& s) const {
  const Blade& b = *blades_[static_cast<std::size_t>(k)];
  const Kinematics kin = kinematics(b, s.t);
  Eigen::VectorXd xi, xid, f;
  double rest = 0.0;
  blade_coordinates(b, kin, s.q, s.v, xi, xid, rest);
  Eigen::VectorXd xidd(xi.size());  // ξ̈ = C_k z̈ + 2Ċ_k ż + C̈_k z
  xidd[0] = kin.t.dot(hub_coordinates(s.a)) + rest;
  if (modes_ > 0) xidd.tail(modes_) = s.a.segment(blade_offset(k), modes_);
  blade_force(b, blade_instant(b, s.t, xi[0]), xi, xid, f);
  const auto& rows = case_.basis.space.sample_rows;
  const double radius = case_.rotor.hub.radius_m;
  const Eigen::Matrix<double, 6, 1> v = rows * xi, vd = rows * xid;
  BladeSample out;
  out.tip_flap_pct_R = 100.0 * (v[0] + case_.basis.tip_flap_at_rest_m) / radius;
  out.tip_flap_rate_pct_R_per_s = 100.0 * vd[0] / radius;
  out.tip_lag_pct_R = 100.0 * v[1] / radius;
  out.tip_twist_deg = v[2] * units::kRadToDeg;
  out.flap_hinge_deg = xi[0] * units::kRadToDeg;
  out.lag_hinge_deg = 0.0;
  // The hub's moment on the blade about the flap axis at the rotor axis:
  // the β row of M_ψ ξ̈ − F_ψ.
  out.root_flap_moment_N_m = mass_.row(0).dot(xidd) - f[0];
  out.root_lag_moment_N_m = v[4];
  out.root_torsion_moment_N_m = v[5];
  return out;
}

HubSample CoupledRotorSystem::hub_sample(const MotionState& s) const {
  const Eigen::Vector2d g = hub_coordinates(s.q), gd = hub_coordinates(s.v);
  HubSample h;
  h.tilt_cos_deg = g[0] * units::kRadToDeg;
  h.tilt_sin_deg = g[1] * units::kRadToDeg;
  h.tilt_deg = g.norm() * units::kRadToDeg;
  h.tilt_rate_deg_per_s = g.norm() > 0.0 ? g.dot(gd) / g.norm() * units::kRadToDeg : 0.0;
  h.hub_moment_N_m = transmitted_moment(s.t, s.q, s.v).norm();
  if (restraint_engaged()) {
    h.restraint_clearance_deg = restraint_->angle_rad * units::kRadToDeg - h.tilt_deg;
  }
  return h;
}

double CoupledRotorSystem::aero_torque_at(const MotionState& s) const {
  double torque = 0.0;
  Eigen::VectorXd f;
  for (const auto& bp : blades_) {
    const Blade& b = *bp;
    double rest = 0.0;
    blade_coordinates(b, kinematics(b, s.t), s.q, s.v, b.xi, b.xid, rest);
    torque += blade_force(b, blade_instant(b, s.t, b.xi[0]), b.xi, b.xid, f);
  }
  return torque;
}

}  // namespace bladesail::dynamics
