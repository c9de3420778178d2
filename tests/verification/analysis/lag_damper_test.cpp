// The elastomeric (Kelvin–Voigt) lag damper in the transient: a stiff uniform
// articulated blade (m = 1 kg/m, L = 1 m, e = 0: a rigid rod of inertia
// I = mL³/3 about the lag hinge; EI = 1e6 N·m² makes it rigid to 1e-5) released from a lead angle
// at Ω = 0 in vacuum without gravity swings on the damper alone, so its lag angle follows the
// single-dof oscillator I ζ̈ + c ζ̇ + c₃ ζ̇³ + k ζ + k₃ ζ³ = 0.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "transient_fixtures.hpp"

namespace bladesail {
namespace {

constexpr double kInertia = 1.0 / 3.0;  // kg·m²
constexpr double kLead0Deg = 5.0;

/// History of the lag hinge angle (deg) of the released blade.
std::vector<std::pair<double, double>> swing(const rotor::ElastomericDamper& d,
                                             analysis::SolutionSpace space, double duration_s) {
  rotor::Rotor r = testing::uniform_blade(true);
  testing::set_stiffness(r, 1e6, 1e6);
  r.hub.elastomeric_lag_damper = d;
  analysis::Case c = testing::vacuum_case(r, 0.0, duration_s, 0.0);
  c.initial.kind = analysis::InitialCondition::Kind::kGiven;
  c.initial.lag_hinge_rad = units::deg(kLead0Deg);
  analysis::SolverOptions o;
  o.space = space;
  o.driver.max_time_step_s = 1e-3;
  const analysis::Result res = analysis::simulate(r, c, o);
  EXPECT_TRUE(res.ok) << res.failure;
  std::vector<std::pair<double, double>> out;
  const auto& cols = res.history.columns;
  const auto col = static_cast<std::size_t>(std::find(cols.begin(), cols.end(), "lag_hinge_deg_1") -
                                            cols.begin());
  for (const auto& row : res.history.rows) out.emplace_back(row[0], row[col]);
  return out;
}

TEST(LagDamper, LinearKelvinVoigtGivesTheDampedOscillator) {
  // ζ = ζ0 e^{−σt} (cos ω_d t + (σ/ω_d) sin ω_d t), σ = c/(2I), ω_d² = k/I − σ².
  const rotor::ElastomericDamper d{30.0, 0.0, 0.2, 0.0};
  const double sigma = d.damping_N_m_s_per_rad / (2.0 * kInertia);
  const double wd = std::sqrt(d.stiffness_N_m_per_rad / kInertia - sigma * sigma);
  for (const auto space : {analysis::SolutionSpace::kFull, analysis::SolutionSpace::kModal}) {
    double worst = 0.0;
    for (const auto& [t, zeta] : swing(d, space, 2.0)) {
      const double exact =
          kLead0Deg * std::exp(-sigma * t) * (std::cos(wd * t) + sigma / wd * std::sin(wd * t));
      worst = std::max(worst, std::abs(zeta - exact));
    }
    std::printf("largest deviation from the damped oscillator: %.2e deg\n", worst);
    // Newmark's period error (ωh)²/12 ≈ 8e-6 and the blade's residual lag
    // flexibility (EI = 1e6 N·m²; at 1e4 it lowers the frequency by 3.5e-4,
    // which this test sees) over three periods: 2e-4 of the amplitude.
    EXPECT_LT(worst, 2e-4 * kLead0Deg);
  }
}

/// Exact period of I ζ̈ + k ζ + k₃ ζ³ = 0 at amplitude A: with ζ = A sin φ,
/// T = 4 ∫₀^{π/2} A dφ / √((2/I)(½kA² + ¼k₃A⁴(1 + sin²φ))) (a smooth integrand).
double duffing_period(double k, double k3, double amplitude) {
  const int n = 2000;
  double sum = 0.0;
  for (int i = 0; i < n;
       ++i) {  // Midpoint rule: spectrally accurate on a smooth periodic-like integrand.
    const double phi = (i + 0.5) * (0.5 * units::kPi / n);
    const double s2 = std::sin(phi) * std::sin(phi);
    const double a = amplitude;
    sum +=
        a / std::sqrt(2.0 / kInertia * (0.5 * k * a * a + 0.25 * k3 * a * a * a * a * (1.0 + s2)));
  }
  return 4.0 * sum * (0.5 * units::kPi / n);
}

TEST(LagDamper, CubicSpringSwingsAtTheDuffingPeriod) {
  // Hardening strong enough to shorten the period by a third at 5°.
  const rotor::ElastomericDamper d{30.0, 3000.0, 0.0, 0.0};
  const double a = units::deg(kLead0Deg);
  const double expected =
      duffing_period(d.stiffness_N_m_per_rad, d.cubic_stiffness_N_m_per_rad3, a);
  const double linear = 2.0 * units::kPi * std::sqrt(kInertia / d.stiffness_N_m_per_rad);
  for (const auto space : {analysis::SolutionSpace::kFull, analysis::SolutionSpace::kModal}) {
    // Downward zero crossings, linearly interpolated between history rows.
    std::vector<double> crossings;
    const auto h = swing(d, space, 2.0);
    for (std::size_t i = 1; i < h.size(); ++i) {
      if (h[i - 1].second > 0.0 && h[i].second <= 0.0) {
        const double f = h[i - 1].second / (h[i - 1].second - h[i].second);
        crossings.push_back(h[i - 1].first + f * (h[i].first - h[i - 1].first));
      }
    }
    ASSERT_GE(crossings.size(), 3u);
    const double period = (crossings.back() - crossings.front()) / (crossings.size() - 1);
    std::printf("period %.6f s, Duffing %.6f s (linear spring alone %.6f s)\n", period, expected,
                linear);
    EXPECT_LT(expected, 0.85 * linear);  // The cubic term matters.
    EXPECT_NEAR(period / expected, 1.0, 1e-4);
  }
}

}  // namespace
}  // namespace bladesail
