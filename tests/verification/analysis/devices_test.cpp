// Verification of the passive control devices through simulate(): the flap
// damper against the damped-oscillator closed form, the spoiler band and the
// collective schedule against their neutral settings (docs/validation/shol.md).
#include <cmath>

#include <gtest/gtest.h>

#include "transient_fixtures.hpp"

namespace bladesail {
namespace {

using testing::uniform_blade;
using testing::vacuum_case;

/// The metrics document without the wall time (which differs run to run).
std::string metrics_without_timing(const analysis::Result& r) {
  nlohmann::json j = r.metrics_json();
  j["solver"].erase("wall_time_s");
  return j.dump();
}

std::size_t column(const analysis::History& h, const std::string& name) {
  for (std::size_t i = 0; i < h.columns.size(); ++i) {
    if (h.columns[i] == name) return i;
  }
  ADD_FAILURE() << "no column " << name;
  return 0;
}

/// Free decay of a flap damper: a stiff uniform articulated blade (m = 1 kg/m,
/// R = 1 m, e = 0: I = m R³/3 = 1/3 kg m²) at Ω = 0 in vacuum without gravity,
/// on a flap spring k = 100 N m/rad (ω_n = √(3k) = 17.3 rad/s), released at
/// rest from β0 = 5°, with the rotor's damper c_rotor (active below 30 %NR)
/// and, if given, a flap damper schedule holding `fraction`. Returns the
/// damping ratio measured from the logarithmic decrement of the hinge angle
/// peaks, δ = ln(β_0/β_n)/n = 2πζ/√(1 − ζ²).
double measured_damping_ratio(double c_rotor, std::optional<double> fraction) {
  rotor::Rotor r = uniform_blade(true);
  testing::set_stiffness(r, 1e6, 1e6);
  r.hub.flap_spring_N_m_per_rad = 100.0;
  r.hub.flap_damper = rotor::FlapDamper{c_rotor, 0.3};
  analysis::Case c = vacuum_case(r, 0.0, 1.6, 0.0);
  c.initial.kind = analysis::InitialCondition::Kind::kGiven;
  c.initial.flap_hinge_rad = units::deg(5.0);
  c.history_rate_hz = 2000.0;
  if (fraction) c.operation.controls.flap_damper_fraction = operation::Schedule(*fraction);
  analysis::SolverOptions o;
  o.driver.max_time_step_s = 5e-4;
  const analysis::Result res = analysis::simulate(r, c, o);
  EXPECT_TRUE(res.ok) << res.failure;
  const analysis::History& h = res.history;
  const std::size_t ib = column(h, "flap_hinge_deg_1");
  std::vector<double> peaks{h.rows.front()[ib]};  // released at rest: t = 0 is a peak
  for (std::size_t k = 1; k + 1 < h.rows.size(); ++k) {
    const double b = h.rows[k][ib];
    if (b > h.rows[k - 1][ib] && b >= h.rows[k + 1][ib] && b > 0.0) peaks.push_back(b);
  }
  EXPECT_GE(peaks.size(), 4u);
  const double n = static_cast<double>(peaks.size() - 1);
  const double delta = std::log(peaks.front() / peaks.back()) / n;
  return delta / std::sqrt(4.0 * units::kPi * units::kPi + delta * delta);
}

/// ζ = c / (2√(k I)) of the rigid blade on its flap spring.
double damping_ratio(double c) { return c / (2.0 * std::sqrt(100.0 / 3.0)); }

TEST(Devices, FlapDamperFreeDecayMatchesTheDampedOscillator) {
  // The damper dissipates c∫β̇² dt; for the linear oscillator that is the
  // logarithmic decrement of ζ = c/(2√(kI)). Error budget: peaks sampled at
  // 2 kHz (amplitude error (ω Δt/2)²/2 ≈ 2e-5), Newmark average acceleration
  // (no numerical damping), elastic blade (first elastic mode ≈ 15000 rad/s,
  // O((ω/ω_e)²) ≈ 1e-6): ζ to 1 % is a safe bound.
  const double c = 2.0 * 0.05 * std::sqrt(100.0 / 3.0);  // ζ = 0.05
  EXPECT_NEAR(measured_damping_ratio(c, std::nullopt), damping_ratio(c), 0.01 * damping_ratio(c));
  // Undamped: no decay (energy conserved by the integrator).
  EXPECT_NEAR(measured_damping_ratio(0.0, std::nullopt), 0.0, 1e-4);
}

TEST(Devices, FlapDamperScheduleScalesTheDamper) {
  // A flap damper fraction of 0.5 halves the coefficient, 0 switches it off.
  const double c = 2.0 * 0.1 * std::sqrt(100.0 / 3.0);  // ζ = 0.1 at full strength
  EXPECT_NEAR(measured_damping_ratio(c, 0.5), damping_ratio(0.5 * c),
              0.01 * damping_ratio(0.5 * c));
  EXPECT_NEAR(measured_damping_ratio(c, 0.0), 0.0, 1e-4);
}

TEST(Devices, FlapDamperIsInactiveAboveItsBand) {
  // The damper acts below 30 %NR only; a given rotor speed above that band is
  // equivalent to no damper at all: bitwise equal metrics.
  rotor::Rotor with = uniform_blade(true);
  testing::set_stiffness(with, 1e4, 1e4);
  with.hub.flap_spring_N_m_per_rad = 100.0;
  rotor::Rotor without = with;
  with.hub.flap_damper = rotor::FlapDamper{5.0, 0.3};
  analysis::Case c = vacuum_case(with, 0.5, 0.5, 0.0);
  c.initial.kind = analysis::InitialCondition::Kind::kGiven;
  c.initial.flap_hinge_rad = units::deg(5.0);
  const analysis::SolverOptions o;
  EXPECT_EQ(metrics_without_timing(analysis::simulate(with, c, o)),
            metrics_without_timing(analysis::simulate(without, c, o)));
}

/// The uniform blade (stiffened to EI = 100 N m²) in still air without
/// gravity, quasi-steady aerodynamics, 2 s at 50 %NR from rest at 8°
/// collective: the rotation alone loads (and flaps up) the blade.
rotor::Rotor aero_blade() {
  // The uniform blade with stops, so that its hinges stay within the
  // small-angle model at low rotor speed (a free lag hinge on the axis has no
  // restoring moment at any speed).
  rotor::Rotor r = uniform_blade(true);
  testing::set_stiffness(r, 100.0, 100.0);
  auto stop = [](double deg) {
    rotor::Stop s;
    s.angle_rad = units::deg(deg);
    s.stiffness_N_m_per_rad = 100.0;
    return s;
  };
  r.hub.stops.droop = stop(-5.0);
  r.hub.stops.flap = stop(15.0);
  r.hub.stops.lag = stop(-10.0);
  r.hub.stops.lead = stop(10.0);
  return r;
}

analysis::Case aero_case(const rotor::Rotor& r) {
  analysis::Case c = vacuum_case(r, 0.5, 2.0, 0.0);
  c.aero = analysis::AeroModel::kQuasiSteady;
  c.airfoil = std::make_shared<const aero::Airfoil>(aero::load_airfoil(r.blade.airfoil));
  c.operation.controls.collective_rad = operation::Schedule(units::deg(8.0));
  c.initial.kind = analysis::InitialCondition::Kind::kGiven;
  c.history_rate_hz = 200.0;
  return c;
}

analysis::SolverOptions coarse() {
  analysis::SolverOptions o;
  o.driver.azimuth_step_rad = units::deg(5.0);
  return o;
}

TEST(Devices, SpoilerBandAtFractionZeroChangesNothing) {
  // Same case with and without a spoiler band on the outer 15 %R at
  // deployment fraction 0. Unscheduled and scheduled to 0 on the banded
  // rotor: bitwise the same metrics. Against the plain rotor the only
  // difference is the quadrature, whose panels the band's start splits:
  // within its error (10 points: 2e-4 on the H-46 peaks; asserted 1e-3).
  const rotor::Rotor plain = aero_blade();
  rotor::Rotor banded = plain;
  banded.blade.spoiler = rotor::SpoilerBand{0.85 * plain.hub.radius_m, plain.hub.radius_m};
  const analysis::Case c = aero_case(plain);
  const analysis::Result base = analysis::simulate(plain, c, coarse());
  const analysis::Result unscheduled = analysis::simulate(banded, c, coarse());
  ASSERT_TRUE(base.ok && unscheduled.ok);
  const double scale = 1e-3 * base.max_up_tip_pct_R();
  EXPECT_NEAR(unscheduled.blades[0].tip_flap().max().value, base.blades[0].tip_flap().max().value,
              scale);
  EXPECT_NEAR(unscheduled.blades[0].tip_flap().min().value, base.blades[0].tip_flap().min().value,
              scale);
  analysis::Case zero = c;
  zero.operation.controls.spoiler_fraction =
      operation::Schedule(operation::Schedule::Against::kRotorSpeedPct, {0.0, 100.0}, {0.0, 0.0});
  EXPECT_EQ(metrics_without_timing(analysis::simulate(banded, zero, coarse())),
            metrics_without_timing(unscheduled));
}

TEST(Devices, DeployedSpoilerRaisesTheReportedRotorTorque) {
  // Fully deployed, the spoiler's drag rise on the outer 15 %R raises the
  // aerodynamic torque against rotation (reported in the metrics), and its
  // lift loss reduces the upward flapping at 8° collective.
  const rotor::Rotor plain = aero_blade();
  rotor::Rotor banded = plain;
  banded.blade.spoiler = rotor::SpoilerBand{0.85 * plain.hub.radius_m, plain.hub.radius_m};
  const analysis::Case c = aero_case(plain);
  analysis::Case deployed = c;
  deployed.operation.controls.spoiler_fraction = operation::Schedule(1.0);
  const analysis::Result base = analysis::simulate(plain, c, coarse());
  const analysis::Result spoiled = analysis::simulate(banded, deployed, coarse());
  ASSERT_TRUE(base.ok && spoiled.ok);
  const double q0 = base.rotor_aero_torque_N_m.max().value;
  const double q1 = spoiled.rotor_aero_torque_N_m.max().value;
  EXPECT_GT(q0, 0.0);
  EXPECT_GT(q1, q0 * 1.02) << "torque " << q0 << " -> " << q1 << " N m";
  EXPECT_LT(spoiled.max_up_tip_pct_R(), base.max_up_tip_pct_R());
  EXPECT_TRUE(spoiled.metrics_json()["rotor_aero_torque_N_m"]["max"].is_object());
}

TEST(Devices, SpoilerBandEndsAreQuadratureEdges) {
  // A study moves the band's ends continuously, so the quadrature must see
  // the band's length wherever its ends are: they are panel edges, so the
  // spoiled span is exactly the band's length (each point lies wholly
  // inside or outside the band), at 10 and 20 points, and the rotor torque
  // changes when the start moves by a fraction of a panel (a midpoint rule
  // over fixed strips held it constant).
  const rotor::Rotor plain = aero_blade();
  const analysis::Case c = aero_case(plain);
  const double r0 = std::max(plain.blade.root_cutout_m, plain.hub.blade_root_m());
  const double strip = (plain.hub.radius_m - r0) / 20.0;
  const double start = r0 + 13.1 * strip;
  for (const int points : {10, 20}) {
    for (const double shift : {0.0, 0.25, 0.5, 0.8}) {
      rotor::Rotor banded = plain;
      banded.blade.spoiler =
          rotor::SpoilerBand{start + shift * strip, plain.hub.radius_m - 0.3 * strip};
      const structure::BladeModel model(banded);
      const dynamics::BladeCase bc = testing::blade_case(banded, model, c);
      const dynamics::BladeLoads loads(bc, dynamics::strip_stations(banded, points));
      EXPECT_NEAR(loads.spoiled_span_m(),
                  banded.blade.spoiler->r_end_m - banded.blade.spoiler->r_start_m, 1e-12);
    }
  }
  analysis::Case deployed = c;
  deployed.operation.controls.spoiler_fraction = operation::Schedule(1.0);
  std::vector<double> torque;
  for (const double shift : {0.0, 0.25}) {
    rotor::Rotor banded = plain;
    banded.blade.spoiler = rotor::SpoilerBand{start + shift * strip, plain.hub.radius_m};
    const analysis::Result r = analysis::simulate(banded, deployed, coarse());
    ASSERT_TRUE(r.ok) << r.failure;
    torque.push_back(r.rotor_aero_torque_N_m.max().value);
  }
  EXPECT_GT(std::abs(torque[1] - torque[0]), 1e-6 * std::abs(torque[0]))
      << "torque " << torque[0] << " and " << torque[1] << " N m";
}

TEST(Devices, CollectiveScheduleEqualToAConstantReproducesTheConstantRun) {
  // A linear 0 → 60 %NR run-up in 2 s; the collective as a constant and as a
  // schedule against rotor speed holding the same value: bitwise equal metrics.
  const rotor::Rotor r = aero_blade();
  analysis::Case c = aero_case(r);
  c.operation.type = operation::OperationType::kEngage;
  c.operation.profile = operation::RotorSpeedProfile(operation::LinearProfile{0.0, 0.6, 2.0});
  analysis::Case scheduled = c;
  const double theta = units::deg(8.0);
  scheduled.operation.controls.collective_rad = operation::Schedule(
      operation::Schedule::Against::kRotorSpeedPct, {0.0, 30.0, 100.0}, {theta, theta, theta});
  const analysis::Result a = analysis::simulate(r, c, coarse());
  ASSERT_TRUE(a.ok) << a.failure;
  EXPECT_EQ(metrics_without_timing(analysis::simulate(r, scheduled, coarse())),
            metrics_without_timing(a));
  // And the schedule is not ignored: 4° instead of 8° changes the response.
  analysis::Case other = c;
  other.operation.controls.collective_rad = operation::Schedule(
      operation::Schedule::Against::kRotorSpeedPct, {0.0, 100.0}, {theta / 2, theta / 2});
  EXPECT_NE(analysis::simulate(r, other, coarse()).max_up_tip_pct_R(), a.max_up_tip_pct_R());
}

TEST(Devices, StopRetractionScheduleReplacesTheRetractionSpeeds) {
  // A stiff blade released from +5° at Ω = 0 in vacuum falls on a droop stop
  // at −2° (k = 1e5 N·m/rad: static penetration m g L²/(2k) ≈ 3e-3°). The
  // rotor's stop never retracts; a stop_retraction_fraction schedule of 1 at
  // every speed retracts it, and one of 0 keeps it.
  rotor::Rotor r = uniform_blade(true);
  testing::set_stiffness(r, 1e4, 1e4);
  rotor::Stop droop;
  droop.angle_rad = units::deg(-2.0);
  droop.stiffness_N_m_per_rad = 1e5;
  r.hub.stops.droop = droop;
  analysis::Case c = vacuum_case(r, 0.0, 0.25, 9.81);
  c.initial.kind = analysis::InitialCondition::Kind::kGiven;
  c.initial.flap_hinge_rad = units::deg(5.0);
  auto lowest_hinge_deg = [&](double fraction, int& impacts) {
    analysis::Case k = c;
    k.operation.controls.stop_retraction_fraction = operation::Schedule(
        operation::Schedule::Against::kRotorSpeedPct, {0.0, 100.0}, {fraction, fraction});
    const analysis::Result res = analysis::simulate(r, k, analysis::SolverOptions{});
    EXPECT_TRUE(res.ok) << res.failure;
    impacts = res.blades[0].impacts().droop.count;
    return res.metrics_json()["blades"][0]["flap_hinge_deg"]["min"]["value"].get<double>();
  };
  int impacts = 0;
  // Kept: the blade bounces on the stop, penetrating it by well under 0.5°.
  EXPECT_GT(lowest_hinge_deg(0.0, impacts), -2.5);
  EXPECT_GE(impacts, 1);
  // Retracted: it falls through (rigid-rod free fall, β̈ = −3g/(2L), reaches
  // −2° after 0.13 s and −21° at the end, 0.25 s; still inside the ±30° model).
  EXPECT_LT(lowest_hinge_deg(1.0, impacts), -20.0);
  EXPECT_EQ(impacts, 0);
}

}  // namespace
}  // namespace bladesail
