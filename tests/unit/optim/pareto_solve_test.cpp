// Pareto studies end to end (optim/pareto_solve.hpp) on closed-form
// "transients" (analytic_runner.hpp, u, v ∈ [0, 4], baseline (2, 2)):
//  * two bowls f1 = |p − (1, 1)|², f2 = |p − (3, 3)|², whose front is
//    √f1 + √f2 = 2√2 for f1, f2 ∈ [0, 8] (the segment u = v ∈ [1, 3]);
//    ε-constraint's levels f2 ≤ k, k = 1 … 7, have the known solutions
//    (f1, f2) = ((2√2 − √k)², k);
//  * ZDT1 with two variables (Zitzler, Deb & Thiele 2000, x1 = u/4,
//    x2 = v/4): front f2 = 1 − √f1 at x2 = 0, hypervolume 2/3 to (1, 1);
//  * a design-variable objective and a third objective.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "support/scratch_dir.hpp"

#include "analytic_runner.hpp"
#include "optim/pareto_front.hpp"
#include "optim/pareto_outputs.hpp"
#include "optim/solve.hpp"
#include "optim/study.hpp"

namespace bladesail::optim {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::AnalyticPoint;

class ParetoSolveTest : public bladesail::testing::ScratchDirTest {
 protected:
  Study load(const json& doc) {
    const fs::path file = dir_ / "study.json";
    std::ofstream(file) << doc.dump(2);
    return load_study(file);
  }
};

const json kDown = {{"metric", "max_down_tip_pct_R"}, {"aggregate", "max"}};
const json kUp = {{"metric", "max_up_tip_pct_R"}, {"aggregate", "max"}};

json pareto_study(const json& driver, const json& objectives) {
  json s = testing::analytic_study(driver);
  s.erase("objective");
  s["objectives"] = objectives;
  return s;
}

json epsilon(int levels) {
  return {{"algorithm", "epsilon_constraint"},
          {"levels", levels},
          {"solver",
           {{"algorithm", "nlopt_cobyla"},
            {"max_evaluations", 300},
            {"ftol_rel", 1e-12},
            {"xtol_rel", 1e-10}}}};
}

json nsga2(int population, int generations) {
  return {{"algorithm", "pagmo_nsga2"},
          {"population", population},
          {"generations", generations},
          {"seed", 7}};
}

std::optional<double> bowl_1(const AnalyticPoint& p) {
  return (p.u - 1) * (p.u - 1) + (p.v - 1) * (p.v - 1);
}
std::optional<double> bowl_3(const AnalyticPoint& p) {
  return (p.u - 3) * (p.u - 3) + (p.v - 3) * (p.v - 3);
}

std::optional<double> zdt1_f1(const AnalyticPoint& p) { return p.u / 4; }
std::optional<double> zdt1_f2(const AnalyticPoint& p) {
  const double f1 = p.u / 4, g = 1 + 9 * (p.v / 4);
  return g * (1 - std::sqrt(f1 / g));
}

std::vector<std::vector<double>> front_objectives(const StudySummary& s) {
  std::vector<std::vector<double>> f;
  for (std::size_t i : s.pareto->front) f.push_back(s.history[i].objectives);
  return f;
}

/// 2-D hypervolume of a staircase, written out independently of
/// pareto_front.cpp: sort by f1, add each point's strip up to the previous f2.
double staircase_area(std::vector<std::vector<double>> pts, double r1, double r2) {
  std::sort(pts.begin(), pts.end());
  double area = 0, ceiling = r2;
  for (const auto& p : pts) {
    if (p[1] < ceiling) {
      area += (r1 - p[0]) * (ceiling - p[1]);
      ceiling = p[1];
    }
  }
  return area;
}

TEST_F(ParetoSolveTest, EpsilonConstraintFindsEveryLevelOfTheTwoBowls) {
  json doc = pareto_study(epsilon(7), {kDown, kUp});
  doc["pareto"] = {{"hypervolume_reference", {8.0, 8.0}}};
  StudyOptions o;
  o.runner = testing::analytic_runner(bowl_1, bowl_3);
  const Study study = load(doc);
  const StudySummary s = solve(study, o);
  ASSERT_TRUE(s.success()) << s.message;
  ASSERT_TRUE(s.pareto);
  // 2 anchors + 7 levels, each its own front design.
  ASSERT_EQ(s.pareto->front.size(), 9u) << pareto_report(study, s);
  // Every design on the front √f1 + √f2 = 2√2; the anchors at their
  // objective's minimum 0, as accurate as COBYLA's own stop (xtol_rel); the
  // levels where their constraint is active: f2 = k, f1 = (2√2 − √k)².
  const auto front = front_objectives(s);
  for (const auto& f : front) {
    EXPECT_NEAR(std::sqrt(f[0]) + std::sqrt(f[1]), 2 * std::sqrt(2.0), 1e-3);
  }
  EXPECT_NEAR(front.front()[0], 0.0, 1e-5);
  EXPECT_NEAR(front.back()[1], 0.0, 1e-5);
  std::vector<std::vector<double>> expected{front.front()};
  for (int k = 7; k >= 1; --k) {
    expected.push_back({std::pow(2 * std::sqrt(2.0) - std::sqrt(k), 2), double(k)});
    const auto& f = front[8 - k];
    EXPECT_NEAR(f[0], expected.back()[0], 1e-4) << "P" << 9 - k;
    EXPECT_NEAR(f[1], expected.back()[1], 1e-4) << "P" << 9 - k;
  }
  expected.push_back(front.back());
  EXPECT_NEAR(s.pareto->hypervolume, staircase_area(expected, 8, 8), 1e-3);
  EXPECT_TRUE(s.pareto->reference_given);
  // The knee is the design farthest below the line through the extremes
  // f1 + f2 = 8: the least f1 + f2 of the levels, 4 at (2, 2) (P7), and the
  // summary's best design is the knee.
  ASSERT_TRUE(s.pareto->knee);
  EXPECT_EQ(*s.pareto->knee, 6u);
  EXPECT_EQ(*s.best, s.pareto->front[6]);
  EXPECT_NEAR(s.history[*s.best].x[0], 2.0, 1e-3);
  // Two anchors, their tie-breaks and seven levels, within their budget.
  EXPECT_EQ(s.pareto->subproblems.size(), 11u);
  EXPECT_EQ(study.driver.max_evaluations, (2 * 2 + 7) * 300);
  EXPECT_LE(s.driver_evaluations, study.driver.max_evaluations);
  for (const ParetoSubproblem& p : s.pareto->subproblems) {
    EXPECT_EQ(p.termination, DriverTermination::kConverged) << p.message;
  }
}

TEST_F(ParetoSolveTest, EpsilonConstraintOnZdt1LiesOnItsFront) {
  StudyOptions o;
  o.runner = testing::analytic_runner(zdt1_f1, zdt1_f2);
  json doc = pareto_study(epsilon(9), {kDown, kUp});
  doc["pareto"] = {{"hypervolume_reference", {1.0, 1.0}}};
  const Study study = load(doc);
  const StudySummary s = solve(study, o);
  ASSERT_TRUE(s.success()) << s.message;
  ASSERT_EQ(s.pareto->front.size(), 11u) << pareto_report(study, s);
  for (const auto& f : front_objectives(s)) {
    EXPECT_NEAR(f[1], 1 - std::sqrt(f[0]), 1e-4);
  }
  // Eleven points evenly spaced in f2 on a convex front: within 10 % of the
  // continuous front's 2/3.
  EXPECT_GT(s.pareto->hypervolume, 0.9 * 2.0 / 3.0);
  EXPECT_LT(s.pareto->hypervolume, 2.0 / 3.0);
}

TEST_F(ParetoSolveTest, Nsga2ApproachesTheZdt1Front) {
  StudyOptions o;
  o.runner = testing::analytic_runner(zdt1_f1, zdt1_f2);
  o.threads = 2;
  json doc = pareto_study(nsga2(40, 60), {kDown, kUp});
  doc["pareto"] = {{"hypervolume_reference", {1.0, 1.0}}};
  const StudySummary s = solve(load(doc), o);
  ASSERT_TRUE(s.success()) << s.message;
  EXPECT_EQ(s.pareto->generations, 60);
  EXPECT_EQ(s.driver_evaluations, 40 * 61);
  ASSERT_GE(s.pareto->front.size(), 20u);
  std::vector<std::vector<double>> truth;
  for (int k = 0; k <= 200; ++k) {
    const double f1 = k / 200.0;
    truth.push_back({f1, 1 - std::sqrt(f1)});
  }
  // NSGA-II is not exact: every front design within 0.02 of the true front
  // in f2, a spread front (IGD < 0.02) and 95 % of the hypervolume.
  for (const auto& f : front_objectives(s)) EXPECT_LT(f[1] - (1 - std::sqrt(f[0])), 0.02);
  EXPECT_LT(igd(front_objectives(s), truth), 0.02);
  EXPECT_GT(s.pareto->hypervolume, 0.95 * 2.0 / 3.0);
}

TEST_F(ParetoSolveTest, Nsga2ApproachesTheTwoBowlsFront) {
  StudyOptions o;
  o.runner = testing::analytic_runner(bowl_1, bowl_3);
  json doc = pareto_study(nsga2(40, 60), {kDown, kUp});
  doc["pareto"] = {{"hypervolume_reference", {8.0, 8.0}}};
  const StudySummary s = solve(load(doc), o);
  ASSERT_TRUE(s.success()) << s.message;
  ASSERT_GE(s.pareto->front.size(), 20u);
  std::vector<std::vector<double>> truth;
  for (int k = 0; k <= 4000; ++k) {   // 0.003 apart: the sampling adds < 0.002
    const double t = 2.0 * k / 4000;  // u = v = 1 + t
    truth.push_back({2 * t * t, 2 * (2 - t) * (2 - t)});
  }
  // The ZDT1 test's IGD bound scaled to this front's range 8 (0.16), and 95 %
  // of its hypervolume 160/3 to (8, 8).
  EXPECT_LT(igd(front_objectives(s), truth), 0.16);
  EXPECT_GT(s.pareto->hypervolume, 0.95 * 160.0 / 3.0);
}

TEST_F(ParetoSolveTest, Nsga2IsReproducibleForItsSeedAndKeepsInfeasibleDesignsOffTheFront) {
  StudyOptions o;
  o.runner = testing::analytic_runner(bowl_1, bowl_3);
  json doc = pareto_study(nsga2(16, 10), {kDown, kUp});
  // f1 ≤ 2 cuts the front's segment at u = v = 2: designs beyond are infeasible.
  doc["constraints_on_metrics"] = {
      {{"metric", "max_down_tip_pct_R"}, {"aggregate", "max"}, {"at_most", 2.0}}};
  const Study study = load(doc);
  const StudySummary a = solve(study, o), b = solve(study, o);
  ASSERT_TRUE(a.success()) << a.message;
  EXPECT_EQ(front_objectives(a), front_objectives(b));
  for (std::size_t i : a.pareto->front) {
    EXPECT_TRUE(a.values[i].feasible());
    EXPECT_LE(a.history[i].objectives[0], 2.0 * (1 + 1e-9));
  }
}

TEST_F(ParetoSolveTest, NoFeasibleDesignIsAFailureWithNoFrontAndNoOptimum) {
  StudyOptions o;
  o.runner = testing::analytic_runner(bowl_1, bowl_3);
  for (const json& driver : {epsilon(2), nsga2(8, 2)}) {
    json doc = pareto_study(driver, {kDown, kUp});
    // f1 ≥ 0 everywhere: f1 ≤ −1 cannot be met, not even by the baseline.
    doc["constraints_on_metrics"] = {
        {{"metric", "max_down_tip_pct_R"}, {"aggregate", "max"}, {"at_most", -1.0}}};
    const StudySummary s = solve(load(doc), o);
    EXPECT_FALSE(s.success()) << driver["algorithm"];
    EXPECT_EQ(s.termination, DriverTermination::kSolverFailure) << driver["algorithm"];
    EXPECT_FALSE(s.best) << driver["algorithm"];
    ASSERT_TRUE(s.pareto);
    EXPECT_TRUE(s.pareto->front.empty());
    EXPECT_FALSE(s.pareto->knee);
  }
}

TEST_F(ParetoSolveTest, ADesignVariableObjectiveTradesAgainstAMetric) {
  // f1 = (4 − u)² + (v − 1)², f2 = u: the front is f1 = (4 − f2)² at v = 1.
  StudyOptions o;
  o.runner = testing::analytic_runner([](const AnalyticPoint& p) -> std::optional<double> {
    return (4 - p.u) * (4 - p.u) + (p.v - 1) * (p.v - 1);
  });
  const StudySummary s =
      solve(load(pareto_study(epsilon(7),
                              {kDown, {{"aggregate", "design_variable"}, {"variable", "u"}}})),
            o);
  ASSERT_TRUE(s.success()) << s.message;
  // The anchor of f1 (u = 4), levels u ≤ 0.5 k for k = 1 … 7, and the lower bound u = 0 is
  // not an anchor (a variable objective has none): 8 designs.
  ASSERT_EQ(s.pareto->front.size(), 8u);
  for (const auto& f : front_objectives(s)) {
    EXPECT_NEAR(f[0], (4 - f[1]) * (4 - f[1]), 1e-4);
    // On its level, within the feasibility tolerance (1e-6 of the variable's scale 4).
    EXPECT_NEAR(f[1] - 0.5 * std::round(2 * f[1]), 0.0, 4e-6) << f[1];
  }
}

TEST_F(ParetoSolveTest, ThreeObjectivesStayInTheParetoSet) {
  // f1 = |p − (1, 1)|², f2 = |p − (3, 1)|², f3 = v: the Pareto set is
  // u ∈ [1, 3], v ∈ [0, 1] (a non-negative combination of the gradients vanishes there only).
  StudyOptions o;
  o.runner = testing::analytic_runner(bowl_1, [](const AnalyticPoint& p) -> std::optional<double> {
    return (p.u - 3) * (p.u - 3) + (p.v - 1) * (p.v - 1);
  });
  const json objectives = {kDown, kUp, {{"aggregate", "design_variable"}, {"variable", "v"}}};
  json doc = pareto_study(epsilon(3), objectives);
  doc["pareto"] = {{"hypervolume_reference", {8.0, 8.0, 1.0}}};
  const StudySummary eps = solve(load(doc), o);
  ASSERT_TRUE(eps.success()) << eps.message;
  // 2 anchors and 3 × 3 levels; a level whose bounds the others' designs already meet may
  // repeat one, so at least the anchors and one row.
  ASSERT_GE(eps.pareto->front.size(), 5u);
  for (std::size_t i : eps.pareto->front) {
    const std::vector<double>& x = eps.history[i].x;
    EXPECT_GE(x[0], 1 - 1e-3);
    EXPECT_LE(x[0], 3 + 1e-3);
    EXPECT_LE(x[1], 1 + 1e-3);
  }
  // NSGA-II's final population approaches the set without reaching it: its
  // front dominates at least as much as the ε-constraint grid's.
  doc["driver"] = nsga2(40, 60);
  const StudySummary ga = solve(load(doc), o);
  ASSERT_TRUE(ga.success()) << ga.message;
  EXPECT_GT(ga.pareto->hypervolume, 0.98 * eps.pareto->hypervolume);
}

TEST_F(ParetoSolveTest, SchemaRefusesInconsistentObjectives) {
  auto error_of = [&](const json& doc) {
    try {
      load(doc);
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string("(loaded)");
  };
  json both = pareto_study(epsilon(3), {kDown, kUp});
  both["objective"] = kDown;
  EXPECT_NE(error_of(both).find("exactly one of"), std::string::npos) << error_of(both);

  json single_driver =
      pareto_study({{"algorithm", "nlopt_cobyla"}, {"max_evaluations", 10}}, {kDown, kUp});
  EXPECT_NE(error_of(single_driver).find("/objectives"), std::string::npos)
      << error_of(single_driver);

  json pareto_driver_one_objective = testing::analytic_study(epsilon(3));
  EXPECT_NE(error_of(pareto_driver_one_objective).find("/driver"), std::string::npos)
      << error_of(pareto_driver_one_objective);

  json variable_first =
      pareto_study(epsilon(3), {{{"aggregate", "design_variable"}, {"variable", "u"}}, kDown});
  EXPECT_NE(error_of(variable_first).find("/objectives/0"), std::string::npos)
      << error_of(variable_first);

  json unknown_variable =
      pareto_study(epsilon(3), {kDown, {{"aggregate", "design_variable"}, {"variable", "w"}}});
  EXPECT_NE(error_of(unknown_variable).find("/objectives/1/variable"), std::string::npos)
      << error_of(unknown_variable);

  json bad_reference = pareto_study(epsilon(3), {kDown, kUp});
  bad_reference["pareto"] = {{"hypervolume_reference", {1.0, 2.0, 3.0}}};
  EXPECT_NE(error_of(bad_reference).find("/pareto/hypervolume_reference"), std::string::npos)
      << error_of(bad_reference);

  json odd_population = pareto_study(nsga2(10, 3), {kDown, kUp});
  EXPECT_NE(error_of(odd_population).find("/driver/population"), std::string::npos)
      << error_of(odd_population);
}

}  // namespace
}  // namespace bladesail::optim
