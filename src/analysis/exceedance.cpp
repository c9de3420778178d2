#include "analysis/exceedance.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace bladesail::analysis {

namespace {

/// The continued fraction of I_x(a, b) (converges fast for x < (a+1)/(a+b+2)).
double beta_fraction(double x, double a, double b) {
  constexpr double kTiny = 1e-300, kEps = 1e-15;
  double c = 1.0, d = 1.0 - (a + b) * x / (a + 1.0);
  if (std::abs(d) < kTiny) d = kTiny;
  d = 1.0 / d;
  double h = d;
  for (int m = 1; m <= 10000; ++m) {
    const double m2 = 2.0 * m;
    // Even step, then odd step of the fraction's coefficients.
    double num = m * (b - m) * x / ((a + m2 - 1.0) * (a + m2));
    for (int pass = 0; pass < 2; ++pass) {
      d = 1.0 + num * d;
      c = 1.0 + num / c;
      if (std::abs(d) < kTiny) d = kTiny;
      if (std::abs(c) < kTiny) c = kTiny;
      d = 1.0 / d;
      const double delta = d * c;
      h *= delta;
      if (pass == 1 && std::abs(delta - 1.0) < kEps) return h;
      num = -(a + m) * (a + b + m) * x / ((a + m2) * (a + m2 + 1.0));
    }
  }
  return h;  // not reached for the arguments the intervals use
}

}  // namespace

double regularized_incomplete_beta(double x, double a, double b) {
  if (!(a > 0.0) || !(b > 0.0) || !(x >= 0.0) || !(x <= 1.0)) {
    throw std::invalid_argument("incomplete beta: needs a, b > 0 and 0 <= x <= 1");
  }
  if (x == 0.0 || x == 1.0) return x;
  const double log_front =
      std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x);
  const double front = std::exp(log_front);
  // The symmetry I_x(a, b) = 1 − I_{1−x}(b, a) keeps the fraction in its fast range.
  if (x < (a + 1.0) / (a + b + 2.0)) return front * beta_fraction(x, a, b) / a;
  return 1.0 - front * beta_fraction(1.0 - x, b, a) / b;
}

double incomplete_beta_quantile(double q, double a, double b) {
  if (!(q >= 0.0) || !(q <= 1.0)) throw std::invalid_argument("incomplete beta quantile: q");
  double lo = 0.0, hi = 1.0;  // I_x is increasing in x
  for (int i = 0; i < 200 && hi - lo > 4.0 * std::numeric_limits<double>::epsilon() * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (regularized_incomplete_beta(mid, a, b) < q ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double normal_quantile(double p) {
  if (!(p > 0.0) || !(p < 1.0)) throw std::invalid_argument("normal quantile: needs 0 < p < 1");
  // Φ(z) = erfc(−z/√2)/2 is increasing; bisect on a range holding every double p.
  double lo = -40.0, hi = 40.0;
  for (int i = 0; i < 200 && hi - lo > 1e-15 * std::max(1.0, std::abs(hi)); ++i) {
    const double mid = 0.5 * (lo + hi);
    (0.5 * std::erfc(-mid / std::sqrt(2.0)) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

ProportionInterval proportion_interval(long k, long n, double confidence, IntervalMethod method) {
  if (n < 1 || k < 0 || k > n || !(confidence > 0.0) || !(confidence < 1.0)) {
    throw std::invalid_argument(
        "proportion interval: needs 0 <= k <= n, n >= 1, 0 < confidence < 1 (k = " +
        std::to_string(k) + ", n = " + std::to_string(n) + ")");
  }
  const double kd = static_cast<double>(k), nd = static_cast<double>(n);
  const double alpha = 1.0 - confidence;
  ProportionInterval r;
  r.estimate = kd / nd;
  if (method == IntervalMethod::kWilson) {
    const double z = normal_quantile(1.0 - 0.5 * alpha), z2 = z * z;
    const double centre = (kd + 0.5 * z2) / (nd + z2);
    const double half = z / (nd + z2) * std::sqrt(kd * (nd - kd) / nd + 0.25 * z2);
    r.lower = k == 0 ? 0.0 : std::max(0.0, centre - half);
    r.upper = k == n ? 1.0 : std::min(1.0, centre + half);
  } else {
    // P(X ≥ k | p_L) = α/2 and P(X ≤ k | p_U) = α/2, through the beta quantiles.
    r.lower = k == 0 ? 0.0 : incomplete_beta_quantile(0.5 * alpha, kd, nd - kd + 1.0);
    r.upper = k == n ? 1.0 : incomplete_beta_quantile(1.0 - 0.5 * alpha, kd + 1.0, nd - kd);
  }
  return r;
}

LevelDecision decide(const ProportionInterval& interval, double level) {
  if (interval.upper < level) return LevelDecision::kBelow;
  if (interval.lower > level) return LevelDecision::kAbove;
  return LevelDecision::kUndecided;
}

}  // namespace bladesail::analysis
