// The Ipopt driver (optim/ipopt_driver.cpp) on closed-form problems: known
// KKT points and minimax optima, the finite-difference batches, the budget,
// stops, failures and exceptions, silence, and the box.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "optim/driver.hpp"

namespace bladesail::optim {
namespace {

using Z = std::vector<double>;
using Batch = std::vector<Z>;
using PointFunction = std::function<PointValue(const Z&)>;

/// A problem of closed-form functions that records every batch it is given.
struct Recorded {
  std::vector<Batch> batches;
  DriverProblem problem;

  Recorded(Z lower, Z upper, Z initial, std::size_t terms, std::size_t constraints,
           PointFunction f) {
    problem.lower = std::move(lower);
    problem.upper = std::move(upper);
    problem.initial = std::move(initial);
    problem.terms = terms;
    problem.constraints = constraints;
    problem.evaluate = [this, f](const Batch& zs) {
      batches.push_back(zs);
      std::vector<PointValue> out;
      for (const Z& z : zs) out.push_back(f(z));
      return out;
    };
  }

  long points() const {
    long n = 0;
    for (const Batch& b : batches) n += static_cast<long>(b.size());
    return n;
  }
};

DriverOptions ipopt_options(long budget, double fd_step = 0.01, double tol = 1e-4) {
  DriverOptions o;
  o.algorithm = "ipopt";
  o.max_evaluations = budget;
  o.options = {{"algorithm", "ipopt"},
               {"max_evaluations", budget},
               {"tol", tol},
               {"fd_step_over_scale", fd_step}};
  return o;
}

PointValue value(std::vector<double> terms, std::vector<double> constraints = {}) {
  PointValue v;
  v.terms = std::move(terms);
  v.constraints = std::move(constraints);
  return v;
}

double sq(double a) { return a * a; }

// min (z1−2)² + (z2−1)² s.t. z1 + z2 − 2 ≤ 0: KKT point (1.5, 0.5), λ = 1.
Recorded constrained_quadratic() {
  return Recorded({0, 0}, {3, 3}, {0.5, 0.5}, 1, 1, [](const Z& z) {
    return value({sq(z[0] - 2) + sq(z[1] - 1)}, {z[0] + z[1] - 2});
  });
}

// Rosenbrock in x = z − 2 on z ∈ [0, 4]²: optimum z = (3, 3), f = 0.
Recorded rosenbrock() {
  return Recorded({0, 0}, {4, 4}, {1, 3}, 1, 0, [](const Z& z) {
    const double x = z[0] - 2, y = z[1] - 2;
    return value({100 * sq(y - x * x) + sq(1 - x)});
  });
}

bool in_box(const Z& z, const DriverProblem& p) {
  for (std::size_t i = 0; i < z.size(); ++i) {
    if (!(z[i] >= p.lower[i] && z[i] <= p.upper[i])) return false;
  }
  return true;
}

TEST(IpoptDriver, ConstrainedQuadraticReachesItsKktPoint) {
  // The forward-difference bias of ∇f is h (1, 1) at every point; it is
  // normal to the constraint z1 + z2 = 2, so it only shifts the multiplier and
  // the KKT point stays (1.5, 0.5): at the default step as at a tiny one the
  // error is Ipopt's tolerance (1e-4, scaled), well inside 1e-3.
  for (double h : {1e-4, 0.01}) {
    Recorded r = constrained_quadratic();
    const DriverResult res = run_ipopt(r.problem, ipopt_options(500, h));
    EXPECT_EQ(res.termination, DriverTermination::kConverged) << res.message;
    ASSERT_TRUE(res.best_z);
    EXPECT_NEAR((*res.best_z)[0], 1.5, 1e-3) << "h = " << h;
    EXPECT_NEAR((*res.best_z)[1], 0.5, 1e-3) << "h = " << h;
    EXPECT_TRUE(res.best.feasible());
    EXPECT_NEAR(res.best.objective(), 0.5, 2e-3);
    EXPECT_EQ(res.evaluations, r.points());
    EXPECT_NE(res.message.find("Solve_Succeeded"), std::string::npos) << res.message;
  }
}

TEST(IpoptDriver, MinimaxOfTwoTermsThroughTheEpigraph) {
  // max((z1−1)² + z2², (z1−3)² + z2²) on [0,4]×[0,1]: z = (2, 0), value 1.
  // At the optimum both terms are active and equal, which fixes z1 = 2
  // whatever the difference bias; z2 sits on its bound (interior point: its
  // distance to it is of order Ipopt's tolerance).
  Recorded r({0, 0}, {4, 1}, {0.5, 0.5}, 2, 0, [](const Z& z) {
    return value({sq(z[0] - 1) + sq(z[1]), sq(z[0] - 3) + sq(z[1])});
  });
  const DriverResult res = run_ipopt(r.problem, ipopt_options(500));
  EXPECT_EQ(res.termination, DriverTermination::kConverged) << res.message;
  ASSERT_TRUE(res.best_z);
  EXPECT_NEAR((*res.best_z)[0], 2.0, 1e-3);
  EXPECT_NEAR((*res.best_z)[1], 0.0, 1e-3);
  EXPECT_NEAR(res.best.objective(), 1.0, 1e-3);
  ASSERT_EQ(res.best.terms.size(), 2u);
}

TEST(IpoptDriver, NoisyValuesAtTheDefaultStepStillFindTheKktPoint) {
  // The constrained quadratic plus a deterministic noise of amplitude
  // ε = 1e-4, uncorrelated between points a step apart (a transient metric's
  // noise floor). The gradient error is at most 2ε/h = 0.02 at h = 0.01; over
  // the curvature 2 that is 0.01 in z (along the constraint, where it
  // matters); 0.02 allows for the best point being a neighbour of Ipopt's.
  Recorded r({0, 0}, {3, 3}, {0.5, 0.5}, 1, 1, [](const Z& z) {
    const double noise = 1e-4 * std::sin(12345.6 * z[0] + 23456.7 * z[1]);
    return value({sq(z[0] - 2) + sq(z[1] - 1) + noise}, {z[0] + z[1] - 2});
  });
  const DriverResult res = run_ipopt(r.problem, ipopt_options(300));
  EXPECT_TRUE(res.termination == DriverTermination::kConverged ||
              res.termination == DriverTermination::kSolverFailure ||
              res.termination == DriverTermination::kMaxEvaluations)
      << res.message;
  ASSERT_TRUE(res.best_z) << res.message;
  EXPECT_TRUE(res.best.feasible());
  EXPECT_NEAR((*res.best_z)[0], 1.5, 0.02) << res.message;
  EXPECT_NEAR((*res.best_z)[1], 0.5, 0.02) << res.message;
}

TEST(IpoptDriver, RosenbrockOnABoxReachesItsMinimum) {
  // With h = 1e-6 the difference bias h f''/2 ≤ 5e-4 in ∇f moves the point
  // where Ipopt's gradient vanishes by H⁻¹ × bias ≈ (3e-4, 6e-4) (H the
  // Hessian at the optimum); tol 1e-8 makes Ipopt's own error negligible.
  Recorded r = rosenbrock();
  const DriverResult res = run_ipopt(r.problem, ipopt_options(3000, 1e-6, 1e-8));
  EXPECT_EQ(res.termination, DriverTermination::kConverged) << res.message;
  ASSERT_TRUE(res.best_z);
  EXPECT_NEAR((*res.best_z)[0], 3.0, 1e-3);
  EXPECT_NEAR((*res.best_z)[1], 3.0, 1e-3);
  EXPECT_LT(res.best.objective(), 1e-5);
}

/// Checks that b[first..] are steps of ±h around `base`, one per variable in order.
void expect_difference_points(const Z& base, const Batch& b, std::size_t first, double h) {
  ASSERT_EQ(b.size() - first, base.size());
  for (std::size_t k = 0; k < base.size(); ++k) {
    const Z& p = b[first + k];
    for (std::size_t i = 0; i < base.size(); ++i) {
      if (i == k) {
        EXPECT_NEAR(std::abs(p[i] - base[i]), h, 1e-12);
      } else {
        EXPECT_EQ(p[i], base[i]);
      }
    }
  }
}

TEST(IpoptDriver, EachJacobianIsOneBatchOfTheBaseAndOneStepPerVariable) {
  const double h = 0.01;
  Recorded r = constrained_quadratic();
  const DriverResult res = run_ipopt(r.problem, ipopt_options(500, h));
  ASSERT_EQ(res.termination, DriverTermination::kConverged) << res.message;
  const std::size_t n = 2;
  ASSERT_GE(r.batches.size(), 2u);
  ASSERT_EQ(r.batches[0].size(), n + 1) << "the first batch: the start with its differences";
  std::vector<Z> singles;  // every point evaluated on its own (Ipopt's trial points)
  int jacobians_from_cache = 0;
  for (const Batch& b : r.batches) {
    ASSERT_TRUE(b.size() == 1 || b.size() == n || b.size() == n + 1) << b.size();
    if (b.size() == n + 1) {
      expect_difference_points(b[0], b, 1, h);
    } else if (b.size() == n) {
      // The base is a trial point evaluated before: the difference points
      // agree with it in every coordinate but one.
      ASSERT_FALSE(singles.empty());
      Z base = b[0];
      base[0] = b[1][0];
      EXPECT_TRUE(std::find(singles.begin(), singles.end(), base) != singles.end());
      expect_difference_points(base, b, 0, h);
      ++jacobians_from_cache;
    } else {
      singles.push_back(b[0]);
    }
  }
  // No base point is evaluated twice (Ipopt asks for values and Jacobians at
  // one x several times; the start is where the first batch was evaluated).
  std::vector<Z> bases = singles;
  bases.push_back(r.batches[0][0]);
  std::sort(bases.begin(), bases.end());
  EXPECT_EQ(std::adjacent_find(bases.begin(), bases.end()), bases.end());
  EXPECT_GT(jacobians_from_cache, 0);
}

TEST(IpoptDriver, TheSameProblemGivesTheSameEvaluations) {
  Recorded a = constrained_quadratic(), b = constrained_quadratic();
  run_ipopt(a.problem, ipopt_options(500));
  run_ipopt(b.problem, ipopt_options(500));
  EXPECT_EQ(a.batches, b.batches);  // exact: same points, same order
}

TEST(IpoptDriver, TheBudgetIsRespectedExactly) {
  // Rosenbrock does not converge in these budgets; the driver stops only when
  // the next batch (at most n + 1 = 3 points) would not fit.
  for (long budget : {3L, 4L, 7L, 20L, 41L}) {
    Recorded r = rosenbrock();
    const DriverResult res = run_ipopt(r.problem, ipopt_options(budget, 1e-6));
    EXPECT_EQ(res.termination, DriverTermination::kMaxEvaluations) << res.message;
    EXPECT_EQ(res.evaluations, r.points());
    EXPECT_LE(r.points(), budget);
    EXPECT_GT(r.points(), budget - 3) << "budget " << budget;
    EXPECT_TRUE(res.best_z);
  }
  // Less than one gradient: nothing is evaluated.
  Recorded r = rosenbrock();
  const DriverResult res = run_ipopt(r.problem, ipopt_options(2));
  EXPECT_EQ(res.termination, DriverTermination::kMaxEvaluations);
  EXPECT_EQ(r.points(), 0);
  EXPECT_FALSE(res.best_z);
}

TEST(IpoptDriver, AStopRequestEndsTheRunBeforeTheNextBatch) {
  for (DriverTermination why : {DriverTermination::kInterrupted, DriverTermination::kMaxWallTime}) {
    Recorded r = rosenbrock();
    r.problem.should_stop = [&r] { return r.batches.size() >= 4; };
    r.problem.stop_reason = [why] { return why; };
    const DriverResult res = run_ipopt(r.problem, ipopt_options(1000, 1e-6));
    EXPECT_EQ(res.termination, why) << res.message;
    EXPECT_EQ(r.batches.size(), 4u);
    EXPECT_EQ(res.evaluations, r.points());
  }
  Recorded r = rosenbrock();
  r.problem.should_stop = [] { return true; };
  r.problem.stop_reason = [] { return DriverTermination::kInterrupted; };
  const DriverResult res = run_ipopt(r.problem, ipopt_options(1000));
  EXPECT_EQ(res.termination, DriverTermination::kInterrupted);
  EXPECT_EQ(r.points(), 0);
}

TEST(IpoptDriver, AFailedPointStopsTheRunWithItsReason) {
  Recorded r = rosenbrock();
  DriverProblem& p = r.problem;
  const BatchEvaluator good = p.evaluate;
  p.evaluate = [&r, good](const Batch& zs) {
    std::vector<PointValue> out = good(zs);
    if (r.batches.size() == 5) {
      out.back().ok = false;
      out.back().failure = "case 3 diverged at t = 1.2 s";
    }
    return out;
  };
  const DriverResult res = run_ipopt(p, ipopt_options(1000, 1e-6));
  EXPECT_EQ(res.termination, DriverTermination::kEvaluationFailed);
  EXPECT_NE(res.message.find("case 3 diverged at t = 1.2 s"), std::string::npos) << res.message;
  EXPECT_EQ(r.batches.size(), 5u) << "nothing evaluated after the failure";
  ASSERT_TRUE(res.best_z);
  EXPECT_TRUE(res.best.ok);
}

TEST(IpoptDriver, AnExceptionFromTheEvaluatorIsRethrownAfterIpoptReturned) {
  for (std::size_t at : {1u, 4u}) {  // before Ipopt started, and inside its callbacks
    Recorded r = rosenbrock();
    const BatchEvaluator good = r.problem.evaluate;
    r.problem.evaluate = [&r, good, at](const Batch& zs) {
      std::vector<PointValue> out = good(zs);
      if (r.batches.size() == at) throw std::runtime_error("evaluator broke");
      return out;
    };
    try {
      run_ipopt(r.problem, ipopt_options(1000, 1e-6));
      ADD_FAILURE() << "no exception";
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "evaluator broke");
    }
    EXPECT_EQ(r.batches.size(), at) << "nothing evaluated after the exception";
  }
}

TEST(IpoptDriver, IpoptPrintsNothingEvenWithAnOptionsFileAround) {
  // An ipopt.opt asking for output in the working directory must not be read.
  namespace fs = std::filesystem;
  const fs::path opt = fs::current_path() / "ipopt.opt";
  ASSERT_FALSE(fs::exists(opt)) << "a foreign ipopt.opt in the test directory";
  std::ofstream(opt) << "print_level 5\nsb no\n";
  Recorded r = constrained_quadratic();
  testing::internal::CaptureStdout();
  testing::internal::CaptureStderr();
  const DriverResult res = run_ipopt(r.problem, ipopt_options(500));
  const std::string out = testing::internal::GetCapturedStdout();
  const std::string err = testing::internal::GetCapturedStderr();
  fs::remove(opt);
  EXPECT_EQ(res.termination, DriverTermination::kConverged);
  EXPECT_EQ(out, "");
  EXPECT_EQ(err, "");
}

TEST(IpoptDriver, NeverEvaluatesOutsideTheBox) {
  // The optimum is the corner (1, 0, 0.004): forward steps would leave the
  // box near it (backward steps instead), and the third variable's box is
  // narrower than the step (the step shrinks to the room left).
  Recorded r({0, 0, 0}, {1, 1, 0.004}, {0.5, 0.5, 0.002}, 1, 0,
             [](const Z& z) { return value({sq(z[0] - 5) + sq(z[1] + 1) + sq(z[2] - 1)}); });
  const DriverResult res = run_ipopt(r.problem, ipopt_options(500));
  bool backward = false;
  for (const Batch& b : r.batches) {
    for (const Z& z : b) EXPECT_TRUE(in_box(z, r.problem)) << z[0] << " " << z[1] << " " << z[2];
    // The first variable's difference point against its base's first coordinate.
    if (b.size() == 4 && b[1][0] < b[0][0]) backward = true;  // base, then one per variable
    if (b.size() == 3 && b[0][0] < b[1][0]) backward = true;  // one per variable, base cached
  }
  EXPECT_TRUE(backward);
  ASSERT_TRUE(res.best_z);
  EXPECT_NEAR((*res.best_z)[0], 1.0, 1e-3) << res.message;
  EXPECT_NEAR((*res.best_z)[1], 0.0, 1e-3);
  EXPECT_NEAR((*res.best_z)[2], 0.004, 1e-4);
}

TEST(IpoptDriver, AFixedVariableGetsNoDifferencePoint) {
  Recorded r({0, 0.7}, {3, 0.7}, {0.5, 0.7}, 1, 0,
             [](const Z& z) { return value({sq(z[0] - 2) + sq(z[1] - 1)}); });
  const DriverResult res = run_ipopt(r.problem, ipopt_options(200));
  EXPECT_EQ(res.termination, DriverTermination::kConverged) << res.message;
  for (const Batch& b : r.batches) {
    EXPECT_LE(b.size(), 2u);
    for (const Z& z : b) EXPECT_EQ(z[1], 0.7);
  }
  ASSERT_TRUE(res.best_z);
  // f is a parabola in z1 with unit curvature: the forward-difference bias h
  // moves its minimum to 2 − h/2 = 1.995; the best point evaluated is within
  // a step of it.
  EXPECT_NEAR((*res.best_z)[0], 2.0, 0.01);
}

}  // namespace
}  // namespace bladesail::optim
