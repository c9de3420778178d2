// The tail of the peak downward tip deflection over an ensemble (the
// probabilistic SHOL, issue #17): the probability of exceeding a level the
// ensemble did not reach comes from an extreme-value distribution fitted
// to the members' peaks. Each member's peak is the largest of many nearly
// independent blade passages, so its distribution is near a generalized
// extreme value (GEV) distribution (Fisher–Tippett–Gnedenko).
//
// Convention (Hosking, Wallis & Wood 1985, Technometrics 27(3)): location
// ξ, scale α > 0, shape k, with
//   F(x) = exp(−(1 − k (x − ξ)/α)^(1/k)),   k ≠ 0,
//   F(x) = exp(−exp(−(x − ξ)/α)),          k = 0 (Gumbel);
// k < 0 is a heavy (Fréchet) tail, k > 0 a bounded (Weibull) one, with the
// upper end ξ + α/k. Fits by probability-weighted moments (L-moments),
// robust for the small ensembles a SHOL affords (HWW 1985 show them better
// than maximum likelihood below n ≈ 100).
#pragma once

#include <vector>

namespace bladesail::analysis {

struct ExtremeValueFit {
  double location = 0.0;  ///< ξ (the Gumbel μ).
  double scale = 1.0;     ///< α (the Gumbel β).
  double shape = 0.0;     ///< k; 0 for the Gumbel fit.

  /// F(x) of the fitted distribution.
  double cdf(double x) const;
  /// P(X > x) = 1 − F(x), computed without cancellation for small tails.
  double exceedance(double x) const;
  /// The x with F(x) = p, 0 < p < 1.
  double quantile(double p) const;
};

/// The Gumbel fit by L-moments: α = λ₂ / ln 2, ξ = λ₁ − γ α. Needs at least
/// two values not all equal (std::invalid_argument otherwise).
ExtremeValueFit fit_gumbel(std::vector<double> sample);

/// The GEV fit by L-moments with Hosking, Wallis & Wood's approximation of
/// the shape from the L-skewness τ₃ (error below 9e-4 for −0.5 < k < 0.5).
/// Needs at least three values not all equal.
ExtremeValueFit fit_gev(std::vector<double> sample);

/// The sample's first three L-moments λ₁, λ₂, λ₃ from its unbiased
/// probability-weighted moments b₀, b₁, b₂ (sorted internally).
struct LMoments {
  double l1 = 0.0, l2 = 0.0, l3 = 0.0;
};
LMoments sample_l_moments(std::vector<double> sample);

}  // namespace bladesail::analysis
