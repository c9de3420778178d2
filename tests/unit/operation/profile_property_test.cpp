// Rotor-speed profiles from generated tables (operation/): the checks accept
// exactly the tables with time strictly increasing from 0 and speeds in
// [0, 200] %NR; an accepted table is reproduced at its points, and its
// monotone piecewise cubic (PCHIP) never leaves the range of the two points
// around it — so monotone data give a monotone Ω with Ω̇ of the data's sign.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "operation/operation_loader.hpp"
#include "support/property.hpp"

namespace bladesail::operation {
namespace {

using testing::coin;
using testing::for_all_cases;
using testing::Rng;
using testing::uniform;
using testing::uniform_int;

struct Table {
  std::vector<double> t, pct;
};

/// A valid profile; `monotone`: speeds never decrease (an engagement) or never increase.
Table valid_table(Rng& rng, bool monotone) {
  Table tab;
  const int n = uniform_int(rng, 2, 25);
  double t = 0.0;
  for (int i = 0; i < n; ++i) {
    tab.t.push_back(t);
    t += std::pow(10.0, uniform(rng, -2.0, 1.0));
    // Repeated values (flat stretches) are where an unlimited cubic overshoots.
    const bool repeat = i > 0 && coin(rng, 0.3);
    tab.pct.push_back(repeat ? tab.pct.back() : std::round(uniform(rng, 0.0, 200.0) * 8) / 8);
  }
  if (monotone) {
    std::sort(tab.pct.begin(), tab.pct.end());
    if (coin(rng)) std::reverse(tab.pct.begin(), tab.pct.end());
  }
  return tab;
}

std::string csv(const Table& tab) {
  std::string s = "# generated\ntime_s,rotor_speed_pct\n";
  char line[64];
  for (std::size_t i = 0; i < tab.t.size(); ++i) {
    std::snprintf(line, sizeof line, "%.17g,%.17g\n", tab.t[i], tab.pct[i]);
    s += line;
  }
  return s;
}

TEST(ProfileProperty, AcceptedTablesAreReproducedAndNeverOvershoot) {
  for_all_cases([](Rng& rng) {
    const Table tab = valid_table(rng, false);
    const RotorSpeedProfile p = parse_profile_csv(csv(tab), "p.csv");
    EXPECT_EQ(p.end_s(), tab.t.back());
    for (std::size_t i = 0; i < tab.t.size(); ++i) {
      EXPECT_NEAR(p.fraction(tab.t[i]), tab.pct[i] / 100.0, 1e-15) << "point " << i;
    }
    for (std::size_t i = 0; i + 1 < tab.t.size(); ++i) {
      const double lo = std::min(tab.pct[i], tab.pct[i + 1]) / 100.0;
      const double hi = std::max(tab.pct[i], tab.pct[i + 1]) / 100.0;
      for (int k = 1; k < 16; ++k) {
        const double t = tab.t[i] + (tab.t[i + 1] - tab.t[i]) * k / 16.0;
        EXPECT_GE(p.fraction(t), lo - 1e-14) << "t = " << t << " between points " << i;
        EXPECT_LE(p.fraction(t), hi + 1e-14) << "t = " << t << " between points " << i;
      }
    }
  });
}

TEST(ProfileProperty, MonotoneDataGiveAMonotoneRotorSpeed) {
  for_all_cases([](Rng& rng) {
    const Table tab = valid_table(rng, true);
    const RotorSpeedProfile p = parse_profile_csv(csv(tab), "p.csv");
    const double sign = tab.pct.back() >= tab.pct.front() ? 1.0 : -1.0;
    double previous = p.fraction(0.0);
    const double end = tab.t.back();
    for (int k = 1; k <= 400; ++k) {
      const double t = end * k / 400.0;
      const double f = p.fraction(t);
      EXPECT_GE(sign * (f - previous), -1e-15) << "t = " << t;
      EXPECT_GE(sign * p.fraction_rate(t), -1e-12) << "t = " << t;
      previous = f;
    }
  });
}

TEST(ProfileProperty, ChecksRefuseEveryBrokenTableAndNameTheLine) {
  for_all_cases([](Rng& rng) {
    Table tab = valid_table(rng, false);
    if (tab.t.size() < 3) tab = {{0.0, 1.0, 2.0}, {0.0, 50.0, 100.0}};
    // Break one row: time going back or standing still, a start after 0, or a speed out of range.
    const std::size_t row = static_cast<std::size_t>(uniform_int(rng, 1, tab.t.size() - 1));
    std::string why;
    switch (uniform_int(rng, 0, 3)) {
      case 0:
        tab.t[row] = tab.t[row - 1] - (coin(rng) ? 0.0 : uniform(rng, 0.0, 1.0));
        why = "time_s must increase strictly";
        break;
      case 1:
        tab.t[0] = std::min(tab.t[1] / 2.0, uniform(rng, 1e-6, 1.0));
        why = "time_s must start at 0";
        break;
      case 2:
        tab.pct[row] = coin(rng) ? -uniform(rng, 0.01, 50.0) : 200.0 + uniform(rng, 0.01, 50.0);
        why = "rotor_speed_pct must lie in [0, 200]";
        break;
      default:
        tab.t.resize(1);
        tab.pct.resize(1);
        why = "a profile needs at least 2 rows";
    }
    std::vector<InputIssue> issues;
    const std::string text = csv(tab);
    check_profile_text(text, "p.csv", issues);
    const bool named = std::any_of(issues.begin(), issues.end(), [&](const InputIssue& i) {
      return i.file == "p.csv" && i.message.find(why) != std::string::npos;
    });
    EXPECT_TRUE(named) << "expected \"" << why << "\" for\n" << text;
    EXPECT_THROW((void)parse_profile_csv(text, "p.csv"), InputError);
  });
}

// `bladesail validate` shares one issue list across every file it checks; the
// profile's row checks used to be skipped whenever an earlier file had an issue.
TEST(ProfileChecks, RunWhateverEarlierFilesReported) {
  std::vector<InputIssue> issues{{"case.json", "/wind", "an earlier file's issue"}};
  check_profile_text("time_s,rotor_speed_pct\n0,0\n0,50\n", "p.csv", issues);
  ASSERT_EQ(issues.size(), 2u);
  EXPECT_EQ(issues[1].str(), "p.csv: line 3: time_s must increase strictly");
}

}  // namespace
}  // namespace bladesail::operation
