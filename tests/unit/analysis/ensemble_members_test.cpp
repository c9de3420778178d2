// The members of a probabilistic SHOL condition (issue #17): splitmix64
// against its reference outputs, member seeds that depend only on (study
// seed, condition, member) and do not collide, azimuths uniform over one
// blade passage (Kolmogorov–Smirnov), anemometer errors with the stated bias
// and scatter, and no error without a spread.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <set>
#include <vector>

#include <gtest/gtest.h>

#include "analysis/ensemble_members.hpp"

namespace bladesail::analysis {
namespace {

TEST(Splitmix64, ReferenceOutputsFromStateZero) {
  // Vigna's reference splitmix64.c seeded with 0.
  std::uint64_t state = 0;
  EXPECT_EQ(splitmix64(state), 0xe220a8397b1dcdafULL);
  EXPECT_EQ(splitmix64(state), 0x6e789e6aa1b965f4ULL);
  EXPECT_EQ(splitmix64(state), 0x06c45d188009454fULL);
}

TEST(EnsembleMembers, SeedsDependOnlyOnTheirKeyAndDoNotCollide) {
  const ConditionKey a{7, 3, 42.5};
  EXPECT_EQ(member_seed(a, 11), member_seed(ConditionKey{7, 3, 42.5}, 11));
  EXPECT_NE(member_seed(a, 11), member_seed(a, 12));
  EXPECT_NE(member_seed(a, 11), member_seed(ConditionKey{8, 3, 42.5}, 11));
  EXPECT_NE(member_seed(a, 11), member_seed(ConditionKey{7, 4, 42.5}, 11));
  EXPECT_NE(member_seed(a, 11), member_seed(ConditionKey{7, 3, 42.501}, 11));
  // 24 directions × 20 speeds × 250 members: 120 000 seeds of 64 bits, where
  // a collision by chance has probability about 4e-10.
  std::set<std::uint64_t> seeds;
  for (int d = 0; d < 24; ++d) {
    for (int s = 0; s < 20; ++s) {
      for (long m = 0; m < 250; ++m) seeds.insert(member_seed({1, d, 2.5 * s}, m));
    }
  }
  EXPECT_EQ(seeds.size(), 24u * 20u * 250u);
}

TEST(EnsembleMembers, AzimuthsAreUniformOverOneBladePassage) {
  const MemberSpread spread{3};
  const long n = 20000;
  std::vector<double> u;
  for (long m = 0; m < n; ++m) {
    const MemberDraw d = draw_member({5, 2, 30.0}, m, spread);
    ASSERT_GE(d.initial_azimuth_deg, 0.0);
    ASSERT_LT(d.initial_azimuth_deg, 120.0);
    ASSERT_GE(d.turbulence_seed, 0);
    u.push_back(d.initial_azimuth_deg / 120.0);
  }
  std::sort(u.begin(), u.end());
  double ks = 0.0;  // sup |F_n − F| of the uniform
  for (long i = 0; i < n; ++i) {
    ks =
        std::max({ks, std::abs((i + 1.0) / n - u[i]), std::abs(u[i] - static_cast<double>(i) / n)});
  }
  // The Kolmogorov distribution's 0.1 % point: 1.95 / √n.
  EXPECT_LT(ks, 1.95 / std::sqrt(static_cast<double>(n)));
}

TEST(EnsembleMembers, AnemometerErrorsHaveTheStatedBiasAndScatter) {
  const MemberSpread spread{4, 1.5, 2.0, -3.0, 5.0};
  const long n = 20000;
  double sum_s = 0.0, sum_s2 = 0.0, sum_d = 0.0, sum_d2 = 0.0;
  for (long m = 0; m < n; ++m) {
    const MemberDraw d = draw_member({9, 0, 40.0}, m, spread);
    sum_s += d.speed_error_kt;
    sum_s2 += d.speed_error_kt * d.speed_error_kt;
    sum_d += d.direction_error_deg;
    sum_d2 += d.direction_error_deg * d.direction_error_deg;
  }
  const double mean_s = sum_s / n, sd_s = std::sqrt(sum_s2 / n - mean_s * mean_s);
  const double mean_d = sum_d / n, sd_d = std::sqrt(sum_d2 / n - mean_d * mean_d);
  // Within 4 standard errors: σ/√n for the mean, σ/√(2n) for the deviation.
  EXPECT_NEAR(mean_s, 1.5, 4.0 * 2.0 / std::sqrt(n));
  EXPECT_NEAR(sd_s, 2.0, 4.0 * 2.0 / std::sqrt(2.0 * n));
  EXPECT_NEAR(mean_d, -3.0, 4.0 * 5.0 / std::sqrt(n));
  EXPECT_NEAR(sd_d, 5.0, 4.0 * 5.0 / std::sqrt(2.0 * n));
}

TEST(EnsembleMembers, NoSpreadMeansNoAnemometerError) {
  for (long m = 0; m < 100; ++m) {
    const MemberDraw d = draw_member({1, 0, 20.0}, m, MemberSpread{2});
    EXPECT_EQ(d.speed_error_kt, 0.0);
    EXPECT_EQ(d.direction_error_deg, 0.0);
    EXPECT_LT(d.initial_azimuth_deg, 180.0);
  }
}

}  // namespace
}  // namespace bladesail::analysis
