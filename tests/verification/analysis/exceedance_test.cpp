// The statistics of the probabilistic SHOL (issue #17), against references
// independent of the code under test:
//   * the regularized incomplete beta function against its closed forms and
//     against binomial tail sums (I_p(k, n−k+1) = P(X ≥ k));
//   * the Clopper–Pearson bounds against their defining tail equations, and
//     the Wilson bounds against the score test they invert;
//   * coverage: the exact coverage (the binomial probability of the k whose
//     interval holds p) is at least nominal for Clopper–Pearson (a theorem)
//     and near it for Wilson (Brown, Cai & DasGupta 2001), and a synthetic
//     evaluator of known exceedance probability repeated many times covers
//     p as often as that exact figure says, within binomial scatter;
//   * the L-moments of a small sample by hand, and GEV and Gumbel fits that
//     recover known parameters from samples drawn by inverse transform.
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "analysis/exceedance.hpp"
#include "analysis/extreme_value.hpp"

namespace bladesail::analysis {
namespace {

/// P(X = j) for X ~ Binomial(n, p), by logarithms.
double binomial_pmf(long n, long j, double p) {
  const double nd = static_cast<double>(n), jd = static_cast<double>(j);
  return std::exp(std::lgamma(nd + 1.0) - std::lgamma(jd + 1.0) - std::lgamma(nd - jd + 1.0) +
                  jd * std::log(p) + (nd - jd) * std::log1p(-p));
}

double upper_tail(long n, long k, double p) {  // P(X ≥ k)
  double s = 0.0;
  for (long j = k; j <= n; ++j) s += binomial_pmf(n, j, p);
  return s;
}

double lower_tail(long n, long k, double p) {  // P(X ≤ k)
  double s = 0.0;
  for (long j = 0; j <= k; ++j) s += binomial_pmf(n, j, p);
  return s;
}

TEST(IncompleteBeta, ClosedFormsAndBinomialTails) {
  for (double x : {0.0, 0.01, 0.3, 0.5, 0.77, 1.0}) {
    EXPECT_NEAR(regularized_incomplete_beta(x, 1.0, 1.0), x, 1e-15);
    EXPECT_NEAR(regularized_incomplete_beta(x, 3.5, 1.0), std::pow(x, 3.5), 1e-14);
    EXPECT_NEAR(regularized_incomplete_beta(x, 1.0, 2.5), 1.0 - std::pow(1.0 - x, 2.5), 1e-14);
  }
  for (long n : {5L, 40L, 400L}) {
    for (long k : {1L, n / 5, n / 2, n - 1}) {
      for (double p : {0.01, 0.05, 0.3, 0.6}) {
        const double direct = upper_tail(n, k, p);
        EXPECT_NEAR(regularized_incomplete_beta(p, k, n - k + 1.0), direct,
                    1e-12 * std::max(1.0, direct))
            << n << " " << k << " " << p;
      }
    }
  }
}

TEST(NormalQuantile, KnownValues) {
  EXPECT_NEAR(normal_quantile(0.5), 0.0, 1e-15);
  EXPECT_NEAR(normal_quantile(0.975), 1.959963984540054, 1e-13);
  EXPECT_NEAR(normal_quantile(0.8413447460685429), 1.0, 1e-13);  // Φ(1)
  EXPECT_NEAR(normal_quantile(1e-10), -6.361340902404056, 1e-11);
}

TEST(ClopperPearson, BoundsSolveTheirTailEquations) {
  const double alpha = 0.05;
  for (long n : {10L, 100L, 1000L}) {
    const ProportionInterval none =
        proportion_interval(0, n, 0.95, IntervalMethod::kClopperPearson);
    EXPECT_EQ(none.lower, 0.0);
    EXPECT_NEAR(none.upper, 1.0 - std::pow(alpha / 2.0, 1.0 / n), 1e-13);
    const ProportionInterval all = proportion_interval(n, n, 0.95, IntervalMethod::kClopperPearson);
    EXPECT_NEAR(all.lower, std::pow(alpha / 2.0, 1.0 / n), 1e-13);
    EXPECT_EQ(all.upper, 1.0);
    for (long k : {1L, n / 10, n / 2, n - 1}) {
      const ProportionInterval r = proportion_interval(k, n, 0.95, IntervalMethod::kClopperPearson);
      EXPECT_NEAR(upper_tail(n, k, r.lower), alpha / 2.0, 1e-10) << n << " " << k;
      EXPECT_NEAR(lower_tail(n, k, r.upper), alpha / 2.0, 1e-10) << n << " " << k;
      EXPECT_DOUBLE_EQ(r.estimate, static_cast<double>(k) / n);
    }
  }
}

TEST(Wilson, BoundsAreWhereTheScoreTestRejects) {
  const double z = 1.959963984540054;
  for (long n : {10L, 100L, 1000L}) {
    for (long k : {1L, n / 10, n / 2, n - 1}) {
      const ProportionInterval r = proportion_interval(k, n, 0.95, IntervalMethod::kWilson);
      for (double p : {r.lower, r.upper}) {
        const double score = std::abs(k - n * p) / std::sqrt(n * p * (1.0 - p));
        EXPECT_NEAR(score, z, 1e-9) << n << " " << k;
      }
      EXPECT_LT(r.lower, r.estimate);
      EXPECT_GT(r.upper, r.estimate);
    }
  }
}

/// The probability, over k ~ Binomial(n, p), that the interval of k holds p.
double exact_coverage(long n, double p, IntervalMethod method) {
  double c = 0.0;
  for (long k = 0; k <= n; ++k) {
    const ProportionInterval r = proportion_interval(k, n, 0.95, method);
    if (r.lower <= p && p <= r.upper) c += binomial_pmf(n, k, p);
  }
  return c;
}

TEST(Coverage, ExactCoverageOfBothIntervals) {
  for (long n : {50L, 200L, 1000L}) {
    for (double p : {0.01, 0.05, 0.1, 0.3}) {
      EXPECT_GE(exact_coverage(n, p, IntervalMethod::kClopperPearson), 0.95) << n << " " << p;
      // Brown, Cai & DasGupta (2001, Stat. Sci. 16, figs. 4-5): where the
      // normal approximation holds (n p (1 − p) ≥ 5) Wilson's coverage
      // oscillates within about 0.03 of the nominal level.
      if (n * p * (1.0 - p) >= 5.0) {
        EXPECT_NEAR(exact_coverage(n, p, IntervalMethod::kWilson), 0.95, 0.03) << n << " " << p;
      }
    }
  }
}

TEST(Coverage, WilsonUndercoversNearZeroWhichIsWhyClopperPearsonIsTheDefault) {
  // n = 50, p = 0.01: the Wilson interval of k = 2 starts at 0.0110 (by
  // hand: centre 3.92/53.84, half-width 1.96/53.84·√2.88), so only k = 0, 1
  // cover p: P = 0.99⁵⁰ + 50·0.01·0.99⁴⁹ = 0.9106.
  const double by_hand = std::pow(0.99, 50) + 50 * 0.01 * std::pow(0.99, 49);
  EXPECT_NEAR(exact_coverage(50, 0.01, IntervalMethod::kWilson), by_hand, 1e-12);
  EXPECT_LT(by_hand, 0.95);
  EXPECT_GE(exact_coverage(50, 0.01, IntervalMethod::kClopperPearson), 0.95);
}

TEST(Coverage, RepeatedSyntheticEnsemblesCoverAsOftenAsTheExactCoverageSays) {
  // A synthetic evaluator: each member exceeds the criterion with p = 0.04.
  const double p = 0.04;
  const long members = 200, repetitions = 4000;
  std::mt19937_64 rng(20261224);
  std::bernoulli_distribution exceeds(p);
  for (IntervalMethod method : {IntervalMethod::kWilson, IntervalMethod::kClopperPearson}) {
    long covered = 0;
    for (long r = 0; r < repetitions; ++r) {
      long k = 0;
      for (long m = 0; m < members; ++m) k += exceeds(rng) ? 1 : 0;
      const ProportionInterval ci = proportion_interval(k, members, 0.95, method);
      covered += ci.lower <= p && p <= ci.upper ? 1 : 0;
    }
    const double expected = exact_coverage(members, p, method);
    const double sigma = std::sqrt(expected * (1.0 - expected) / repetitions);
    EXPECT_NEAR(static_cast<double>(covered) / repetitions, expected, 4.0 * sigma);
  }
}

TEST(Decide, WholeIntervalOnOneSideOfTheLevel) {
  EXPECT_EQ(decide({0.0, 0.0, 0.008}, 0.01), LevelDecision::kBelow);
  EXPECT_EQ(decide({0.05, 0.02, 0.09}, 0.01), LevelDecision::kAbove);
  EXPECT_EQ(decide({0.01, 0.002, 0.04}, 0.01), LevelDecision::kUndecided);
}

TEST(LMoments, SmallSampleByHand) {
  // 1, 2, 3, 4: λ₁ the mean 2.5; λ₂ half the mean absolute difference of
  // the six pairs (10/6 / 2); λ₃ zero for a symmetric sample.
  const LMoments m = sample_l_moments({4.0, 1.0, 3.0, 2.0});
  EXPECT_NEAR(m.l1, 2.5, 1e-15);
  EXPECT_NEAR(m.l2, 10.0 / 12.0, 1e-15);
  EXPECT_NEAR(m.l3, 0.0, 1e-14);
}

/// n values of the GEV(ξ, α, k) by inverse transform (the test's own formula).
std::vector<double> gev_sample(double xi, double a, double k, int n, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> x(static_cast<std::size_t>(n));
  for (double& v : x) {
    const double w = -std::log(u(rng));
    v = k == 0.0 ? xi - a * std::log(w) : xi + a * (1.0 - std::pow(w, k)) / k;
  }
  return x;
}

/// Mean and standard error of the mean.
std::pair<double, double> mean_and_error(const std::vector<double>& v) {
  double m = 0.0, s = 0.0;
  for (double x : v) m += x;
  m /= static_cast<double>(v.size());
  for (double x : v) s += (x - m) * (x - m);
  return {m, std::sqrt(s / (v.size() - 1.0) / v.size())};
}

TEST(ExtremeValue, GevFitRecoversKnownParametersAndTail) {
  // ξ = 10 %R, α = 1.5, k = −0.1 (a heavy tail); the level exceeded with
  // probability 1 % by the true distribution, from its quantile formula.
  const double xi = 10.0, a = 1.5, k = -0.1;
  const double level = xi + a * (1.0 - std::pow(-std::log(0.99), k)) / k;
  std::mt19937_64 rng(17);
  std::vector<double> shapes, scales, locations, tails;
  for (int rep = 0; rep < 60; ++rep) {
    const ExtremeValueFit f = fit_gev(gev_sample(xi, a, k, 1000, rng));
    shapes.push_back(f.shape);
    scales.push_back(f.scale);
    locations.push_back(f.location);
    tails.push_back(f.exceedance(level));
  }
  // Unbiased to within 4 standard errors of the 60 fits, plus Hosking's
  // approximation error of the shape (9e-4).
  const auto [ks, kse] = mean_and_error(shapes);
  EXPECT_NEAR(ks, k, 4.0 * kse + 9e-4);
  const auto [as, ase] = mean_and_error(scales);
  EXPECT_NEAR(as, a, 4.0 * ase + 0.01 * a);
  const auto [ls, lse] = mean_and_error(locations);
  EXPECT_NEAR(ls, xi, 4.0 * lse + 0.005);
  const auto [ps, pse] = mean_and_error(tails);
  EXPECT_NEAR(ps, 0.01, 4.0 * pse + 5e-4);
}

TEST(ExtremeValue, GumbelFitRecoversKnownParameters) {
  const double mu = 8.0, beta = 2.0;
  std::mt19937_64 rng(3);
  std::vector<double> locations, scales;
  for (int rep = 0; rep < 60; ++rep) {
    const ExtremeValueFit f = fit_gumbel(gev_sample(mu, beta, 0.0, 1000, rng));
    EXPECT_EQ(f.shape, 0.0);
    locations.push_back(f.location);
    scales.push_back(f.scale);
  }
  const auto [ls, lse] = mean_and_error(locations);
  EXPECT_NEAR(ls, mu, 4.0 * lse);
  const auto [ss, sse] = mean_and_error(scales);
  EXPECT_NEAR(ss, beta, 4.0 * sse);
}

TEST(ExtremeValue, CdfQuantileAndExceedanceAgree) {
  const ExtremeValueFit f{10.0, 1.5, -0.1};
  for (double p : {0.01, 0.5, 0.99, 0.999999}) {
    const double x = f.quantile(p);
    EXPECT_NEAR(f.cdf(x), p, 1e-12);
    EXPECT_NEAR(f.exceedance(x), 1.0 - p, 1e-12 * std::max(1.0, 1.0 - p) + 1e-15);
  }
  // A bounded tail (k > 0) has zero exceedance beyond its end ξ + α/k.
  const ExtremeValueFit bounded{10.0, 1.5, 0.2};
  EXPECT_EQ(bounded.exceedance(10.0 + 1.5 / 0.2 + 1e-9), 0.0);
}

TEST(ExtremeValue, RefusesDegenerateSamples) {
  EXPECT_THROW(fit_gev({1.0, 2.0}), std::invalid_argument);
  EXPECT_THROW(fit_gev({3.0, 3.0, 3.0}), std::invalid_argument);
  EXPECT_THROW(fit_gumbel({3.0}), std::invalid_argument);
}

}  // namespace
}  // namespace bladesail::analysis
