#include "analysis/extreme_value.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace bladesail::analysis {

namespace {

constexpr double kEulerGamma = 0.57721566490153286061;

/// (1 − k y)^(1/k) → exp(−y) as k → 0: the reduced variate's transform.
double reduced(double k, double y) {
  if (std::abs(k) < 1e-12) return std::exp(-y);
  const double base = 1.0 - k * y;
  if (base <= 0.0) return k > 0.0 ? 0.0 : std::numeric_limits<double>::infinity();
  return std::exp(std::log(base) / k);
}

}  // namespace

double ExtremeValueFit::cdf(double x) const {
  return std::exp(-reduced(shape, (x - location) / scale));
}

double ExtremeValueFit::exceedance(double x) const {
  return -std::expm1(-reduced(shape, (x - location) / scale));
}

double ExtremeValueFit::quantile(double p) const {
  if (!(p > 0.0) || !(p < 1.0)) throw std::invalid_argument("extreme value quantile: 0 < p < 1");
  const double y = -std::log(-std::log(p));  // the Gumbel reduced variate
  if (std::abs(shape) < 1e-12) return location + scale * y;
  return location + scale * (1.0 - std::exp(-shape * y)) / shape;
}

LMoments sample_l_moments(std::vector<double> x) {
  std::sort(x.begin(), x.end());
  const double n = static_cast<double>(x.size());
  double b0 = 0.0, b1 = 0.0, b2 = 0.0;
  for (std::size_t j = 0; j < x.size(); ++j) {
    const double i = static_cast<double>(j);  // rank − 1
    b0 += x[j];
    b1 += x[j] * i / (n - 1.0);
    b2 += x[j] * i * (i - 1.0) / ((n - 1.0) * (n - 2.0));
  }
  b0 /= n;
  b1 /= n;
  b2 = x.size() > 2 ? b2 / n : 0.0;
  return {b0, 2.0 * b1 - b0, 6.0 * b2 - 6.0 * b1 + b0};
}

ExtremeValueFit fit_gumbel(std::vector<double> sample) {
  if (sample.size() < 2) throw std::invalid_argument("Gumbel fit: needs at least 2 values");
  const LMoments m = sample_l_moments(std::move(sample));
  if (!(m.l2 > 0.0)) throw std::invalid_argument("Gumbel fit: the values are all equal");
  ExtremeValueFit f;
  f.scale = m.l2 / std::log(2.0);
  f.location = m.l1 - kEulerGamma * f.scale;
  return f;
}

ExtremeValueFit fit_gev(std::vector<double> sample) {
  if (sample.size() < 3) throw std::invalid_argument("GEV fit: needs at least 3 values");
  const LMoments m = sample_l_moments(std::move(sample));
  if (!(m.l2 > 0.0)) throw std::invalid_argument("GEV fit: the values are all equal");
  const double t3 = m.l3 / m.l2;
  const double c = 2.0 / (3.0 + t3) - std::log(2.0) / std::log(3.0);
  const double k = 7.8590 * c + 2.9554 * c * c;
  ExtremeValueFit f;
  f.shape = k;
  if (std::abs(k) < 1e-9) {
    f.scale = m.l2 / std::log(2.0);
    f.location = m.l1 - kEulerGamma * f.scale;
    return f;
  }
  const double g = std::tgamma(1.0 + k);
  f.scale = m.l2 * k / ((1.0 - std::pow(2.0, -k)) * g);
  f.location = m.l1 + f.scale * (g - 1.0) / k;
  return f;
}

}  // namespace bladesail::analysis
