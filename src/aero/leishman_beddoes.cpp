#include "aero/leishman_beddoes.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/units.hpp"

namespace bladesail::aero {

namespace {

/// C¹ smooth step: 0 for x <= 0, 1 for x >= 1.
double smoothstep(double x) {
  const double t = std::clamp(x, 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

/// Kirchhoff factor ((1 + √f)/2)² and its derivative in f.
double kirchhoff(double f) {
  const double r = std::sqrt(std::clamp(f, 0.0, 1.0));
  return 0.25 * (1.0 + r) * (1.0 + r);
}
double kirchhoff_slope(double f) {
  const double r = std::max(std::sqrt(std::clamp(f, 0.0, 1.0)), 1e-2);
  return (1.0 + r) / (4.0 * r);
}

}  // namespace

std::string LbOptions::validate() const {
  if (!(min_speed_mps > 0.0)) return "min_speed_mps must be positive";
  if (!(full_speed_mps > min_speed_mps)) return "full_speed_mps must exceed min_speed_mps";
  if (!(alpha_full_deg > 0.0 && alpha_off_deg > alpha_full_deg && alpha_off_deg <= 90.0)) {
    return "need 0 < alpha_full_deg < alpha_off_deg <= 90";
  }
  return "";
}

LeishmanBeddoesModel::LeishmanBeddoesModel(std::shared_ptr<const Airfoil> airfoil, Options options)
    : airfoil_(airfoil),
      qs_(airfoil, QuasiSteadyModel::Options{options.noncirculatory}),
      options_(options) {
  const std::string why = options_.validate();
  if (!why.empty()) throw std::invalid_argument("Leishman-Beddoes options: " + why);
}

LeishmanBeddoesModel::Indicial LeishmanBeddoesModel::indicial(double mach) const {
  const LbConstants& c = airfoil_->lb();
  const double w = compressibility_weight(mach);
  const double m = std::min(mach, 0.9);
  const double beta2 = 1.0 - m * m;
  auto mix = [w](double inc, double comp) { return inc + w * (comp - inc); };
  return {mix(c.a1_inc, c.a1), mix(c.b1_inc, c.b1) * beta2, mix(c.a2_inc, c.a2),
          mix(c.b2_inc, c.b2) * beta2};
}

double LeishmanBeddoesModel::rate(const SectionFlow& f, const SectionGeometry& g) const {
  return 2.0 * std::max(f.speed_n, options_.min_speed_mps) / g.chord_m;
}

double LeishmanBeddoesModel::alpha_lag(const SectionFlow& f) const {
  // atan2(w_34, |u|): bounded (±90°) and continuous through reverse flow, so the
  // lag states never see the ±180° wrap; equal to α in forward flow, where LB is
  // used. From α itself (no second atan2): in reverse flow it is ±π − α.
  const double a = f.alpha_rad;
  return std::signbit(f.u_chord) ? std::copysign(units::kPi, a) - a : a;
}

double LeishmanBeddoesModel::separation_point(double alpha_rad, double spoiler) const {
  const double a = wrap_angle(alpha_rad);
  return separation_from_cn(airfoil_->at(a, spoiler).cn(a), a);
}

double LeishmanBeddoesModel::separation_from_cn(double cn, double a) const {
  const LbConstants& c = airfoil_->lb();
  const double lin = c.cn_alpha_per_rad * (a - c.alpha0_rad);
  if (std::abs(lin) < 1e-9) return 1.0;
  const double r = cn / lin;
  if (r >= 1.0) return 1.0;
  if (r <= 0.25) return 0.0;
  const double s = 2.0 * std::sqrt(r) - 1.0;
  return s * s;
}

double LeishmanBeddoesModel::unsteady_weight(const SectionFlow& f) const {
  const double ws = smoothstep((f.speed_n - options_.min_speed_mps) /
                               (options_.full_speed_mps - options_.min_speed_mps));
  const double a = std::abs(f.alpha_rad) * units::kRadToDeg;
  const double wa = 1.0 - smoothstep((a - options_.alpha_full_deg) /
                                     (options_.alpha_off_deg - options_.alpha_full_deg));
  return ws * wa;
}

LeishmanBeddoesModel::State LeishmanBeddoesModel::initial_state(const SectionKinematics& k,
                                                                const SectionGeometry& g) const {
  FlowTrig trig;
  const SectionFlow f = section_flow(k, g, trig);
  const Indicial ind = indicial(f.mach);
  const LbConstants& c = airfoil_->lb();
  const double al = alpha_lag(f);
  State x;
  x << ind.a1 * al, ind.a2 * al, c.cn_alpha_per_rad * (al - c.alpha0_rad),
      separation_point(al, k.spoiler_fraction), 0.0, 0.0;
  return x;
}

LeishmanBeddoesModel::State LeishmanBeddoesModel::derivatives(const State& x,
                                                              const SectionKinematics& k,
                                                              const SectionGeometry& g) const {
  FlowTrig trig;
  return derivatives(x, section_flow(k, g, trig), k, g);
}

LeishmanBeddoesModel::State LeishmanBeddoesModel::derivatives(const State& x, const SectionFlow& f,
                                                              const SectionKinematics& k,
                                                              const SectionGeometry& g) const {
  const LbConstants& c = airfoil_->lb();
  const Indicial ind = indicial(f.mach);
  const double r = rate(f, g);
  const double al = alpha_lag(f);
  const double al_dot = (f.u_chord >= 0.0 ? 1.0 : -1.0) * f.alpha_dot_rad_per_s;
  State dx;
  dx[0] = r * ind.b1 * (ind.a1 * al - x[0]);
  dx[1] = r * ind.b2 * (ind.a2 * al - x[1]);
  const double direct = 1.0 - ind.a1 - ind.a2;
  const double alpha_e = direct * al + x[0] + x[1];
  const double cn_c = c.cn_alpha_per_rad * (alpha_e - c.alpha0_rad);
  dx[2] = r * (cn_c - x[2]) / c.t_p;
  // Separation point follows the static f at the angle equivalent to the lagged load.
  const double alpha_f = x[2] / c.cn_alpha_per_rad + c.alpha0_rad;
  const double f_target = separation_point(alpha_f, k.spoiler_fraction);
  const bool stalled = std::abs(x[2]) > c.cn1;
  const double tau = x[5];
  const double t_f = (stalled && tau >= c.t_vl) ? 0.5 * c.t_f : c.t_f;
  dx[3] = r * (f_target - x[3]) / t_f;
  // Vortex lift: accumulates the change of the lost circulatory lift while the
  // vortex is being fed (LE separation onset until it leaves the chord), decays always.
  const bool feeding = stalled && tau < c.t_vl;
  double cv_dot = 0.0;
  if (feeding) {
    const double cn_c_dot = c.cn_alpha_per_rad * (direct * al_dot + dx[0] + dx[1]);
    cv_dot = cn_c_dot * (1.0 - kirchhoff(x[3])) - cn_c * kirchhoff_slope(x[3]) * dx[3];
  }
  const double t_v = tau < c.t_vl ? c.t_v : 0.5 * c.t_v;
  dx[4] = cv_dot - r * x[4] / t_v;
  // Vortex clock: runs while separated at the leading edge, relaxes to 0 after.
  // (held once the vortex is long gone, so the state stays bounded in deep stall).
  dx[5] = stalled ? (tau < 3.0 * c.t_vl ? r : 0.0) : -r * tau;
  return dx;
}

StaticPart LeishmanBeddoesModel::unsteady_part(const State& x, const SectionFlow& f,
                                               double spoiler) const {
  const LbConstants& c = airfoil_->lb();
  const Indicial ind = indicial(f.mach);
  // One look-up and one sincos serve the table coefficients and f(α_E) (α_E is
  // a lagged copy of the bounded α_lag, so the wrap is the identity: the
  // separation point then sees exactly the angle and cn used here).
  const double alpha_e = (1.0 - ind.a1 - ind.a2) * alpha_lag(f) + x[0] + x[1];
  const Coefficients t = airfoil_->at(alpha_e, spoiler);
  const double ca = std::cos(alpha_e), sa = std::sin(alpha_e);
  const double cn_table = t.cl * ca + t.cd * sa, cc_table = t.cl * sa - t.cd * ca;
  const double f_dyn = std::clamp(x[3], 0.0, 1.0);
  const double f_static = separation_from_cn(cn_table, wrap_angle(alpha_e));
  const double r_dyn = std::sqrt(f_dyn), r_static = std::sqrt(f_static);
  const double lin = c.cn_alpha_per_rad * (alpha_e - c.alpha0_rad);
  // Table value + (dynamic − static) Kirchhoff correction: exact static round trip.
  auto kirchhoff_r = [](double r) { return 0.25 * (1.0 + r) * (1.0 + r); };
  const double cn_f = cn_table + lin * (kirchhoff_r(r_dyn) - kirchhoff_r(r_static));
  const double cc = cc_table + c.eta * lin * sa * (r_dyn - r_static);
  // Centre of pressure: LB's law x_cp(f) = k0 + k1(1 − f) + k2 sin(πf²) applied as
  // table + (dynamic − static) moment, so it reduces to the table when f'' = f(α_E).
  auto arm = [&c](double fs) {
    return c.k0 + c.k1 * (1.0 - fs) + c.k2 * std::sin(units::kPi * fs * fs);
  };
  const double arm_static = arm(f_static);
  const double arm_dyn = f_dyn == f_static ? arm_static : arm(f_dyn);
  StaticPart p;
  p.cn = cn_f + x[4];
  p.cc = cc;
  p.cm = t.cm + cn_f * arm_dyn - cn_table * arm_static;
  if (x[4] != 0.0) {
    // Vortex centre of pressure travels 0 → 0.4 c; the ends are exact without a cos.
    const double tau_ratio = std::clamp(x[5] / c.t_vl, 0.0, 1.0);
    const double x_vortex = tau_ratio == 0.0   ? 0.0
                            : tau_ratio == 1.0 ? 0.4
                                               : 0.2 * (1.0 - std::cos(units::kPi * tau_ratio));
    p.cm -= x_vortex * x[4];
  }
  return p;
}

double LeishmanBeddoesModel::compressibility_weight(double mach) const {
  const LbConstants& c = airfoil_->lb();
  return smoothstep((mach - c.mach_incompressible) / (c.mach_compressible - c.mach_incompressible));
}

ApparentMass LeishmanBeddoesModel::noncirculatory(const SectionFlow& f, const SectionKinematics& k,
                                                  const SectionGeometry& g) const {
  const ApparentMass inc = apparent_mass(f, k, g);
  const double wc = compressibility_weight(f.mach);
  if (wc == 0.0) return inc;
  // Compressible impulsive normal force (Leishman & Beddoes 1989) in its
  // quasi-steady limit: the impulsive time constants K T_I ~ c/a (a few ms) are
  // far shorter than any rotor time scale, and as states they would be the
  // stiffest part of the system. C_N^I = 4 K_α (T_I/M) α̇ + K_q (T_I/M) q̇ with
  // T_I/M = c/V and q = θ̇ c/V. The factor 1/M cancels: no blow-up at low Mach.
  const LbConstants& c = airfoil_->lb();
  const double m = std::min(f.mach, 0.9);
  const double beta = std::sqrt(1.0 - m * m);
  const double ab = c.a1 * c.b1 + c.a2 * c.b2;
  const double k_alpha = 0.75 / ((1.0 - m) + units::kPi * beta * m * m * ab);
  const double k_q = 0.75 / ((1.0 - m) + 2.0 * units::kPi * beta * m * m * ab);
  const double v = std::max(f.speed_n, options_.min_speed_mps);
  const double t_over_m = g.chord_m / v;
  const double alpha_dot = (f.u_chord >= 0.0 ? 1.0 : -1.0) * f.alpha_dot_rad_per_s;
  const double q_dot = k.theta_ddot_rad_per_s2 * g.chord_m / v;
  const double cn_i = 4.0 * k_alpha * t_over_m * alpha_dot + k_q * t_over_m * q_dot;
  const double n_i = f.q_n_Pa * g.chord_m * cn_i;
  ApparentMass out;
  out.normal_N_per_m = inc.normal_N_per_m + wc * (n_i - inc.normal_N_per_m);
  // The change of normal force acts at mid-chord (the impulsive loading's centre).
  out.moment_N_m_per_m = inc.moment_N_m_per_m + (out.normal_N_per_m - inc.normal_N_per_m) *
                                                    g.chord_m * (g.elastic_axis_over_c - 0.5);
  return out;
}

SectionLoads LeishmanBeddoesModel::loads(const State& x, const SectionKinematics& k,
                                         const SectionGeometry& g) const {
  FlowTrig trig;
  const SectionFlow f = section_flow(k, g, trig);
  return loads(x, f, trig, k, g);
}

SectionLoads LeishmanBeddoesModel::loads_and_derivatives(const State& x, const SectionKinematics& k,
                                                         const SectionGeometry& g,
                                                         State& dx) const {
  FlowTrig trig;
  const SectionFlow f = section_flow(k, g, trig);
  dx = derivatives(x, f, k, g);
  return loads(x, f, trig, k, g);
}

SectionLoads LeishmanBeddoesModel::loads(const State& x, const SectionFlow& f, const FlowTrig& trig,
                                         const SectionKinematics& k,
                                         const SectionGeometry& g) const {
  const StaticPart qs = qs_.static_part(f, trig, k.spoiler_fraction);
  const double w = unsteady_weight(f);
  StaticPart p = qs;
  if (w > 0.0) {
    const StaticPart lb = unsteady_part(x, f, k.spoiler_fraction);
    p.cn = qs.cn + w * (lb.cn - qs.cn);
    p.cc = qs.cc + w * (lb.cc - qs.cc);
    p.cm = qs.cm + w * (lb.cm - qs.cm);
  }
  const ApparentMass nc = options_.noncirculatory ? noncirculatory(f, k, g) : ApparentMass{};
  SectionLoads out = assemble_loads(p, f, trig, k, g, nc);
  out.unsteady_weight = w;
  return out;
}

}  // namespace bladesail::aero
