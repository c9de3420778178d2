// Aggregates over cases (optim/aggregate.hpp) against values worked by hand
// and their defining bounds.
#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "optim/aggregate.hpp"

namespace bladesail::optim {
namespace {

MetricAggregate of(Aggregate a, double rho = 0.0, double alpha = 0.0, bool seeds = false) {
  MetricAggregate m;
  m.metric = "max_down_tip_pct_R";
  m.aggregate = a;
  m.rho = rho;
  m.alpha = alpha;
  m.cvar_over_seeds = seeds;
  return m;
}

const std::vector<CaseValue> kValues{{10.0, 1.0, "a"}, {14.0, 1.0, "a"}, {12.0, 2.0, "b"}};

TEST(Aggregate, MaxAndWeightedMean) {
  EXPECT_DOUBLE_EQ(aggregate(of(Aggregate::kMax), kValues), 14.0);
  EXPECT_DOUBLE_EQ(aggregate(of(Aggregate::kMean), kValues), (10.0 + 14.0 + 2 * 12.0) / 4.0);
}

TEST(Aggregate, KreisselmeierSteinhauserLiesWithinItsBoundsAndTendsToTheMax) {
  // ks = max + ln(Σ w/W e^{ρ(g − max)}) / ρ, by hand for ρ = 1:
  const double by_hand = 14.0 + std::log((std::exp(-4.0) + 1.0 + 2.0 * std::exp(-2.0)) / 4.0);
  EXPECT_NEAR(aggregate(of(Aggregate::kKs, 1.0), kValues), by_hand, 1e-12);
  for (double rho : {0.5, 5.0, 50.0, 500.0}) {
    const double ks = aggregate(of(Aggregate::kKs, rho), kValues);
    EXPECT_LE(ks, 14.0);
    EXPECT_GE(ks, 14.0 - std::log(4.0) / rho);  // W / w_max = 4
  }
  // No overflow far from the origin.
  EXPECT_NEAR(aggregate(of(Aggregate::kKs, 1000.0), {{1e6, 1.0, ""}, {1e6 - 1.0, 1.0, ""}}),
              1e6 - std::log(2.0) / 1000.0, 1e-9);
}

TEST(Aggregate, CvarIsTheMeanOfTheWorstShareOfTheWeight) {
  // Sorted: 14 (w 1), 12 (w 2), 10 (w 1); total 4.
  EXPECT_DOUBLE_EQ(aggregate(of(Aggregate::kCvar, 0.0, 0.0), kValues), 12.0);   // the mean
  EXPECT_DOUBLE_EQ(aggregate(of(Aggregate::kCvar, 0.0, 0.75), kValues), 14.0);  // tail weight 1
  // α = 0.5: tail weight 2 = 14 (w 1) + half of 12's weight → (14 + 12) / 2.
  EXPECT_DOUBLE_EQ(aggregate(of(Aggregate::kCvar, 0.0, 0.5), kValues), 13.0);
  EXPECT_DOUBLE_EQ(aggregate(of(Aggregate::kCvar, 0.0, 0.99), kValues), 14.0);
}

TEST(Aggregate, CvarOverSeedsTakesTheWorstGroup) {
  // Group a: {10, 14} at α = 0.5 → 14; group b: {12} → 12.
  EXPECT_DOUBLE_EQ(aggregate(of(Aggregate::kCvar, 0.0, 0.5, true), kValues), 14.0);
  // α = 0 per group: means 12 and 12.
  EXPECT_DOUBLE_EQ(aggregate(of(Aggregate::kCvar, 0.0, 0.0, true), kValues), 12.0);
}

TEST(Aggregate, RefusesWhatHasNoAggregate) {
  EXPECT_THROW(aggregate(of(Aggregate::kMax), {}), std::invalid_argument);
  EXPECT_THROW(aggregate(of(Aggregate::kEpigraph), kValues), std::invalid_argument);
  EXPECT_THROW(aggregate(of(Aggregate::kMean), {{1.0, 0.0, ""}}), std::invalid_argument);
}

}  // namespace
}  // namespace bladesail::optim
