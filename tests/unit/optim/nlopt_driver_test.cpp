// The NLopt driver (optim/nlopt_driver.cpp) on closed-form problems with
// known optima: shifted Rosenbrock for the local algorithms, a shifted
// Rastrigin for the global ones, a linearly constrained quadratic with a
// known KKT point, a minimax of two parabolas; then the contract: the budget
// counted on every vector, the stop request, failed points, exceptions
// through NLopt, determinism of the seeded algorithms.
#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "optim/driver.hpp"

namespace bladesail::optim {
namespace {

using Vec = std::vector<double>;
using PointFn = std::function<PointValue(const Vec&)>;

DriverOptions nlopt_options(const std::string& algorithm, long max_evaluations, double ftol_rel,
                            double xtol_rel, std::uint64_t seed = 1,
                            const std::string& local = "nlopt_bobyqa") {
  DriverOptions o;
  o.algorithm = algorithm;
  o.max_evaluations = max_evaluations;
  o.seed = seed;
  o.options = {{"algorithm", algorithm},
               {"max_evaluations", max_evaluations},
               {"seed", seed},
               {"ftol_rel", ftol_rel},
               {"xtol_rel", xtol_rel}};
  if (algorithm == "nlopt_mlsl") o.options["local_algorithm"] = local;
  return o;
}

/// A problem whose evaluator applies `point` to each vector and appends
/// every vector it receives to *log (when given).
DriverProblem make_problem(Vec lower, Vec upper, Vec initial, std::size_t constraints,
                           PointFn point, std::vector<Vec>* log = nullptr) {
  DriverProblem p;
  p.lower = std::move(lower);
  p.upper = std::move(upper);
  p.initial = std::move(initial);
  p.constraints = constraints;
  p.evaluate = [point, log](const std::vector<Vec>& z) {
    std::vector<PointValue> out;
    for (const Vec& v : z) {
      if (log) log->push_back(v);
      out.push_back(point(v));
    }
    return out;
  };
  return p;
}

PointValue value(double f, Vec constraints = {}) {
  PointValue v;
  v.terms = {f};
  v.constraints = std::move(constraints);
  return v;
}

/// Rosenbrock shifted to the box z ∈ [0, 4]²: minimum 0 at z = (3, 3).
PointValue rosenbrock(const Vec& z) {
  const double x = z[0] - 2.0, y = z[1] - 2.0;
  return value(100.0 * (y - x * x) * (y - x * x) + (1.0 - x) * (1.0 - x));
}
const Vec kRosenbrockStart{0.8, 3.0};  // The classic (−1.2, 1).

/// 2-D Rastrigin with x = 10 z − 3.3 on z ∈ [0, 1]²: global minimum 0 at
/// z = (0.33, 0.33); the other local minima (x at nonzero integers) have f ≥ 0.99.
PointValue rastrigin(const Vec& z) {
  double f = 20.0;
  for (double zi : z) {
    const double x = 10.0 * zi - 3.3;
    f += x * x - 10.0 * std::cos(2.0 * std::numbers::pi * x);
  }
  return value(f);
}

/// minimize (z₁ − 2)² + (z₂ − 1)² s.t. z₁ + z₂ − 2 ≤ 0 on [0, 3]²: KKT point
/// (1.5, 0.5), f = 0.5, multiplier 1.
PointValue constrained_quadratic(const Vec& z) {
  return value((z[0] - 2.0) * (z[0] - 2.0) + (z[1] - 1.0) * (z[1] - 1.0), {z[0] + z[1] - 2.0});
}

double max_abs_diff(const Vec& a, const Vec& b) {
  double d = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, std::abs(a[i] - b[i]));
  return d;
}

// ------------------------------------------------------------ optima

class NloptLocalRosenbrock : public ::testing::TestWithParam<std::string> {};

TEST_P(NloptLocalRosenbrock, ReachesTheMinimumWithinOneThousandth) {
  const DriverProblem p = make_problem({0, 0}, {4, 4}, kRosenbrockStart, 0, rosenbrock);
  const DriverResult r = run_nlopt(p, nlopt_options(GetParam(), 20000, 1e-14, 1e-9));
  ASSERT_TRUE(r.best_z);
  EXPECT_LT(max_abs_diff(*r.best_z, {3.0, 3.0}), 1e-3) << r.message;
  EXPECT_EQ(r.termination, DriverTermination::kConverged) << r.message;
  EXPECT_LE(r.evaluations, 20000);
}

INSTANTIATE_TEST_SUITE_P(Algorithms, NloptLocalRosenbrock,
                         ::testing::Values("nlopt_bobyqa", "nlopt_sbplx", "nlopt_cobyla"));

class NloptGlobalRastrigin : public ::testing::TestWithParam<std::string> {};

TEST_P(NloptGlobalRastrigin, FindsTheGlobalMinimum) {
  // Start in the basin of the local minimum at x = (3, 3) (f = 18).
  const DriverProblem p = make_problem({0, 0}, {1, 1}, {0.63, 0.63}, 0, rastrigin);
  // ISRES, an evolution strategy, needs the larger budget to refine.
  const long budget = GetParam() == "nlopt_isres" ? 20000 : 4000;
  const DriverResult r = run_nlopt(p, nlopt_options(GetParam(), budget, 1e-12, 1e-6, 7));
  ASSERT_TRUE(r.best_z);
  // 1e-3 in z is 0.01 in x, a tenth of the distance to the next local minimum.
  EXPECT_LT(max_abs_diff(*r.best_z, {0.33, 0.33}), 1e-3) << r.message;
  EXPECT_LT(r.best.objective(), 0.05);
  EXPECT_LE(r.evaluations, budget);
}

INSTANTIATE_TEST_SUITE_P(Algorithms, NloptGlobalRastrigin,
                         ::testing::Values("nlopt_direct_l", "nlopt_crs2_lm", "nlopt_isres",
                                           "nlopt_mlsl"));

TEST(NloptDriverTest, AnOptimumOnTheLowerBoundsConvergesOnXtolAsAFractionOfTheScale) {
  // f = z₁ + z₂ on [0, 1]²: minimum on the lower bounds, where a tolerance
  // relative to z (z = 0 there) could not be met.
  auto sum = [](const Vec& z) { return value(z[0] + z[1]); };
  for (const std::string a : {"nlopt_bobyqa", "nlopt_sbplx", "nlopt_cobyla"}) {
    SCOPED_TRACE(a);
    const DriverProblem p = make_problem({0, 0}, {1, 1}, {0.5, 0.5}, 0, sum);
    const DriverResult r = run_nlopt(p, nlopt_options(a, 500, 1e-4, 1e-3));
    EXPECT_EQ(r.termination, DriverTermination::kConverged) << r.message;
    EXPECT_NE(r.message.find("XTOL_REACHED"), std::string::npos) << r.message;
    EXPECT_LT(r.evaluations, 100);
    ASSERT_TRUE(r.best_z);
    EXPECT_LT(max_abs_diff(*r.best_z, {0, 0}), 1e-3);
  }
}

TEST(NloptDriverTest, DirectLWithTheDefaultTolerancesSearchesTheWholeBudget) {
  // NLopt's DIRECT would stop on ftol_rel = 1e-4 after 157 evaluations in the
  // local minimum at x = (3, 3) (f = 17.9); the driver does not pass ftol_rel.
  const DriverProblem p = make_problem({0, 0}, {1, 1}, {0.63, 0.63}, 0, rastrigin);
  const DriverResult r = run_nlopt(p, nlopt_options("nlopt_direct_l", 4000, 1e-4, 1e-3));
  ASSERT_TRUE(r.best_z);
  EXPECT_LT(max_abs_diff(*r.best_z, {0.33, 0.33}), 1e-3) << r.message;
  EXPECT_LT(r.best.objective(), 0.05);
}

TEST(NloptDriverTest, CobylaReachesTheKktPointOfALinearlyConstrainedQuadratic) {
  const DriverProblem p = make_problem({0, 0}, {3, 3}, {0, 0}, 1, constrained_quadratic);
  const DriverResult r = run_nlopt(p, nlopt_options("nlopt_cobyla", 2000, 1e-12, 1e-8));
  ASSERT_TRUE(r.best_z);
  EXPECT_TRUE(r.best.feasible());
  EXPECT_LT(max_abs_diff(*r.best_z, {1.5, 0.5}), 1e-4);
  EXPECT_NEAR(r.best.objective(), 0.5, 2e-4);
  EXPECT_EQ(r.termination, DriverTermination::kConverged) << r.message;
}

TEST(NloptDriverTest, IsresTakesTheConstraintAndEndsNearTheKktPoint) {
  const DriverProblem p = make_problem({0, 0}, {3, 3}, {0, 0}, 1, constrained_quadratic);
  const DriverResult r = run_nlopt(p, nlopt_options("nlopt_isres", 6000, 0, 0, 3));
  ASSERT_TRUE(r.best_z);
  EXPECT_TRUE(r.best.feasible());
  // A stochastic search on a 2-D problem: 2e-2 in z, f within 0.03 of 0.5.
  EXPECT_LT(max_abs_diff(*r.best_z, {1.5, 0.5}), 2e-2);
  EXPECT_NEAR(r.best.objective(), 0.5, 0.03);
}

TEST(NloptDriverTest, BoundOnlyAlgorithmsSeeConstraintsAsAPenaltyAndReturnAFeasibleBest) {
  for (const std::string a : {"nlopt_bobyqa", "nlopt_sbplx", "nlopt_direct_l"}) {
    SCOPED_TRACE(a);
    const DriverProblem p = make_problem({0, 0}, {3, 3}, {0, 0}, 1, constrained_quadratic);
    const DriverResult r = run_nlopt(p, nlopt_options(a, 3000, 1e-12, 1e-8));
    ASSERT_TRUE(r.best_z);
    // The penalized optimum is infeasible by about λ/(2w) = 1/(2·5e3) = 1e-4;
    // the best *feasible* point evaluated lies within 1e-2 of the KKT point.
    EXPECT_TRUE(r.best.feasible());
    EXPECT_LT(max_abs_diff(*r.best_z, {1.5, 0.5}), 1e-2);
    EXPECT_NEAR(r.best.objective(), 0.5, 1e-2);
  }
}

TEST(NloptDriverTest, MinimaxOfTwoParabolasEndsAtTheCrossing) {
  // max((z − 1)², (z − 3)²) on [0, 4]: minimum 1 at z = 2 (a kink).
  auto minimax = [](const Vec& z) {
    PointValue v;
    v.terms = {(z[0] - 1.0) * (z[0] - 1.0), (z[0] - 3.0) * (z[0] - 3.0)};
    return v;
  };
  for (const std::string a : {"nlopt_cobyla", "nlopt_direct_l"}) {
    SCOPED_TRACE(a);
    const DriverProblem p = make_problem({0}, {4}, {0.5}, 0, minimax);
    const DriverResult r = run_nlopt(p, nlopt_options(a, 1000, 1e-12, 1e-7));
    ASSERT_TRUE(r.best_z);
    EXPECT_NEAR((*r.best_z)[0], 2.0, 1e-3);
    EXPECT_NEAR(r.best.objective(), 1.0, 2e-3);
  }
}

// ------------------------------------------------------------ contract

const std::vector<std::string> kAllAlgorithms{"nlopt_cobyla",   "nlopt_bobyqa",  "nlopt_sbplx",
                                              "nlopt_direct_l", "nlopt_crs2_lm", "nlopt_isres",
                                              "nlopt_mlsl"};

/// Rosenbrock with the constraint z₁ + z₂ − 7 ≤ 0 (inactive at the optimum),
/// so every path (native constraints, penalty) is exercised.
PointValue constrained_rosenbrock(const Vec& z) {
  PointValue v = rosenbrock(z);
  v.constraints = {z[0] + z[1] - 7.0};
  return v;
}

TEST(NloptDriverTest, NeverEvaluatesMoreThanTheBudgetCountingEveryVector) {
  for (const std::string& a : kAllAlgorithms) {
    for (long budget : {1L, 7L, 25L}) {
      SCOPED_TRACE(a + ", budget " + std::to_string(budget));
      std::vector<Vec> log;
      const DriverProblem p =
          make_problem({0, 0}, {4, 4}, kRosenbrockStart, 1, constrained_rosenbrock, &log);
      // Zero tolerances: only the budget can end the run.
      const DriverResult r = run_nlopt(p, nlopt_options(a, budget, 0, 0));
      EXPECT_EQ(static_cast<long>(log.size()), budget);
      EXPECT_EQ(r.evaluations, budget);
      EXPECT_EQ(r.termination, DriverTermination::kMaxEvaluations) << r.message;
      ASSERT_TRUE(r.best_z);
    }
  }
}

TEST(NloptDriverTest, StopRequestEndsTheRunWithItsReason) {
  for (const std::string& a : kAllAlgorithms) {
    for (auto reason : {DriverTermination::kMaxWallTime, DriverTermination::kInterrupted}) {
      SCOPED_TRACE(a + " " + termination_name(reason));
      std::vector<Vec> log;
      DriverProblem p =
          make_problem({0, 0}, {4, 4}, kRosenbrockStart, 1, constrained_rosenbrock, &log);
      p.should_stop = [&log] { return log.size() >= 10; };
      p.stop_reason = [reason] { return reason; };
      const DriverResult r = run_nlopt(p, nlopt_options(a, 1000, 0, 0));
      EXPECT_EQ(r.termination, reason) << r.message;
      EXPECT_EQ(log.size(), 10u);
      EXPECT_EQ(r.evaluations, 10);
    }
  }
}

TEST(NloptDriverTest, StopRequestedBeforeTheFirstPointEvaluatesNothing) {
  std::vector<Vec> log;
  DriverProblem p = make_problem({0, 0}, {4, 4}, kRosenbrockStart, 0, rosenbrock, &log);
  p.should_stop = [] { return true; };
  p.stop_reason = [] { return DriverTermination::kInterrupted; };
  const DriverResult r = run_nlopt(p, nlopt_options("nlopt_bobyqa", 100, 1e-4, 1e-3));
  EXPECT_EQ(r.termination, DriverTermination::kInterrupted);
  EXPECT_TRUE(log.empty());
  EXPECT_EQ(r.evaluations, 0);
  EXPECT_FALSE(r.best_z);
}

TEST(NloptDriverTest, AFailedPointStopsWithItsReasonAndTheBestOfTheOthers) {
  for (const std::string& a : kAllAlgorithms) {
    SCOPED_TRACE(a);
    std::vector<Vec> log;
    double best_feasible = HUGE_VAL;  // Among the points before the failure.
    PointFn point = [&log, &best_feasible](const Vec& z) {
      PointValue v = constrained_rosenbrock(z);
      if (log.size() == 6) {  // The 6th point (the log already holds it).
        v.ok = false;
        v.failure = "every case failed (case 3: diverged)";
        v.terms = {-1e9};  // Meaningless: must not become the best.
      } else if (v.feasible()) {
        best_feasible = std::min(best_feasible, v.objective());
      }
      return v;
    };
    const DriverProblem p = make_problem({0, 0}, {4, 4}, kRosenbrockStart, 1, point, &log);
    const DriverResult r = run_nlopt(p, nlopt_options(a, 1000, 0, 0));
    EXPECT_EQ(r.termination, DriverTermination::kEvaluationFailed);
    EXPECT_EQ(r.message, "every case failed (case 3: diverged)");
    EXPECT_EQ(log.size(), 6u);
    EXPECT_EQ(r.evaluations, 6);
    ASSERT_TRUE(r.best_z);
    // The start (0.8, 3) is feasible: the best is the smallest objective of
    // the feasible points before the failure, never the failed one.
    EXPECT_TRUE(r.best.feasible());
    EXPECT_EQ(r.best.objective(), best_feasible);
  }
}

TEST(NloptDriverTest, AnEvaluatorExceptionIsRethrownAfterNloptReturned) {
  for (const std::string& a : kAllAlgorithms) {
    SCOPED_TRACE(a);
    int calls = 0;
    DriverProblem p = make_problem({0, 0}, {4, 4}, kRosenbrockStart, 1, constrained_rosenbrock);
    const BatchEvaluator inner = p.evaluate;
    p.evaluate = [&calls, inner](const std::vector<Vec>& z) {
      if (++calls == 4) throw std::runtime_error("recorder: disk full");
      return inner(z);
    };
    try {
      run_nlopt(p, nlopt_options(a, 1000, 0, 0));
      ADD_FAILURE() << "no exception";
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "recorder: disk full");
    }
    EXPECT_EQ(calls, 4);  // Nothing evaluated after the exception.
  }
}

TEST(NloptDriverTest, EvaluatorBreakingItsContractIsAnErrorNotAResult) {
  DriverProblem p = make_problem({0, 0}, {4, 4}, kRosenbrockStart, 0, rosenbrock);
  p.evaluate = [](const std::vector<Vec>&) { return std::vector<PointValue>{}; };
  EXPECT_THROW(run_nlopt(p, nlopt_options("nlopt_sbplx", 10, 0, 0)), std::logic_error);
}

TEST(NloptDriverTest, RefusesUnknownAlgorithmsAndBadProblems) {
  const DriverProblem p = make_problem({0, 0}, {4, 4}, kRosenbrockStart, 0, rosenbrock);
  EXPECT_THROW(run_nlopt(p, nlopt_options("nlopt_newuoa", 10, 0, 0)), std::invalid_argument);
  EXPECT_THROW(run_nlopt(p, nlopt_options("nlopt_mlsl", 10, 0, 0, 1, "nlopt_isres")),
               std::invalid_argument);
  DriverOptions no_tolerance = nlopt_options("nlopt_cobyla", 10, 0, 0);
  no_tolerance.options.erase("ftol_rel");
  EXPECT_THROW(run_nlopt(p, no_tolerance), std::invalid_argument);
  DriverProblem outside = p;
  outside.initial = {5.0, 1.0};
  EXPECT_THROW(run_nlopt(outside, nlopt_options("nlopt_cobyla", 10, 0, 0)), std::invalid_argument);
}

// ------------------------------------------------------------ determinism

std::vector<Vec> evaluated_points(const std::string& algorithm, std::uint64_t seed) {
  std::vector<Vec> log;
  const DriverProblem p = make_problem({0, 0}, {1, 1}, {0.63, 0.63}, 0, rastrigin, &log);
  run_nlopt(p, nlopt_options(algorithm, 300, 1e-12, 1e-6, seed));
  return log;
}

TEST(NloptDriverTest, TheSameSeedGivesTheSameSequenceOfPoints) {
  for (const std::string& a : kAllAlgorithms) {
    SCOPED_TRACE(a);
    const std::vector<Vec> first = evaluated_points(a, 11);
    evaluated_points("nlopt_isres", 99);        // Draws from NLopt's generator in between.
    EXPECT_EQ(evaluated_points(a, 11), first);  // Bit-identical.
  }
}

TEST(NloptDriverTest, AnotherSeedGivesAnotherPathForTheStochasticAlgorithms) {
  for (const std::string a : {"nlopt_crs2_lm", "nlopt_isres"}) {
    SCOPED_TRACE(a);
    EXPECT_NE(evaluated_points(a, 11), evaluated_points(a, 12));
  }
  // DIRECT-L and MLSL-LDS (Sobol' points) draw no random numbers.
  for (const std::string a : {"nlopt_direct_l", "nlopt_mlsl"}) {
    SCOPED_TRACE(a);
    EXPECT_EQ(evaluated_points(a, 11), evaluated_points(a, 12));
  }
}

}  // namespace
}  // namespace bladesail::optim
