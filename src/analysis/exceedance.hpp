// The probability that a criterion is exceeded, estimated from an ensemble
// of independent transients (the probabilistic SHOL, issue #17): k of n
// members exceeded it. Two confidence intervals for the binomial proportion:
//   * Clopper–Pearson ("exact") interval: coverage at least the nominal
//     level for every p; the default, because a SHOL decides at small
//     probabilities (1 %), where few exceedances are seen;
//   * Wilson (score) interval: narrower, near its nominal coverage where
//     n p (1 − p) ≥ 5, but below it near p = 0 for small n (at n = 50,
//     p = 0.01 it covers 91 % of the time, not 95 %).
// Conventions: `confidence` is two-sided (0.95: each tail 2.5 %); a level
// is "decided" when the whole interval lies on one side of it.
#pragma once

namespace bladesail::analysis {

struct ProportionInterval {
  double estimate = 0.0;  ///< k / n.
  double lower = 0.0, upper = 1.0;
};

enum class IntervalMethod { kWilson, kClopperPearson };

/// The interval of k exceedances in n members (0 ≤ k ≤ n, n ≥ 1, confidence
/// in (0, 1)); std::invalid_argument otherwise.
ProportionInterval proportion_interval(long k, long n, double confidence, IntervalMethod method);

/// Where the interval lies against `level`: below it (safe at that level),
/// above it (unsafe), or straddling it (more members are needed).
enum class LevelDecision { kBelow, kAbove, kUndecided };
LevelDecision decide(const ProportionInterval& interval, double level);

/// The standard normal quantile Φ⁻¹(p), 0 < p < 1 (bisection on erfc to
/// the last bit: used for the z of an interval, not in a hot loop).
double normal_quantile(double p);

/// The regularized incomplete beta function I_x(a, b), a, b > 0, 0 ≤ x ≤ 1
/// (continued fraction by the modified Lentz method; relative accuracy
/// about 1e-14). I_p(k, n − k + 1) = P(X ≥ k) for X ~ Binomial(n, p).
double regularized_incomplete_beta(double x, double a, double b);

/// The x with I_x(a, b) = q, 0 ≤ q ≤ 1 (bisection on [0, 1]).
double incomplete_beta_quantile(double q, double a, double b);

}  // namespace bladesail::analysis
