// Leishman–Beddoes sections in the transient: the stationary solution of the
// quasi-steady model is kept exactly (the unsteady model's static round
// trip), and the coupled response converges at second order in the step
// (the order of the section-state integration, docs/theory/transient.md).
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "transient_fixtures.hpp"

namespace bladesail {
namespace {

/// One H-46 blade at constant rotor speed in the example's case, stops removed.
analysis::LoadedCase h46_constant(double fraction, double revolutions, analysis::AeroModel aero) {
  analysis::LoadedCase lc =
      analysis::load_case(testing::kRoot / "studies/examples/h46_engage_linear.json");
  lc.rotor.hub.blades = 1;
  lc.rotor.hub.stops = {};
  const double omega = fraction * lc.rotor.hub.rotor_speed_rad_per_s;
  const analysis::Case example = lc.c;
  lc.c = testing::vacuum_case(lc.rotor, fraction, revolutions * 2.0 * units::kPi / omega, 9.81);
  lc.c.aero = aero;
  lc.c.airfoil = example.airfoil;
  lc.c.atmosphere = example.atmosphere;
  lc.c.operation.controls = example.operation.controls;
  lc.c.initial.kind = analysis::InitialCondition::Kind::kStatic;
  lc.c.history_rate_hz = 1e-3;
  lc.solver.modes = 8;
  lc.solver.driver.max_time_step_s = 1.0;
  return lc;
}

TEST(UnsteadyTransient, SteadyFlowReproducesTheQuasiSteadyResponse) {
  // Still air, gravity along the shaft, constant speed: every section sees a
  // steady flow, the states sit at their equilibrium and the loads are the
  // table's, so the response equals the quasi-steady one to rounding. In full
  // space the static equilibrium it starts from is exact; a modal space starts
  // from its projection, which rings slightly (unsteady flow, rightly a
  // different response), so the check is made in full space.
  double tip[2];
  for (int i = 0; i < 2; ++i) {
    analysis::LoadedCase lc = h46_constant(
        0.5, 2.0,
        i == 0 ? analysis::AeroModel::kQuasiSteady : analysis::AeroModel::kLeishmanBeddoes);
    lc.solver.space = analysis::SolutionSpace::kFull;
    const analysis::Result r = analysis::simulate(lc.rotor, lc.c, lc.solver);
    ASSERT_TRUE(r.ok) << r.failure;
    tip[i] = r.blades[0].tip_flap().max().value;
  }
  std::printf("tip flap: quasi-steady %.12f, Leishman-Beddoes %.12f %%R\n", tip[0], tip[1]);
  EXPECT_GT(tip[0], 0.5);  // The blade cones up under lift: the test is not vacuous.
  EXPECT_NEAR(tip[1], tip[0], 1e-9 * std::abs(tip[0]));
}

/// Lowest tip deflection over one revolution at 60 %NR in the example's linear
/// airwake (20 kt): attached, unsteady flow, no stops.
double tip_in_wind(dynamics::Scheme scheme, double step_deg) {
  analysis::LoadedCase lc = h46_constant(0.6, 1.0, analysis::AeroModel::kLeishmanBeddoes);
  const analysis::LoadedCase example =
      analysis::load_case(testing::kRoot / "studies/examples/h46_engage_linear.json");
  lc.c.environment = example.c.environment;
  lc.solver.space = analysis::SolutionSpace::kModal;
  lc.solver.driver.scheme = scheme;
  lc.solver.driver.azimuth_step_rad = units::deg(step_deg);
  const analysis::Result r = analysis::simulate(lc.rotor, lc.c, lc.solver);
  EXPECT_TRUE(r.ok) << r.failure;
  return r.blades[0].tip_flap().min().value;
}

TEST(UnsteadyTransient, ConvergesAtSecondOrderInTheStep) {
  // The section states take Heun sub-steps of λh ≤ 1; where the sub-step
  // count changes with h so does the error constant, so the steps here all
  // need one sub-step (λ ≈ 560 /s at the tip, h ≤ 1 ms). RK4 for the structure
  // is fourth order: the sections' second order shows.
  for (const auto scheme : {dynamics::Scheme::kRk4, dynamics::Scheme::kNewmark}) {
    const double a = tip_in_wind(scheme, 1.0), b = tip_in_wind(scheme, 0.5),
                 c = tip_in_wind(scheme, 0.25);
    const double observed = std::log2(std::abs(a - b) / std::abs(b - c));
    std::printf("order %.2f: %.9f %.9f %.9f\n", observed, a, b, c);
    EXPECT_NEAR(observed, 2.0, 0.35);
  }
}

}  // namespace
}  // namespace bladesail
