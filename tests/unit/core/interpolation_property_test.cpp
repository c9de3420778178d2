// Properties of LinearTable (core/interpolation) over generated tables:
// exact at the knots, reproduces linear data, stays between the two knot
// values of its segment (so within the data's range, and monotone for
// monotone data), holds the end values outside, and its slope is the secant.
#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "core/interpolation.hpp"
#include "support/property.hpp"

namespace bladesail {
namespace {

using testing::for_all_cases;
using testing::Rng;
using testing::uniform;
using testing::uniform_int;

/// Strictly increasing knots with uneven spacing (widths over four decades).
std::vector<double> knots(Rng& rng, int n) {
  std::vector<double> x{uniform(rng, -100.0, 100.0)};
  for (int i = 1; i < n; ++i) x.push_back(x.back() + std::pow(10.0, uniform(rng, -2.0, 2.0)));
  return x;
}

std::vector<double> values(Rng& rng, int n) {
  std::vector<double> y;
  for (int i = 0; i < n; ++i) y.push_back(uniform(rng, -50.0, 50.0));
  return y;
}

/// A point inside [x0, xn], often exactly on a knot or just beside one.
double probe(Rng& rng, const std::vector<double>& x) {
  const int i = uniform_int(rng, 0, static_cast<int>(x.size()) - 1);
  switch (uniform_int(rng, 0, 2)) {
    case 0:
      return x[i];
    case 1:
      return std::nextafter(x[i], i + 1 < static_cast<int>(x.size()) ? x[i + 1] : x[i] - 1.0);
    default:
      return uniform(rng, x.front(), x.back());
  }
}

TEST(LinearTableProperty, ExactAtEveryKnot) {
  for_all_cases([](Rng& rng) {
    const int n = uniform_int(rng, 1, 30);
    const std::vector<double> x = knots(rng, n), y = values(rng, n);
    const LinearTable t(x, y);
    for (int i = 0; i < n; ++i) EXPECT_EQ(t(x[i]), y[i]) << "knot " << i;
  });
}

TEST(LinearTableProperty, ReproducesLinearData) {
  for_all_cases([](Rng& rng) {
    const int n = uniform_int(rng, 2, 30);
    const double a = uniform(rng, -10.0, 10.0), b = uniform(rng, -100.0, 100.0);
    const std::vector<double> x = knots(rng, n);
    std::vector<double> y;
    for (double xi : x) y.push_back(a * xi + b);
    const LinearTable t(x, y);
    // Rounding of a·x + b and of the interpolation: a few ulps of the magnitudes involved.
    const double scale =
        std::abs(a) * std::max(std::abs(x.front()), std::abs(x.back())) + std::abs(b);
    for (int k = 0; k < 20; ++k) {
      const double p = probe(rng, x);
      EXPECT_NEAR(t(p), a * p + b, 1e-12 * scale) << "x = " << p;
      EXPECT_NEAR(t.slope(p), a, 1e-9 * (std::abs(a) + 1.0)) << "x = " << p;
    }
  });
}

TEST(LinearTableProperty, StaysBetweenTheKnotValuesOfItsSegment) {
  for_all_cases([](Rng& rng) {
    const int n = uniform_int(rng, 2, 30);
    const std::vector<double> x = knots(rng, n), y = values(rng, n);
    const LinearTable t(x, y);
    const auto [lo, hi] = std::minmax_element(y.begin(), y.end());
    for (int k = 0; k < 20; ++k) {
      const double p = probe(rng, x);
      const std::size_t i =
          std::min<std::size_t>(std::upper_bound(x.begin(), x.end(), p) - x.begin(), n - 1);
      const std::size_t j = i == 0 ? 0 : i - 1;
      const double v = t(p);
      EXPECT_GE(v, std::min(y[j], y[i])) << "x = " << p;
      EXPECT_LE(v, std::max(y[j], y[i])) << "x = " << p;
      EXPECT_GE(v, *lo);
      EXPECT_LE(v, *hi);
    }
  });
}

TEST(LinearTableProperty, MonotoneDataGiveAMonotoneFunction) {
  for_all_cases([](Rng& rng) {
    const int n = uniform_int(rng, 2, 30);
    const std::vector<double> x = knots(rng, n);
    std::vector<double> y = values(rng, n);
    std::sort(y.begin(), y.end());
    if (testing::coin(rng)) std::reverse(y.begin(), y.end());
    const double sign = y.back() >= y.front() ? 1.0 : -1.0;
    const LinearTable t(x, y);
    std::vector<double> p;
    for (int k = 0; k < 50; ++k) p.push_back(probe(rng, x));
    std::sort(p.begin(), p.end());
    for (std::size_t k = 1; k < p.size(); ++k) {
      EXPECT_GE(sign * (t(p[k]) - t(p[k - 1])), 0.0) << p[k - 1] << " .. " << p[k];
    }
  });
}

TEST(LinearTableProperty, HoldsTheEndValuesOutside) {
  for_all_cases([](Rng& rng) {
    const int n = uniform_int(rng, 1, 30);
    const std::vector<double> x = knots(rng, n), y = values(rng, n);
    const LinearTable t(x, y);
    const double d = std::pow(10.0, uniform(rng, -3.0, 3.0));
    EXPECT_EQ(t(x.front() - d), y.front());
    EXPECT_EQ(t(x.back() + d), y.back());
    EXPECT_EQ(t.slope(x.front() - d), 0.0);
    EXPECT_EQ(t.slope(x.back() + d), 0.0);
  });
}

}  // namespace
}  // namespace bladesail

namespace bladesail {
namespace {

// Found by LinearTableProperty.StaysBetweenTheKnotValuesOfItsSegment (20000
// cases): one ulp below the knot 3.78 the rounded y0 + t (y1 − y0) gave
// 4.880000000000003, above the knot value 4.88 and the table's maximum.
TEST(LinearTable, NeverPassesAKnotValueUnderRounding) {
  const LinearTable t({-2.97, 3.78}, {-32.699, 4.88});
  const double x = std::nextafter(3.78, 0.0);
  EXPECT_LE(t(x), 4.88);
  EXPECT_LE(t(x), t(3.78));  // monotone data, monotone function
  EXPECT_EQ(t(3.78), 4.88);
}

}  // namespace
}  // namespace bladesail
