#include "analysis/coupled_transient.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "analysis/initial_state.hpp"
#include "core/units.hpp"

namespace bladesail::analysis {

namespace {

constexpr double kPeriodicTolerance = 0.01;  // deg and %R, as the blade solver's start.
constexpr int kMaxStaticIterations = 40;
constexpr double kMaxHubAngleDeg = 30.0;

dynamics::MotionState at_rest(const Eigen::VectorXd& z) {
  dynamics::MotionState s;
  s.q = z;
  s.v = s.a = Eigen::VectorXd::Zero(z.size());
  return s;
}

/// The equilibrium at rest: F(0, z, 0) = 0 by Newton with a finite-difference
/// Jacobian (the system is small) and step halving on the residual's norm.
/// A hub without stiffness at rest (no spring, off its restraint) is
/// neutral: with no net moment any tilt is an equilibrium and the least-norm
/// step keeps it level; a net moment carries it onto its restraint, from
/// where Newton goes on (without a restraint there is no equilibrium).
Eigen::VectorXd static_state(const dynamics::CoupledRotorSystem& held, StartSummary& info) {
  const Eigen::Index n = held.size();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  Eigen::VectorXd z = zero, r, r_try, col;
  held.force(0.0, z, zero, r);
  const double scale = std::max(1.0, r.cwiseAbs().maxCoeff());
  bool placed_on_restraint = false;
  for (int it = 1; it <= kMaxStaticIterations; ++it) {
    info.static_iterations = it;
    Eigen::MatrixXd jac(n, n);
    for (Eigen::Index j = 0; j < n; ++j) {
      const double h = 1e-7 * std::max(1.0, std::abs(z[j]));
      Eigen::VectorXd zp = z;
      zp[j] += h;
      held.force(0.0, zp, zero, col);
      jac.col(j) = (col - r) / h;
    }
    Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(jac);
    cod.setThreshold(1e-10);
    Eigen::VectorXd dz = cod.solve(-r);
    const double unbalanced = (jac * dz + r).norm();
    if (unbalanced > 1e-6 * scale) {
      // A net moment where the hub has no stiffness.
      const auto h = held.hub_dofs();
      const Eigen::VectorXd moment = (jac * dz + r).head(h);
      if (placed_on_restraint || held.restraint_angle_rad() <= 0.0 || moment.norm() == 0.0) {
        throw StartFailure(
            "static equilibrium at the start: a net moment acts on the hub at rest, which has "
            "no stiffness there (no spring, no restraint): give the hub a spring or a "
            "restraint, or start periodic at a speed");
      }
      z.head(h) = -(1.0 + 1e-3) * held.restraint_angle_rad() * moment.normalized();
      placed_on_restraint = true;
      held.force(0.0, z, zero, r);
      continue;
    }
    double step = 1.0;
    for (int cut = 0; cut < 30; ++cut, step *= 0.5) {
      held.force(0.0, z + step * dz, zero, r_try);
      if (r_try.norm() < r.norm() || r_try.norm() <= 1e-12 * scale) break;
    }
    z += step * dz;
    r = r_try;
    if (held.displacement_error(step * dz) < 1e-10) return z;
  }
  throw StartFailure("static equilibrium at the start did not converge in " +
                     std::to_string(kMaxStaticIterations) + " Newton iterations");
}

/// Hub angles and tip deflections at a state (for the periodic start's test).
std::vector<double> signature(const dynamics::CoupledRotorSystem& system,
                              const dynamics::MotionState& s) {
  const dynamics::HubSample h = system.hub_sample(s);
  std::vector<double> out{h.tilt_cos_deg, h.tilt_sin_deg};
  for (int k = 0; k < system.blades(); ++k) out.push_back(system.blade_sample(k, s).tip_flap_pct_R);
  return out;
}

dynamics::MotionState start_state(const rotor::Rotor& rotor, const Case& c,
                                  const SolverOptions& options,
                                  const dynamics::CoupledRotorCase& cc, StartSummary& info) {
  const double omega = c.operation.profile.at(0.0, rotor.hub.rotor_speed_rad_per_s).omega_rad_per_s;
  const bool periodic = c.initial.kind == InitialCondition::Kind::kPeriodic && omega > 0.0;
  const double period = omega > 0.0 ? 2.0 * units::kPi / omega : 0.0;
  const operation::Operation held =
      held_at_start(c.operation, periodic ? period * (c.initial.max_revolutions + 1.0) : 1.0);
  const dynamics::CoupledRotorCase hc{cc.rotor,           cc.blade_rotor, cc.model,
                                      cc.basis,           cc.environment, held,
                                      cc.quasi_steady,    cc.unsteady,    cc.density_kg_per_m3,
                                      cc.gravity_m_per_s2};
  dynamics::CoupledRotorSystem system(hc);
  dynamics::MotionState s = at_rest(static_state(system, info));
  if (!periodic) return s;
  std::vector<double> last = signature(system, s);
  const auto rotor_speed = [omega](double) { return omega; };
  double change = 0.0;
  for (info.revolutions = 1; info.revolutions <= static_cast<int>(c.initial.max_revolutions);
       ++info.revolutions) {
    const dynamics::DriverOutcome out = dynamics::integrate(
        system, s, info.revolutions * period, rotor_speed, options.driver, [](const auto&) {},
        options.cancel);
    if (options.progress) {
      options.progress("periodic start, revolution " + std::to_string(info.revolutions), -1.0);
    }
    if (!out.ok) {
      throw StartFailure("periodic start, revolution " + std::to_string(info.revolutions) + ": " +
                         out.failure);
    }
    const std::vector<double> now = signature(system, s);
    change = 0.0;
    for (std::size_t i = 0; i < now.size(); ++i)
      change = std::max(change, std::abs(now[i] - last[i]));
    last = now;
    if (change <= kPeriodicTolerance) {
      info.period_revolutions = 1;
      s.t = 0.0;
      return s;
    }
  }
  throw StartFailure("periodic start: the response at " +
                     std::to_string(100.0 * held.profile.fraction(0.0)) +
                     " %NR did not repeat within " + std::to_string(c.initial.max_revolutions) +
                     " revolutions (last change " + std::to_string(change) +
                     " %R or deg; raise initial/max_revolutions or start static)");
}

/// One row of observations: the blades', the hub's, the torque, the swashplate.
struct Observation {
  double t = 0.0;
  std::vector<dynamics::BladeSample> blades;
  dynamics::HubSample hub;
  double torque = 0.0;
  Eigen::Vector3d swashplate = Eigen::Vector3d::Zero();
};

std::vector<std::string> history_columns(int blades, bool gimbal, bool controlled, bool restraint) {
  std::vector<std::string> h{"time_s", "rotor_speed_pct", "azimuth_deg"};
  const char* names[] = {"tip_flap_pct_R",      "tip_lag_pct_R",          "tip_twist_deg",
                         "flap_hinge_deg",      "lag_hinge_deg",          "root_flap_moment_N_m",
                         "root_lag_moment_N_m", "root_torsion_moment_N_m"};
  for (int b = 0; b < blades; ++b) {
    for (const char* n : names) h.push_back(std::string(n) + "_" + std::to_string(b + 1));
  }
  h.push_back("rotor_aero_torque_N_m");
  if (gimbal) {
    h.insert(h.end(), {"gimbal_tilt_cos_deg", "gimbal_tilt_sin_deg", "gimbal_tilt_deg"});
  } else {
    h.push_back("teeter_deg");
  }
  h.push_back("hub_moment_N_m");
  if (controlled) {
    h.insert(h.end(), {"swashplate_collective_deg", "swashplate_cyclic_cos_deg",
                       "swashplate_cyclic_sin_deg"});
  }
  if (restraint) h.push_back("restraint_contact");
  return h;
}

std::vector<double> history_row(const Observation& o, const Case& c, double omega0, bool gimbal,
                                bool controlled, bool restraint) {
  const operation::RotorSpeedSample rs = c.operation.profile.at(o.t, omega0);
  const double psi = c.operation.initial_azimuth_rad + rs.azimuth_rad;
  std::vector<double> row{o.t, 100.0 * rs.fraction, std::fmod(psi * units::kRadToDeg, 360.0)};
  for (const dynamics::BladeSample& s : o.blades) {
    row.insert(row.end(), {s.tip_flap_pct_R, s.tip_lag_pct_R, s.tip_twist_deg, s.flap_hinge_deg,
                           s.lag_hinge_deg, s.root_flap_moment_N_m, s.root_lag_moment_N_m,
                           s.root_torsion_moment_N_m});
  }
  row.push_back(o.torque);
  if (gimbal) {
    row.insert(row.end(), {o.hub.tilt_cos_deg, o.hub.tilt_sin_deg, o.hub.tilt_deg});
  } else {
    row.push_back(o.hub.tilt_cos_deg);
  }
  row.push_back(o.hub.hub_moment_N_m);
  if (controlled) {
    for (int i = 0; i < 3; ++i) row.push_back(o.swashplate[i] * units::kRadToDeg);
  }
  if (restraint) row.push_back(o.hub.restraint_clearance_deg);  // A contact flag once interpolated.
  return row;
}

}  // namespace

Result simulate_coupled(const rotor::Rotor& rotor, const Case& c, const SolverOptions& options,
                        const CoupledPreparation& prepared,
                        const aero::QuasiSteadyModel* quasi_steady,
                        const aero::LeishmanBeddoesModel* unsteady, RotorController* controller) {
  const double omega0 = rotor.hub.rotor_speed_rad_per_s;
  const dynamics::CoupledRotorCase cc{rotor,
                                      prepared.blade_rotor,
                                      prepared.model,
                                      prepared.basis,
                                      *c.environment,
                                      c.operation,
                                      quasi_steady,
                                      unsteady,
                                      c.atmosphere.density_kg_per_m3,
                                      c.atmosphere.gravity_m_per_s2};
  Result r;
  dynamics::MotionState s;
  try {
    s = start_state(rotor, c, options, cc, r.start);
  } catch (const StartFailure& e) {
    r.ok = false;
    r.failure = e.what();
    return r;
  }
  dynamics::CoupledRotorSystem system(cc);
  system.set_swashplate(controller);
  const bool gimbal = system.gimballed();
  const int blades = system.blades();
  r.blades.resize(static_cast<std::size_t>(blades));
  r.hub.emplace();
  // The restraint is the coupled system's one event.
  const bool controlled = controller != nullptr, restraint = system.event_count() > 0;
  r.history.columns = history_columns(blades, gimbal, controlled, restraint);
  const double dt_out = 1.0 / c.history_rate_hz;
  Observation previous;
  auto observe = [&](const dynamics::MotionState& st) {
    const operation::RotorSpeedSample rs = c.operation.profile.at(st.t, omega0);
    const double pct = 100.0 * rs.fraction;
    Observation now;
    now.t = st.t;
    now.hub = system.hub_sample(st);
    for (int k = 0; k < blades; ++k) {
      now.blades.push_back(system.blade_sample(k, st));
      const double psi =
          c.operation.initial_azimuth_rad + rs.azimuth_rad + 2.0 * units::kPi * k / blades;
      r.blades[static_cast<std::size_t>(k)].observe(
          now.blades.back(), {st.t, pct, std::fmod(psi * units::kRadToDeg, 360.0)});
    }
    const double azimuth =
        std::fmod((c.operation.initial_azimuth_rad + rs.azimuth_rad) * units::kRadToDeg, 360.0);
    r.hub->observe(now.hub, {st.t, pct, azimuth});
    if (controller) {
      controller->update(system, st, now.hub);
      now.swashplate = controller->position(st.t);
    }
    const double next = dt_out * static_cast<double>(r.history.rows.size());
    if (next <= st.t + 1e-9) {
      now.torque = system.aero_torque_at(st);
      // Rows at the exact output instants, interpolated between step ends.
      const std::vector<double> end = history_row(now, c, omega0, gimbal, controlled, restraint);
      const std::vector<double> start =
          previous.blades.empty() ? end
                                  : history_row(previous, c, omega0, gimbal, controlled, restraint);
      while (dt_out * static_cast<double>(r.history.rows.size()) <= st.t + 1e-9) {
        const double t_out = dt_out * static_cast<double>(r.history.rows.size());
        const double span = st.t - previous.t;
        const double w = span > 0.0 ? std::clamp((t_out - previous.t) / span, 0.0, 1.0) : 1.0;
        std::vector<double> a = start;
        for (std::size_t i = 3; i < a.size(); ++i) a[i] += w * (end[i] - a[i]);
        a[3 + 8 * blades] = now.torque;  // The step end's, as the blade solver's history.
        // The clearance interpolates as the tilt does: its sign is the contact
        // at the row's tilt.
        if (restraint) a.back() = a.back() < 0.0 ? 1.0 : 0.0;
        const operation::RotorSpeedSample ro = c.operation.profile.at(t_out, omega0);
        a[0] = t_out;
        a[1] = 100.0 * ro.fraction;
        a[2] =
            std::fmod((c.operation.initial_azimuth_rad + ro.azimuth_rad) * units::kRadToDeg, 360.0);
        r.rotor_aero_torque_N_m.observe(a[3 + 8 * blades], {t_out, a[1], a[2]});
        r.history.rows.push_back(std::move(a));
      }
    }
    previous = std::move(now);
  };
  const dynamics::DriverOutcome out = dynamics::integrate(
      system, s, c.operation.duration_s,
      [&](double t) { return c.operation.profile.at(t, omega0).omega_rad_per_s; }, options.driver,
      [&, next_report = 0.0](const dynamics::MotionState& st) mutable {
        observe(st);
        if (options.progress && st.t >= next_report) {  // every 1 % of the run
          options.progress("transient", st.t / c.operation.duration_s);
          next_report = st.t + 0.01 * c.operation.duration_s;
        }
      },
      options.cancel);
  r.ok = out.ok;
  r.failure = out.failure;
  r.failure_time_s = out.failure_time_s;
  r.statistics.steps = out.stats.steps;
  r.statistics.rejected_steps = out.stats.rejected_steps;
  r.statistics.newton_iterations = out.stats.newton_iterations;
  r.statistics.events = out.stats.events;
  r.hub->restraint_impacts() = system.restraint_impacts();
  if (controller) r.control = controller->metrics_json(c.operation.duration_s);
  const Extreme& tilt = r.hub->tilt().max();
  if (r.ok && !tilt.empty() && tilt.value > kMaxHubAngleDeg) {
    // The blade model is linear in its hinge angle (as the blade solver's).
    r.ok = false;
    r.failure = std::string(gimbal ? "gimbal tilt " : "teeter angle ") +
                std::to_string(tilt.value) + " deg at t = " + std::to_string(tilt.time_s) +
                " s is beyond the +-30 deg range of the small-angle model (does the hub need a "
                "restraint?)";
    r.failure_time_s = tilt.time_s;
  }
  return r;
}

}  // namespace bladesail::analysis
