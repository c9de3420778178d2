// The study engine end to end (optim/solve.hpp) on closed-form "transients"
// (analytic_runner.hpp): known optima found through the pointer → patch →
// evaluator → recorder → driver path, metric and ordering constraints at
// their KKT points, the baseline-relative limit, every failure policy, the
// record's reuse, and cancellation followed by a resume to the same answer.
#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "support/scratch_dir.hpp"

#include "analytic_runner.hpp"
#include "optim/solve.hpp"
#include "optim/study.hpp"

namespace bladesail::optim {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::AnalyticPoint;

class SolveTest : public bladesail::testing::ScratchDirTest {
 protected:
  Study load(const json& doc) {
    const fs::path file = dir_ / "study.json";
    std::ofstream(file) << doc.dump(2);
    return load_study(file);
  }
};

json local(const std::string& algorithm, long budget = 400) {
  return {{"algorithm", algorithm},
          {"max_evaluations", budget},
          {"ftol_rel", 1e-12},
          {"xtol_rel", 1e-9}};
}

/// Rosenbrock with its minimum 0 at (u, v) = (3, 3), 1 at the baseline (2, 2).
std::optional<double> rosenbrock(const AnalyticPoint& p) {
  const double a = p.u - 2.0, b = p.v - 2.0;
  return (1.0 - a) * (1.0 - a) + 100.0 * (b - a * a) * (b - a * a);
}

const std::vector<double>& best_x(const StudySummary& s) { return s.history.at(*s.best).x; }

TEST_F(SolveTest, RosenbrockThroughThePointersReachesItsMinimum) {
  const Study study = load(testing::analytic_study(local("nlopt_bobyqa")));
  StudyOptions o;
  o.runner = testing::analytic_runner(rosenbrock);
  const StudySummary s = solve(study, o);
  ASSERT_TRUE(s.success()) << s.message;
  EXPECT_EQ(s.baseline().x, (std::vector<double>{2.0, 2.0}));
  EXPECT_DOUBLE_EQ(s.baseline().objective, 1.0);
  EXPECT_NEAR(best_x(s)[0], 3.0, 1e-3);
  EXPECT_NEAR(best_x(s)[1], 3.0, 2e-3);
  EXPECT_LT(s.history[*s.best].objective, 1e-6);
  EXPECT_LE(s.driver_evaluations, 400);
}

/// Two cases (initial azimuth 0 and 180 deg) pulling u towards 1 and 3: the
/// worst case is smallest at u = 2, v = 1, where both equal 1.
std::optional<double> two_wells(const AnalyticPoint& p) {
  const double c = p.azimuth_deg < 90.0 ? 1.0 : 3.0;
  return (p.u - c) * (p.u - c) + (p.v - 1.0) * (p.v - 1.0) + 0.0;
}

TEST_F(SolveTest, WorstCaseOptimumOfCobylaOnTheMaxAndIpoptOnTheEpigraphAgree) {
  const json cases = {{"initial_azimuths_deg", {0.0, 180.0}}};
  StudyOptions o;
  o.runner = testing::analytic_runner(two_wells);
  const StudySummary cobyla =
      solve(load(testing::analytic_study(local("nlopt_cobyla"), "max", cases)), o);
  const StudySummary ipopt = solve(load(testing::analytic_study({{"algorithm", "ipopt"},
                                                                 {"max_evaluations", 400},
                                                                 {"tol", 1e-8},
                                                                 {"fd_step_over_scale", 1e-6}},
                                                                "epigraph", cases)),
                                   o);
  for (const StudySummary* s : {&cobyla, &ipopt}) {
    ASSERT_TRUE(s->success()) << s->message;
    EXPECT_NEAR(best_x(*s)[0], 2.0, 1e-3);
    EXPECT_NEAR(best_x(*s)[1], 1.0, 1e-2);
    EXPECT_NEAR(s->history[*s->best].objective, 1.0, 1e-3);
  }
}

/// (u − 3)² + (v − 3)² with the "upward tip" u + v bounded: the KKT point of
/// u + v ≤ 3 is (1.5, 1.5), objective 4.5.
std::optional<double> bowl(const AnalyticPoint& p) {
  return (p.u - 3.0) * (p.u - 3.0) + (p.v - 3.0) * (p.v - 3.0);
}
std::optional<double> sum(const AnalyticPoint& p) { return p.u + p.v; }

TEST_F(SolveTest, MetricConstraintsAbsoluteAndBaselineRelativeMeetAtTheKktPoint) {
  StudyOptions o;
  o.runner = testing::analytic_runner(bowl, sum);
  for (const json& limit : {json{{"at_most", 3.0}}, json{{"at_most_times_baseline", 0.75}}}) {
    json doc = testing::analytic_study(local("nlopt_cobyla"));
    json c = {{"metric", "max_up_tip_pct_R"}, {"aggregate", "max"}};
    c.update(limit);
    doc["constraints_on_metrics"] = json::array({c});
    const StudySummary s = solve(load(doc), o);
    ASSERT_TRUE(s.success()) << s.message;
    EXPECT_DOUBLE_EQ(s.constraint_limits.at(0), 3.0);  // 0.75 × the baseline's 2 + 2
    EXPECT_NEAR(best_x(s)[0], 1.5, 1e-3);
    EXPECT_NEAR(best_x(s)[1], 1.5, 1e-3);
    EXPECT_NEAR(s.history[*s.best].objective, 4.5, 1e-3);
    EXPECT_LE(s.history[*s.best].constraint_values[0], 3.0 * (1.0 + kFeasibilityTolerance));
  }
}

TEST_F(SolveTest, OrderingConstraintBetweenVariablesHolds) {
  // v + 0.5 ≤ u with the bowl centred at (1, 3): the optimum is the
  // projection onto v = u − 0.5, (2.25, 1.75).
  json doc = testing::analytic_study(local("nlopt_cobyla"));
  doc["constraints"] = json::array({{{"less_equal", {"v", "u"}}, {"gap", 0.5}}});
  StudyOptions o;
  o.runner = testing::analytic_runner([](const AnalyticPoint& p) -> std::optional<double> {
    return (p.u - 1.0) * (p.u - 1.0) + (p.v - 3.0) * (p.v - 3.0);
  });
  const StudySummary s = solve(load(doc), o);
  ASSERT_TRUE(s.success()) << s.message;
  EXPECT_NEAR(best_x(s)[0], 2.25, 1e-3);
  EXPECT_NEAR(best_x(s)[1], 1.75, 1e-3);
}

// ------------------------------------------------------------ failure policies

/// The bowl centred at (3, 3), failing wherever u > 3.5.
std::optional<double> fails_at_large_u(const AnalyticPoint& p) {
  if (p.u > 3.5) return std::nullopt;
  return bowl(p);
}

json factorial(int levels) {
  return {{"algorithm", "doe_full_factorial"}, {"levels", levels}, {"max_evaluations", 100}};
}

TEST_F(SolveTest, AbortStopsAtTheFirstFailedDesignPointWithTheCaseAndReason) {
  StudyOptions o;
  o.runner = testing::analytic_runner(fails_at_large_u);
  const StudySummary s = solve(load(testing::analytic_study(factorial(3))), o);
  EXPECT_EQ(s.termination, DriverTermination::kEvaluationFailed);
  EXPECT_FALSE(s.success());
  EXPECT_NE(s.message.find("case base failed: analytic run made to fail"), std::string::npos)
      << s.message;
  EXPECT_FALSE(s.history.back().ok);
  EXPECT_GT(s.history.back().x[0], 3.5);
}

TEST_F(SolveTest, PenalizeGivesEveryMetricOfAFailedCaseThePenalty) {
  json doc = testing::analytic_study(factorial(3));
  doc["failure_policy"] = {{"action", "penalize"}, {"value", 1000.0}};
  StudyOptions o;
  o.runner = testing::analytic_runner(fails_at_large_u);
  const StudySummary s = solve(load(doc), o);
  ASSERT_TRUE(s.success()) << s.message;
  ASSERT_EQ(s.history.size(), 9u);  // 3 × 3 levels: u, v ∈ {0, 2, 4}
  int penalized = 0;
  for (const PointEvaluation& p : s.history) {
    if (p.x[0] > 3.5) {
      EXPECT_EQ(p.cases[0].status, CaseStatus::kPenalized);
      EXPECT_DOUBLE_EQ(p.objective, 1000.0);
      ++penalized;
    }
  }
  EXPECT_EQ(penalized, 3);
  EXPECT_EQ(best_x(s), (std::vector<double>{2.0, 2.0}));  // the true best of the rest
  EXPECT_EQ(s.statistics.failed_runs, 3);
}

TEST_F(SolveTest, SkipCaseLeavesTheFailedCaseOutOfTheAggregate) {
  json doc = testing::analytic_study(factorial(3), "max", {{"initial_azimuths_deg", {0.0, 180.0}}});
  doc["failure_policy"] = {{"action", "skip_case"}};
  StudyOptions o;
  // Case 180 deg fails everywhere; case 0 deg is the bowl.
  o.runner = testing::analytic_runner([](const AnalyticPoint& p) -> std::optional<double> {
    if (p.azimuth_deg > 90.0) return std::nullopt;
    return bowl(p);
  });
  const StudySummary s = solve(load(doc), o);
  ASSERT_TRUE(s.success()) << s.message;
  for (const PointEvaluation& p : s.history) {
    EXPECT_EQ(p.cases[1].status, CaseStatus::kSkipped);
    EXPECT_DOUBLE_EQ(p.objective, *bowl({p.x[0], p.x[1], 0.0, 0.0}));
  }
}

TEST_F(SolveTest, RetryWithHalvedStepsRecoversARunThatNeedsThem) {
  json doc = testing::analytic_study(factorial(2));
  doc["failure_policy"] = {{"action", "retry"}, {"retries", 2}};
  const Study study = load(doc);
  const double base_step = study.base_case["solver"]["azimuth_step_deg"].get<double>();
  std::atomic<long> runs{0};
  StudyOptions o;
  o.runner = testing::analytic_runner(
      [base_step](const AnalyticPoint& p) -> std::optional<double> {
        if (p.azimuth_step_deg > 0.3 * base_step) return std::nullopt;  // needs two halvings
        return bowl(p);
      },
      {}, &runs);
  const StudySummary s = solve(study, o);
  ASSERT_TRUE(s.success()) << s.message;
  for (const PointEvaluation& p : s.history) {
    EXPECT_EQ(p.cases[0].status, CaseStatus::kCompleted);
    EXPECT_EQ(p.cases[0].attempts, 3);
  }
  EXPECT_EQ(runs.load(), 3 * static_cast<long>(s.history.size()));
  EXPECT_EQ(s.statistics.failed_runs, 2 * static_cast<long>(s.history.size()));
}

// ------------------------------------------------------------ the record

TEST_F(SolveTest, ARecordedStudyRerunsWithoutComputingAnything) {
  const Study study = load(testing::analytic_study(local("nlopt_cobyla", 60)));
  std::atomic<long> runs{0};
  StudyOptions o;
  o.runner = testing::analytic_runner(rosenbrock, {}, &runs);
  o.record = dir_ / "study.sqlite";
  const StudySummary first = solve(study, o);
  const long first_runs = runs.load();
  ASSERT_GT(first_runs, 10);
  EXPECT_EQ(first.statistics.case_runs, first_runs);
  const StudySummary second = solve(study, o);
  EXPECT_EQ(runs.load(), first_runs);  // nothing recomputed
  EXPECT_EQ(second.statistics.case_runs, 0);
  EXPECT_EQ(second.statistics.reused_runs, first_runs);
  ASSERT_EQ(second.history.size(), first.history.size());
  for (std::size_t i = 0; i < first.history.size(); ++i) {
    EXPECT_EQ(second.history[i].x, first.history[i].x);
    EXPECT_EQ(second.history[i].objective, first.history[i].objective);
  }
  EXPECT_EQ(second.best, first.best);
  EXPECT_EQ(second.termination, first.termination);
}

TEST_F(SolveTest, AnInterruptedStudyResumesToTheUninterruptedAnswer) {
  const Study study = load(testing::analytic_study(local("nlopt_cobyla", 80)));
  StudyOptions plain;
  plain.runner = testing::analytic_runner(rosenbrock);
  const StudySummary reference = solve(study, plain);

  std::atomic<bool> cancel{false};
  std::atomic<long> runs{0};
  StudyOptions o;
  o.record = dir_ / "study.sqlite";
  o.cancel = &cancel;
  o.runner = testing::analytic_runner(
      [&](const AnalyticPoint& p) {
        if (runs.load() >= 17) cancel = true;  // Ctrl-C after the 17th run
        return rosenbrock(p);
      },
      {}, &runs);
  const StudySummary stopped = solve(study, o);
  EXPECT_EQ(stopped.termination, DriverTermination::kInterrupted);
  EXPECT_FALSE(stopped.success());
  EXPECT_LT(stopped.history.size(), reference.history.size());

  cancel = false;
  runs = 0;
  o.runner = testing::analytic_runner(rosenbrock, {}, &runs);
  const StudySummary resumed = solve(study, o);
  ASSERT_EQ(resumed.history.size(), reference.history.size());
  EXPECT_EQ(best_x(resumed), best_x(reference));
  EXPECT_EQ(resumed.termination, reference.termination);
  // Only what the interrupted run had not finished was computed.
  EXPECT_EQ(runs.load() + stopped.statistics.case_runs,
            static_cast<long>(reference.history.size()));
}

}  // namespace
}  // namespace bladesail::optim
