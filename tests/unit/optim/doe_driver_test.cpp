// Designs of experiments (optim/doe_driver.hpp, run_doe): the exact points
// of a full factorial and of a one-at-a-time design, the stratification and
// seeding of the Latin hypercube, the portable random draws, and the driver
// contract (batches, budget, stop request, failed point, best point).
#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdint>
#include <random>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "optim/doe_driver.hpp"
#include "optim/driver.hpp"

namespace bladesail::optim {
namespace {

using Vec = std::vector<double>;

DriverOptions doe_options(const std::string& algorithm, long max_evaluations,
                          nlohmann::json extra = nlohmann::json::object(), std::uint64_t seed = 1) {
  DriverOptions o;
  o.algorithm = algorithm;
  o.max_evaluations = max_evaluations;
  o.seed = seed;
  o.options = {{"algorithm", algorithm}, {"max_evaluations", max_evaluations}, {"seed", seed}};
  o.options.update(extra);
  return o;
}

/// f = Σ (z_i − c_i)², one constraint z_0 − limit ≤ 0; logs every batch size.
DriverProblem quadratic_problem(Vec lower, Vec upper, Vec initial, Vec centre,
                                std::vector<std::size_t>* batches = nullptr,
                                double limit = HUGE_VAL) {
  DriverProblem p;
  p.lower = std::move(lower);
  p.upper = std::move(upper);
  p.initial = std::move(initial);
  p.constraints = 1;
  p.evaluate = [centre, batches, limit](const std::vector<Vec>& z) {
    if (batches) batches->push_back(z.size());
    std::vector<PointValue> out;
    for (const Vec& v : z) {
      PointValue pv;
      double f = 0.0;
      for (std::size_t i = 0; i < v.size(); ++i) f += (v[i] - centre[i]) * (v[i] - centre[i]);
      pv.terms = {f};
      pv.constraints = {v[0] - limit};
      out.push_back(pv);
    }
    return out;
  };
  return p;
}

// ------------------------------------------------------------ points

TEST(DoeDriverTest, FullFactorialHasLevelsToTheNPointsLastVariableFastest) {
  const auto pts = full_factorial_points({0.0, 0.0}, {1.0, 4.0}, 3);
  const std::vector<Vec> expected{{0, 0},   {0, 2}, {0, 4}, {0.5, 0}, {0.5, 2},
                                  {0.5, 4}, {1, 0}, {1, 2}, {1, 4}};
  EXPECT_EQ(pts, expected);  // Exact: both bounds and the midpoints are representable.
  const auto big = full_factorial_points({0, 0, 0}, {1, 1, 1}, 4);
  ASSERT_EQ(big.size(), 64u);
  EXPECT_EQ(big[1], (Vec{0, 0, 1.0 / 3.0}));
  EXPECT_EQ(big.back(), (Vec{1, 1, 1}));
  EXPECT_EQ(std::set<Vec>(big.begin(), big.end()).size(), 64u);  // All distinct.
}

TEST(DoeDriverTest, LatinHypercubeOccupiesEveryStratumOnceInEachVariable) {
  const Vec lower{0, 0, 0}, upper{1, 2.5, 7};
  for (long n : {1L, 10L, 97L}) {
    SCOPED_TRACE(n);
    const auto pts = lhs_points(lower, upper, n, 42);
    ASSERT_EQ(pts.size(), static_cast<std::size_t>(n));
    for (std::size_t j = 0; j < lower.size(); ++j) {
      std::vector<int> count(static_cast<std::size_t>(n), 0);
      for (const Vec& z : pts) {
        ASSERT_GE(z[j], lower[j]);
        ASSERT_LT(z[j], upper[j]);
        const auto s = static_cast<std::size_t>(
            std::floor((z[j] - lower[j]) / (upper[j] - lower[j]) * static_cast<double>(n)));
        ++count.at(s);
      }
      EXPECT_EQ(std::count(count.begin(), count.end(), 1), n) << "variable " << j;
    }
  }
}

TEST(DoeDriverTest, LatinHypercubeIsSeeded) {
  const Vec lower{0, 0}, upper{1, 1};
  EXPECT_EQ(lhs_points(lower, upper, 20, 5), lhs_points(lower, upper, 20, 5));
  EXPECT_NE(lhs_points(lower, upper, 20, 5), lhs_points(lower, upper, 20, 6));
}

TEST(DoeDriverTest, LatinHypercubeFollowsTheDocumentedConstruction) {
  // Rebuilt here from the documented draws: N = 3, one variable on [0, 3).
  std::mt19937_64 g(9);
  std::vector<int> strata{0, 1, 2};
  // Bounded draws: r mod bound, rejecting r < 2^64 mod bound (= 1 for bound
  // 3: only r = 0, probability 2^-64; = 0 for bound 2: never).
  std::swap(strata[2], strata[g() % 3]);
  std::swap(strata[1], strata[g() % 2]);
  Vec expected;
  for (int s : strata) expected.push_back(s + static_cast<double>(g() >> 11) * 0x1.0p-53);
  const auto pts = lhs_points({0.0}, {3.0}, 3, 9);
  ASSERT_EQ(pts.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_DOUBLE_EQ(pts[i][0], expected[i]) << i;
}

TEST(DoeDriverTest, PortableDrawsAreInRangeAndUnbiasedOnAverage) {
  std::mt19937_64 g(123);
  // mt19937_64's 10000th output from the default seed is fixed by the standard.
  std::mt19937_64 standard;
  standard.discard(9999);
  EXPECT_EQ(standard(), 9981545732273789042ull);
  double sum = 0.0;
  std::vector<int> hist(7, 0);
  for (int i = 0; i < 70000; ++i) {
    const double u = doe_unit(g);
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    ++hist.at(doe_bounded(g, 7));
  }
  EXPECT_NEAR(sum / 70000, 0.5, 0.005);           // σ of the mean = 0.29/√70000 = 0.0011.
  for (int h : hist) EXPECT_NEAR(h, 10000, 400);  // σ ≈ 93.
  EXPECT_EQ(doe_bounded(g, 1), 0u);
}

TEST(DoeDriverTest, OneAtATimeHasOnePlusTwoNPointsClippedToTheBox) {
  const auto pts = oat_points({0, 0, 0}, {1, 1, 2}, {0.5, 0.05, 2.0}, 0.25);
  const std::vector<Vec> expected{{0.5, 0.05, 2.0}, {0.25, 0.05, 2.0}, {0.75, 0.05, 2.0},
                                  {0.5, 0.0, 2.0},  {0.5, 0.3, 2.0},   {0.5, 0.05, 1.75},
                                  {0.5, 0.05, 2.0}};
  ASSERT_EQ(pts.size(), 7u);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    for (std::size_t j = 0; j < 3; ++j) EXPECT_DOUBLE_EQ(pts[i][j], expected[i][j]) << i;
  }
}

TEST(DoeDriverTest, DoePointsReadsTheOptionsAndRefusesADesignOverBudget) {
  const DriverProblem p = quadratic_problem({0, 0}, {1, 1}, {0.5, 0.5}, {0, 0});
  EXPECT_EQ(doe_points(p, doe_options("doe_full_factorial", 9, {{"levels", 3}})).size(), 9u);
  EXPECT_THROW(doe_points(p, doe_options("doe_full_factorial", 8, {{"levels", 3}})),
               std::invalid_argument);
  EXPECT_EQ(doe_points(p, doe_options("doe_lhs", 30, {{"samples", 30}}, 4)),
            lhs_points(p.lower, p.upper, 30, 4));
  EXPECT_THROW(doe_points(p, doe_options("doe_lhs", 29, {{"samples", 30}})), std::invalid_argument);
  EXPECT_EQ(doe_points(p, doe_options("doe_oat", 5, {{"step_over_scale", 0.1}})).size(), 5u);
  EXPECT_THROW(doe_points(p, doe_options("doe_oat", 4, {{"step_over_scale", 0.1}})),
               std::invalid_argument);
  // levels^n overflows a long: refused, not wrapped around.
  const DriverProblem wide =
      quadratic_problem(Vec(80, 0.0), Vec(80, 1.0), Vec(80, 0.5), Vec(80, 0));
  EXPECT_EQ(doe_size(wide, doe_options("doe_full_factorial", 1000000, {{"levels", 1000}})),
            LONG_MAX);
  EXPECT_THROW(doe_points(wide, doe_options("doe_full_factorial", 1000000, {{"levels", 1000}})),
               std::invalid_argument);
  EXPECT_THROW(doe_points(p, doe_options("doe_lhs", 30)), std::invalid_argument);  // No samples.
}

// ------------------------------------------------------------ driver

TEST(DoeDriverTest, RunEvaluatesEveryPointInBatchesAndKeepsTheTrueBest) {
  std::vector<std::size_t> batches;
  // Minimum of Σ(z − c)² over the 21 × 21 grid of [0, 1]²: the grid point (0.3, 0.7).
  const DriverProblem p = quadratic_problem({0, 0}, {1, 1}, {0.5, 0.5}, {0.31, 0.69}, &batches);
  const DriverResult r = run_doe(p, doe_options("doe_full_factorial", 1000, {{"levels", 21}}));
  EXPECT_EQ(r.termination, DriverTermination::kCompleted);
  EXPECT_EQ(r.evaluations, 441);
  EXPECT_EQ(batches, (std::vector<std::size_t>{256, 185}));
  ASSERT_TRUE(r.best_z);
  EXPECT_NEAR((*r.best_z)[0], 0.3, 1e-15);
  EXPECT_NEAR((*r.best_z)[1], 0.7, 1e-15);
  EXPECT_NEAR(r.best.objective(), 2e-4, 1e-15);
}

TEST(DoeDriverTest, BestPrefersFeasiblePoints) {
  // Unconstrained best would be z_0 = 1 (centre 1); the constraint z_0 ≤ 0.6 leaves 0.6.
  const DriverProblem p = quadratic_problem({0}, {1}, {0.5}, {1.0}, nullptr, 0.6);
  const DriverResult r = run_doe(p, doe_options("doe_full_factorial", 11, {{"levels", 11}}));
  ASSERT_TRUE(r.best_z);
  EXPECT_DOUBLE_EQ((*r.best_z)[0], 0.6);
  EXPECT_TRUE(r.best.feasible());
}

TEST(DoeDriverTest, OneAtATimeRunStartsWithTheBaseline) {
  std::vector<std::size_t> batches;
  const DriverProblem p = quadratic_problem({0, 0}, {1, 1}, {0.5, 0.5}, {0.5, 0.5}, &batches);
  const DriverResult r = run_doe(p, doe_options("doe_oat", 5, {{"step_over_scale", 0.2}}));
  EXPECT_EQ(r.termination, DriverTermination::kCompleted);
  EXPECT_EQ(r.evaluations, 5);
  EXPECT_EQ(batches, std::vector<std::size_t>{5});
  EXPECT_EQ(*r.best_z, (Vec{0.5, 0.5}));  // The baseline is the minimum; ties keep it.
}

TEST(DoeDriverTest, StopRequestIsCheckedBetweenBatches) {
  for (auto reason : {DriverTermination::kMaxWallTime, DriverTermination::kInterrupted}) {
    std::vector<std::size_t> batches;
    DriverProblem p = quadratic_problem({0, 0}, {1, 1}, {0.5, 0.5}, {0, 0}, &batches);
    p.should_stop = [&batches] { return batches.size() >= 2; };
    p.stop_reason = [reason] { return reason; };
    const DriverResult r = run_doe(p, doe_options("doe_lhs", 1000, {{"samples", 1000}}));
    EXPECT_EQ(r.termination, reason);
    EXPECT_EQ(r.evaluations, 512);
    EXPECT_EQ(batches.size(), 2u);
    EXPECT_TRUE(r.best_z);
  }
}

TEST(DoeDriverTest, AFailedPointEndsTheRunAfterItsBatch) {
  DriverProblem p = quadratic_problem({0, 0}, {1, 1}, {0.5, 0.5}, {0, 0});
  int batch = 0;
  const BatchEvaluator inner = p.evaluate;
  p.evaluate = [&batch, inner](const std::vector<Vec>& z) {
    std::vector<PointValue> v = inner(z);
    if (++batch == 2) {
      v[3].ok = false;
      v[3].failure = "case a: diverged";
      v[3].terms = {-1.0};  // Meaningless; must not win.
    }
    return v;
  };
  const DriverResult r = run_doe(p, doe_options("doe_lhs", 600, {{"samples", 600}}));
  EXPECT_EQ(r.termination, DriverTermination::kEvaluationFailed);
  EXPECT_EQ(r.message, "case a: diverged");
  EXPECT_EQ(r.evaluations, 512);
  EXPECT_EQ(batch, 2);
  ASSERT_TRUE(r.best_z);
  EXPECT_GE(r.best.objective(), 0.0);
}

TEST(DoeDriverTest, RunRefusesADesignOverBudgetBeforeEvaluating) {
  std::vector<std::size_t> batches;
  const DriverProblem p = quadratic_problem({0, 0}, {1, 1}, {0.5, 0.5}, {0, 0}, &batches);
  EXPECT_THROW(run_doe(p, doe_options("doe_full_factorial", 24, {{"levels", 5}})),
               std::invalid_argument);
  EXPECT_TRUE(batches.empty());
}

}  // namespace
}  // namespace bladesail::optim
