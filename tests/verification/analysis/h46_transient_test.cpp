// The H-46 engagement example: determinism across thread counts, agreement of
// the full FE space with the modal space with mode swapping, and the
// convergence order of both schemes on a smooth constant-speed problem.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "transient_fixtures.hpp"

namespace bladesail {
namespace {

analysis::LoadedCase h46_example(double duration_s) {
  analysis::LoadedCase lc =
      analysis::load_case(testing::kRoot / "studies/examples/h46_engage_linear.json");
  lc.c.operation.duration_s = duration_s;
  return lc;
}

TEST(H46Transient, SameCaseGivesIdenticalMetricsAtOneAndTwoThreads) {
  analysis::LoadedCase lc = h46_example(6.0);
  lc.solver.threads = 1;
  nlohmann::json one = analysis::simulate(lc.rotor, lc.c, lc.solver).metrics_json();
  lc.solver.threads = 2;
  nlohmann::json two = analysis::simulate(lc.rotor, lc.c, lc.solver).metrics_json();
  one["solver"].erase("wall_time_s");
  two["solver"].erase("wall_time_s");
  EXPECT_EQ(one.dump(), two.dump());
}

TEST(H46Transient, DefaultModalSpaceAgreesWithTheFullSpaceAndImpactsMeanTheSame) {
  // The whole engagement, all three blades, at the default step. The default
  // modal space (hinged modes, the stops as the rotor file's springs) is the
  // full space's physics truncated to 16 modes: its peaks are within 1.5 % of
  // the full space's (measured 0.9 % down, 0.2 % up; the mode truncation is
  // what is left, 0.65 % at 30 modes, docs/validation/transient.md). Mode
  // swapping clamps the blade rigidly at the stop angle and so drops the stop
  // spring's compliance: it is compared on the impacts only.
  analysis::LoadedCase lc =
      h46_example(analysis::load_case(testing::kRoot / "studies/examples/h46_engage_linear.json")
                      .c.operation.duration_s);
  const analysis::SolutionSpace space = lc.solver.space;
  ASSERT_EQ(space, analysis::SolutionSpace::kModal);  // The default.
  const analysis::Result modal = analysis::simulate(lc.rotor, lc.c, lc.solver);
  lc.solver.space = analysis::SolutionSpace::kFull;
  const analysis::Result full = analysis::simulate(lc.rotor, lc.c, lc.solver);
  lc.solver.space = analysis::SolutionSpace::kModalSwapping;
  const analysis::Result swapped = analysis::simulate(lc.rotor, lc.c, lc.solver);
  ASSERT_TRUE(full.ok && modal.ok && swapped.ok);
  std::printf("max down tip: full %.3f %%R, modal (%d modes) %.3f %%R, swapping %.3f %%R\n",
              full.max_down_tip_pct_R(), lc.solver.modes, modal.max_down_tip_pct_R(),
              swapped.max_down_tip_pct_R());
  EXPECT_NEAR(modal.max_down_tip_pct_R() / full.max_down_tip_pct_R(), 1.0, 0.015);
  EXPECT_NEAR(modal.max_up_tip_pct_R() / full.max_up_tip_pct_R(), 1.0, 0.015);
  // Impacts (an arrival after a 0.1° flight at ≥ 2.9°/s) count the same in
  // every space: within 2 per blade and stop (the spaces' bounce differs —
  // spring against plastic clamp — which adds or removes a late low bounce),
  // and the largest droop and lag approach speeds over the blades within
  // 15 % (the restitution differs; measured 3 % droop, 0 % lag).
  auto worst = [](const analysis::Result& r, auto member) {
    double v = 0.0;
    for (const auto& b : r.blades) v = std::max(v, (b.impacts().*member).max_rate_deg_per_s);
    return v;
  };
  using I = dynamics::StopImpacts;
  for (const analysis::Result* other : {&modal, &swapped}) {
    for (std::size_t b = 0; b < full.blades.size(); ++b) {
      const I& f = full.blades[b].impacts();
      const I& o = other->blades[b].impacts();
      EXPECT_GE(f.droop.count, 5) << "blade " << b + 1;  // Not vacuous.
      EXPECT_NEAR(o.droop.count, f.droop.count, 2) << "blade " << b + 1;
      EXPECT_NEAR(o.flap.count, f.flap.count, 2) << "blade " << b + 1;
      EXPECT_NEAR(o.lag.count, f.lag.count, 4) << "blade " << b + 1;
    }
    EXPECT_NEAR(worst(*other, &I::droop) / worst(full, &I::droop), 1.0, 0.15);
    EXPECT_NEAR(worst(*other, &I::lag) / worst(full, &I::lag), 1.0, 0.15);
  }
}

TEST(H46Transient, EveryBundledRotorRunsTheEngagementAsBaselined) {
  // The first 8 s of the example (the sailing peaks come at 4-6 s) with each
  // bundled rotor in place of the H-46, default solver. A regression baseline
  // (recorded 16 Dec 2026 after issue #11's changes; re-recorded 17 Dec 2026
  // for the default aerodynamic quadrature, 10 Gauss points instead of 20
  // midpoint strips: the peaks moved by at most 0.08 %, toward the 80-point
  // answer where that was checked, docs/theory/transient.md): the
  // tolerance, 0.5 %, is far above what a compiler or library change does to
  // these deterministic runs (≈ 1e-6, more only if it moves a stop contact)
  // and half the default's stated accuracy (1 % against the refined
  // reference), so it flags every change of physics or defaults that matters;
  // such a change must be reviewed and the baseline re-recorded with its
  // reason. (The h46_spoiler rotor equals the H-46 here: the case deploys no
  // spoiler.)
  struct Baseline {
    const char* rotor;
    double max_down_pct_R, max_up_pct_R;
  };
  for (const Baseline& b :
       {Baseline{"h46", 11.6559, 12.5619}, Baseline{"baseline", 13.5474, 12.5458},
        Baseline{"h46_flap_damper", 8.4942, 12.2546}, Baseline{"h46_spoiler", 11.6561, 12.5621}}) {
    analysis::LoadedCase lc = h46_example(8.0);
    lc.rotor = rotor::load_rotor(testing::kRoot / "data/rotors" / (std::string(b.rotor) + ".json"));
    lc.c.airfoil =
        std::make_shared<const aero::Airfoil>(aero::load_airfoil(lc.rotor.blade.airfoil));
    const analysis::Result r = analysis::simulate(lc.rotor, lc.c, lc.solver);
    std::printf("%s: %s (%.4f, %.4f)\n", b.rotor, r.one_line().c_str(), r.max_down_tip_pct_R(),
                r.max_up_tip_pct_R());
    ASSERT_TRUE(r.ok) << b.rotor << ": " << r.failure;
    EXPECT_NEAR(r.max_down_tip_pct_R() / b.max_down_pct_R, 1.0, 0.005) << b.rotor;
    EXPECT_NEAR(r.max_up_tip_pct_R() / b.max_up_pct_R, 1.0, 0.005) << b.rotor;
  }
}

TEST(H46Transient, StaticStartHoldsOnFineMeshes) {
  // The blade at rest on its droop stop: the static start must converge on a
  // fine mesh too (rounding keeps Newton's correction above 1e-10 relative
  // there) and agree with a coarser one; a start that fails fails the run.
  double tip[2];
  const int elements[2] = {40, 96};
  for (int i = 0; i < 2; ++i) {
    analysis::LoadedCase lc = h46_example(0.01);
    lc.rotor.hub.blades = 1;
    lc.rotor.blade.elements = elements[i];
    lc.solver.space = analysis::SolutionSpace::kFull;
    const analysis::Result r = analysis::simulate(lc.rotor, lc.c, lc.solver);
    ASSERT_TRUE(r.ok) << r.failure;
    tip[i] = r.blades[0].tip_flap().min().value;
  }
  std::printf("tip at rest: %.6f %%R (40 elements), %.6f %%R (96)\n", tip[0], tip[1]);
  EXPECT_LT(tip[0], -1.0);  // Drooping on the stop, not undeformed.
  EXPECT_NEAR(tip[1], tip[0], 5e-3 * std::abs(tip[0]));
}

/// Lowest tip deflection over 2 revolutions of the H-46 blade at constant
/// 20 %NR in vacuum with the shaft tilted 10° (gravity then forces the blade
/// once per revolution), from static equilibrium, stops removed: smooth forces.
double tip_after(analysis::SolutionSpace space, dynamics::Scheme scheme, double step_deg) {
  analysis::LoadedCase lc = h46_example(1.0);
  testing::make_smooth_problem(lc);
  lc.solver.space = space;
  lc.solver.modes = 8;
  lc.solver.driver.scheme = scheme;
  lc.solver.driver.azimuth_step_rad = units::deg(step_deg);
  lc.solver.driver.max_time_step_s = 1.0;
  const analysis::Result r = analysis::simulate(lc.rotor, lc.c, lc.solver);
  EXPECT_TRUE(r.ok) << r.failure;
  return r.blades[0].tip_flap().min().value;  // The tip's lowest point over the run.
}

void expect_order(analysis::SolutionSpace space, dynamics::Scheme scheme, double order,
                  double coarse_deg) {
  const double a = tip_after(space, scheme, coarse_deg);
  const double b = tip_after(space, scheme, coarse_deg / 2.0);
  const double c = tip_after(space, scheme, coarse_deg / 4.0);
  const double observed = std::log2(std::abs(a - b) / std::abs(b - c));
  std::printf("order %.2f (expected %.0f): %.9f %.9f %.9f\n", observed, order, a, b, c);
  // At least the scheme's order (RK4's error constant makes it look higher
  // on this smooth problem); the implicit scheme is exactly second order.
  EXPECT_GT(observed, order - 0.35);
  if (scheme == dynamics::Scheme::kNewmark) {
    EXPECT_LT(observed, order + 0.35);
  }
}

TEST(H46Transient, ErrorControlledStepsConvergeAtTheRateTheirOrderGives) {
  // Newmark's local error is O(h³), so holding it to a tolerance ε gives
  // steps h ∝ ε^(1/3) and a global error ∝ h² ∝ ε^(2/3): a hundredfold
  // tighter tolerance takes about 100^(1/3) = 4.6 times the steps and cuts
  // the error about 100^(2/3) = 21.5 times. Reference: fixed 0.25° steps.
  const double reference =
      tip_after(analysis::SolutionSpace::kModal, dynamics::Scheme::kNewmark, 0.25);
  auto run = [&](double tolerance, long& steps) {
    analysis::LoadedCase lc = h46_example(1.0);
    testing::make_smooth_problem(lc);
    lc.solver.driver.azimuth_step_rad = units::deg(30.0);  // The schema's largest.
    lc.solver.driver.max_time_step_s = 1.0;
    lc.solver.driver.step_error_tolerance = tolerance;
    const analysis::Result r = analysis::simulate(lc.rotor, lc.c, lc.solver);
    EXPECT_TRUE(r.ok) << r.failure;
    steps = r.statistics.steps;
    return std::abs(r.blades[0].tip_flap().min().value - reference);
  };
  long coarse_steps = 0, fine_steps = 0;
  const double coarse = run(1e-4, coarse_steps), fine = run(1e-6, fine_steps);
  std::printf("error %.3e %%R in %ld steps, %.3e %%R in %ld steps\n", coarse, coarse_steps, fine,
              fine_steps);
  const double step_ratio = static_cast<double>(fine_steps) / static_cast<double>(coarse_steps);
  EXPECT_GT(step_ratio, 3.0);
  EXPECT_LT(step_ratio, 7.0);
  EXPECT_GT(coarse / fine, 10.0);
}

TEST(H46Transient, ConvergesAtTheSchemesOrder) {
  expect_order(analysis::SolutionSpace::kModal, dynamics::Scheme::kNewmark, 2.0, 4.0);
  expect_order(analysis::SolutionSpace::kFull, dynamics::Scheme::kNewmark, 2.0, 4.0);
  // RK4 in the default modal set runs at its stability limit here (the
  // static-correction shapes of the hinge moments are stiff), so its steps do
  // not halve with Δψ and its order cannot be observed on this problem (it is
  // on the linear oscillator, tests/unit/dynamics). Instead: it converges to
  // the same answer as Newmark, whose Richardson extrapolation from 1° and
  // 0.5° is accurate to O(h⁴); measured 8e-8 relative, asserted 1e-5.
  const double b = tip_after(analysis::SolutionSpace::kModal, dynamics::Scheme::kNewmark, 1.0);
  const double c = tip_after(analysis::SolutionSpace::kModal, dynamics::Scheme::kNewmark, 0.5);
  const double extrapolated = c + (c - b) / 3.0;
  const double rk4 = tip_after(analysis::SolutionSpace::kModal, dynamics::Scheme::kRk4, 2.0);
  std::printf("RK4 %.9f, Newmark extrapolated %.9f\n", rk4, extrapolated);
  EXPECT_NEAR(rk4 / extrapolated, 1.0, 1e-5);
}

}  // namespace
}  // namespace bladesail
