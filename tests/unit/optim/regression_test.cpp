// Regression of optimal settings (optim/regression.hpp) on closed-form
// "transients" (analytic_runner.hpp): the tolerance rule on hand-made values
// (NaN and inf included), a regression whose stored baseline is the known
// optimum passes, a perturbed stored value fails in its row only, a study
// that spends its budget fails with its reason, a baseline of another
// algorithm or seed is refused without running, the names are checked at
// load, and --update's baseline round-trips with the rest of the file kept.
#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "support/scratch_dir.hpp"

#include "analytic_runner.hpp"
#include "core/error.hpp"
#include "core/version.hpp"
#include "optim/regression.hpp"

namespace bladesail::optim {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using nlohmann::ordered_json;
using testing::AnalyticPoint;

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(ToleranceRule, RelativeToTheStoredValuePlusAFractionOfTheRange) {
  const Tolerance t{0.01, 0.1};
  // 0.01 × |2| + 0.1 × 4 = 0.42.
  EXPECT_DOUBLE_EQ(allowed_difference(t, 2.0, 4.0), 0.42);
  EXPECT_DOUBLE_EQ(allowed_difference(t, -2.0, 4.0), 0.42);
  EXPECT_TRUE(within_tolerance(2.41, 2.0, t, 4.0));
  EXPECT_TRUE(within_tolerance(1.59, 2.0, t, 4.0));
  EXPECT_FALSE(within_tolerance(2.43, 2.0, t, 4.0));
  EXPECT_FALSE(within_tolerance(1.57, 2.0, t, 4.0));
  EXPECT_TRUE(within_tolerance(-2.41, -2.0, t, 4.0));
  EXPECT_FALSE(within_tolerance(2.0, -2.0, t, 4.0));
  // A zero range leaves the relative part; zero tolerances demand equality.
  EXPECT_TRUE(within_tolerance(2.019, 2.0, t, 0.0));
  EXPECT_FALSE(within_tolerance(2.021, 2.0, t, 0.0));
  EXPECT_TRUE(within_tolerance(1.5, 1.5, Tolerance{0.0, 0.0}, 1.0));
  EXPECT_FALSE(within_tolerance(std::nextafter(1.5, 2.0), 1.5, Tolerance{0.0, 0.0}, 1.0));
}

TEST(ToleranceRule, TheBoundaryItselfPassesAndTheNextDoubleBeyondFails) {
  // Exactly representable: 0.5 × |2| + 0.25 × 4 = 2, so [0, 4] passes.
  const Tolerance t{0.5, 0.25};
  EXPECT_EQ(allowed_difference(t, 2.0, 4.0), 2.0);
  EXPECT_TRUE(within_tolerance(4.0, 2.0, t, 4.0));
  EXPECT_FALSE(within_tolerance(std::nextafter(4.0, 5.0), 2.0, t, 4.0));
  EXPECT_TRUE(within_tolerance(0.0, 2.0, t, 4.0));
  EXPECT_FALSE(within_tolerance(-1e-15, 2.0, t, 4.0));  // |−1e-15 − 2| rounds above 2
  // The range's sign does not matter (a caller's upper − lower is never negative).
  EXPECT_EQ(allowed_difference(t, 2.0, -4.0), 2.0);
}

TEST(ToleranceRule, NanAndInfinityAlwaysFail) {
  const Tolerance wide{1e6, 1e6};
  EXPECT_FALSE(within_tolerance(kNan, 1.0, wide, 1.0));
  EXPECT_FALSE(within_tolerance(1.0, kNan, wide, 1.0));
  EXPECT_FALSE(within_tolerance(1.0, 1.0, wide, kNan));
  EXPECT_FALSE(within_tolerance(kInf, 1.0, wide, 1.0));
  EXPECT_FALSE(within_tolerance(-kInf, 1.0, wide, 1.0));
  EXPECT_FALSE(within_tolerance(kInf, kInf, wide, 1.0));
  EXPECT_FALSE(within_tolerance(1.0, 1.0, wide, kInf));
  EXPECT_TRUE(std::isnan(allowed_difference(wide, kInf, 1.0)));
}

/// f = (u − 3)² + (v − 1)² + 0.5: minimum 0.5 at (3, 1); 2.5 at the baseline (2, 2).
std::optional<double> bowl(const AnalyticPoint& p) {
  return (p.u - 3.0) * (p.u - 3.0) + (p.v - 1.0) * (p.v - 1.0) + 0.5;
}

json cobyla(long budget = 400) {
  return {{"algorithm", "nlopt_cobyla"},
          {"max_evaluations", budget},
          {"ftol_rel", 1e-12},
          {"xtol_rel", 1e-8}};
}

/// The known optimum of the bowl as a stored baseline (by hand, not by the code).
json known_baseline() {
  return {{"program_version", "0.0.1"},
          {"algorithm", "nlopt_cobyla"},
          {"seed", 1},
          {"termination", "converged"},
          {"objective", 0.5},
          {"objective_range", 2.0},
          {"variables", {{"u", 3.0}, {"v", 1.0}}},
          {"recorded_utc", "2026-12-19T00:00:00Z"}};
}

class RegressionTest : public bladesail::testing::ScratchDirTest {
 protected:
  /// DIR/studies/bowl.study.json and DIR/bowl.json referring to it.
  fs::path write(const json& baseline, const json& driver = cobyla(),
                 const json& edits = json::object()) {
    fs::create_directories(dir_ / "studies");
    std::ofstream(dir_ / "studies/bowl.study.json") << testing::analytic_study(driver).dump(2);
    // Key order kept as written (not sorted), to see --update keep it.
    ordered_json r{
        {"kind", "regression"},
        {"name", "bowl"},
        {"description", "the analytic bowl"},
        {"study", "studies/bowl.study.json"},
        {"tolerances", {{"per_variable", {{"u", {{"rel", 0.0}, {"abs_over_range", 0.01}}}}}}}};
    if (!baseline.is_null()) r["baseline"] = ordered_json::parse(baseline.dump());
    r.merge_patch(ordered_json::parse(edits.dump()));
    std::ofstream(dir_ / "bowl.json") << r.dump(2);
    return dir_ / "bowl.json";
  }

  StudyOptions options() {
    StudyOptions o;
    o.runner = testing::analytic_runner(bowl, {}, &runs_);
    return o;
  }

  std::atomic<long> runs_{0};
};

TEST_F(RegressionTest, TheKnownOptimumAsBaselinePasses) {
  const RegressionRun run = run_regression(load_regression(write(known_baseline())), options());
  ASSERT_TRUE(run.summary.has_value());
  EXPECT_EQ(run.summary->termination, DriverTermination::kConverged);
  const RegressionResult& r = run.result;
  EXPECT_TRUE(r.passed) << r.reason;
  EXPECT_EQ(r.reason, "");
  EXPECT_EQ(r.termination, "converged");
  ASSERT_EQ(r.rows.size(), 3u);
  EXPECT_EQ(r.rows[0].quantity, "u");
  EXPECT_EQ(r.rows[1].quantity, "v");
  EXPECT_EQ(r.rows[2].quantity, "objective");
  // u: per_variable 0 × 3 + 0.01 × 4; v: the defaults 0.001 × 1 + 0.01 × 4;
  // objective: 0.001 × 0.5 + 0.01 × 2.
  EXPECT_DOUBLE_EQ(r.rows[0].tolerance, 0.04);
  EXPECT_DOUBLE_EQ(r.rows[1].tolerance, 0.041);
  EXPECT_DOUBLE_EQ(r.rows[2].tolerance, 0.0205);
  for (const RegressionRow& row : r.rows) EXPECT_TRUE(row.pass) << row.quantity;
  EXPECT_NEAR(r.rows[0].now, 3.0, 1e-4);
  EXPECT_NEAR(r.rows[1].now, 1.0, 1e-4);
  EXPECT_NEAR(r.rows[2].now, 0.5, 1e-8);
}

TEST_F(RegressionTest, APerturbedStoredValueFailsItsRowOnly) {
  json b = known_baseline();
  b["variables"]["v"] = 1.05;  // 0.05 from the optimum, tolerance 0.001 × 1.05 + 0.04
  const RegressionResult r = run_regression(load_regression(write(b)), options()).result;
  EXPECT_FALSE(r.passed);
  EXPECT_EQ(r.reason, "out of tolerance: v");
  ASSERT_EQ(r.rows.size(), 3u);
  EXPECT_TRUE(r.rows[0].pass);
  EXPECT_FALSE(r.rows[1].pass);
  EXPECT_EQ(r.rows[1].stored, 1.05);
  EXPECT_DOUBLE_EQ(r.rows[1].tolerance, 0.001 * 1.05 + 0.04);
  EXPECT_TRUE(r.rows[2].pass);
}

TEST_F(RegressionTest, APerturbedObjectiveFailsTheObjectiveRow) {
  json b = known_baseline();
  b["objective"] = 0.53;  // tolerance 0.001 × 0.53 + 0.01 × 2 = 0.02053 < 0.03
  const RegressionResult r = run_regression(load_regression(write(b)), options()).result;
  EXPECT_FALSE(r.passed);
  EXPECT_EQ(r.reason, "out of tolerance: objective");
  EXPECT_TRUE(r.rows[0].pass);
  EXPECT_TRUE(r.rows[1].pass);
  EXPECT_FALSE(r.rows[2].pass);
}

TEST_F(RegressionTest, AStudyThatSpendsItsBudgetFailsWithItsReason) {
  // Three design points cannot meet xtol_rel 1e-8: the budget ends the run.
  const RegressionRun run =
      run_regression(load_regression(write(known_baseline(), cobyla(3))), options());
  ASSERT_TRUE(run.summary.has_value());
  EXPECT_EQ(run.summary->termination, DriverTermination::kMaxEvaluations);
  EXPECT_TRUE(run.summary->success());  // the study itself calls a spent budget a success
  const RegressionResult& r = run.result;
  EXPECT_FALSE(r.passed);
  EXPECT_EQ(r.termination, "max_evaluations");
  EXPECT_NE(r.reason.find("did not converge: termination max_evaluations"), std::string::npos)
      << r.reason;
  EXPECT_EQ(r.rows.size(), 3u);  // still shown
  EXPECT_FALSE(not_converged_reason(*run.summary).empty());
}

TEST_F(RegressionTest, ABaselineOfAnotherAlgorithmOrSeedIsRefusedWithoutRunning) {
  json b = known_baseline();
  b["algorithm"] = "nlopt_bobyqa";
  RegressionRun run = run_regression(load_regression(write(b)), options());
  EXPECT_FALSE(run.summary.has_value());
  EXPECT_FALSE(run.result.passed);
  EXPECT_NE(run.result.reason.find("the baseline is from another setting: recorded with "
                                   "algorithm nlopt_bobyqa and seed 1, the study now has "
                                   "nlopt_cobyla and seed 1"),
            std::string::npos)
      << run.result.reason;
  b = known_baseline();
  b["seed"] = 7;
  run = run_regression(load_regression(write(b)), options());
  EXPECT_FALSE(run.result.passed);
  EXPECT_NE(run.result.reason.find("seed 7"), std::string::npos) << run.result.reason;
  EXPECT_EQ(runs_.load(), 0);
}

TEST_F(RegressionTest, WithoutABaselineItFailsAndSaysHowToRecordOne) {
  const RegressionRun run = run_regression(load_regression(write(nullptr)), options());
  EXPECT_FALSE(run.summary.has_value());
  EXPECT_FALSE(run.result.passed);
  EXPECT_NE(run.result.reason.find("bladesail regress --update"), std::string::npos);
  EXPECT_EQ(runs_.load(), 0);
}

/// The pointers of an InputError's issues, one per line.
std::string pointers(const InputError& e) {
  std::string out;
  for (const InputIssue& i : e.issues()) out += i.file + " " + i.pointer + "\n";
  return out;
}

TEST_F(RegressionTest, NamesThatAreNotTheStudysVariablesAreInputErrors) {
  json b = known_baseline();
  b["variables"] = {{"u", 3.0}, {"w", 1.0}};
  const fs::path file =
      write(b, cobyla(), {{"tolerances", {{"per_variable", {{"x", {{"rel", 0.1}}}}}}}});
  try {
    (void)load_regression(file);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    const std::string p = pointers(e);
    const std::string f = file.string();
    EXPECT_NE(p.find(f + " /tolerances/per_variable/x\n"), std::string::npos) << p;
    EXPECT_NE(p.find(f + " /baseline/variables/w\n"), std::string::npos) << p;
    EXPECT_NE(p.find(f + " /baseline/variables\n"), std::string::npos) << p;  // v is missing
    EXPECT_EQ(e.issues().size(), 3u) << p;
  }
  // --update replaces the baseline: only the tolerances' name is still an error.
  try {
    (void)load_regression(file, false);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(pointers(e), file.string() + " /tolerances/per_variable/x\n");
  }
}

TEST_F(RegressionTest, AParetoStudyIsRefusedAtItsStudyPointer) {
  const fs::path file = write(known_baseline());
  json study = testing::analytic_study({{"algorithm", "pagmo_nsga2"}});
  study.erase("objective");
  study["objectives"] = {{{"metric", "max_down_tip_pct_R"}, {"aggregate", "max"}},
                         {{"aggregate", "design_variable"}, {"variable", "u"}}};
  std::ofstream(dir_ / "studies/bowl.study.json") << study.dump(2);
  try {
    (void)load_regression(file);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(pointers(e), file.string() + " /study\n");
    EXPECT_NE(std::string(e.what()).find("Pareto"), std::string::npos) << e.what();
  }
}

TEST_F(RegressionTest, TheSchemaRefusesBadValuesWithTheirPointers) {
  json b = known_baseline();
  b["termination"] = "max_evaluations";
  b["objective_range"] = -1.0;
  const fs::path file = write(b, cobyla(), {{"tolerances", {{"objective", {{"rel", -0.1}}}}}});
  try {
    (void)load_regression(file);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    const std::string p = pointers(e);
    EXPECT_NE(p.find("/baseline/termination"), std::string::npos) << p;
    EXPECT_NE(p.find("/baseline/objective_range"), std::string::npos) << p;
    EXPECT_NE(p.find("/tolerances/objective/rel"), std::string::npos) << p;
  }
}

TEST_F(RegressionTest, AnUpdatedBaselineRoundTripsAndKeepsTheRestOfTheFile) {
  const fs::path file = write(nullptr);
  const ordered_json before = ordered_json::parse(bladesail::testing::read_text(file));
  const Regression r = load_regression(file, false);
  const StudySummary s = solve(r.study, options());
  ASSERT_EQ(not_converged_reason(s), "");
  const RegressionBaseline b = new_baseline(r.study, s, "2026-12-19T12:00:00Z");
  EXPECT_EQ(b.program_version, program_version());
  EXPECT_EQ(b.algorithm, "nlopt_cobyla");
  EXPECT_EQ(b.seed, 1u);
  EXPECT_EQ(b.termination, "converged");
  EXPECT_NEAR(b.variables.at("u"), 3.0, 1e-4);
  EXPECT_NEAR(b.variables.at("v"), 1.0, 1e-4);
  EXPECT_NEAR(b.objective, 0.5, 1e-8);
  // The baseline design (2, 2) has 2.5: the range is what the study gained.
  EXPECT_NEAR(b.objective_range, 2.0, 1e-8);
  const std::vector<BaselineChange> changes = baseline_changes(r, b);
  ASSERT_EQ(changes.size(), 3u);
  EXPECT_FALSE(changes[0].old.has_value());
  EXPECT_EQ(changes[2].quantity, "objective");
  write_regression(r, b);

  const ordered_json after = ordered_json::parse(bladesail::testing::read_text(file));
  ordered_json rest = after;
  rest.erase("baseline");
  EXPECT_EQ(rest, before);                                       // every other block, in its order
  EXPECT_EQ(after.begin().key(), "kind");                        // key order kept
  EXPECT_EQ(after["baseline"]["variables"].begin().key(), "u");  // the study's order
  const RegressionRun rerun = run_regression(load_regression(file), options());
  EXPECT_TRUE(rerun.result.passed) << rerun.result.reason;
  for (const RegressionRow& row : rerun.result.rows) {
    EXPECT_EQ(row.now, row.stored) << row.quantity;  // deterministic: the same numbers
  }
  // A second update changes nothing but the date.
  const std::vector<BaselineChange> again =
      baseline_changes(load_regression(file), new_baseline(r.study, *rerun.summary, "later"));
  for (const BaselineChange& c : again) EXPECT_EQ(c.old, c.now) << c.quantity;
}

/// A finished study by hand: the baseline (2, 2) with 2.5, then `best` at (3, 1).
StudySummary summary_by_hand(DriverTermination termination, double best, double violation = 0.0) {
  StudySummary s;
  s.termination = termination;
  s.message = "the driver's words";
  PointEvaluation base, opt;
  base.x = {2.0, 2.0};
  base.objective = 2.5;
  opt.x = {3.0, 1.0};
  opt.objective = best;
  s.history = {base, opt};
  PointValue vb, vo;
  vb.terms = {2.5};
  vo.terms = {best};
  vo.constraints = {violation};
  vb.constraints = {0.0};
  s.values = {vb, vo};
  s.best = 1;
  return s;
}

TEST_F(RegressionTest, ANanObjectiveFailsItsRowEvenWithHugeTolerances) {
  const Regression r = load_regression(
      write(known_baseline(), cobyla(),
            {{"tolerances", {{"objective", {{"rel", 1e6}, {"abs_over_range", 1e6}}}}}}));
  const RegressionResult nan = compare(r, summary_by_hand(DriverTermination::kConverged, kNan));
  EXPECT_FALSE(nan.passed);
  EXPECT_EQ(nan.reason, "out of tolerance: objective");
  ASSERT_EQ(nan.rows.size(), 3u);
  EXPECT_TRUE(nan.rows[0].pass);
  EXPECT_TRUE(nan.rows[1].pass);
  EXPECT_FALSE(nan.rows[2].pass);
  EXPECT_TRUE(result_json(nan)["rows"][2]["now"].is_null());
  // The same summary with the true value passes: the NaN alone failed it.
  EXPECT_TRUE(compare(r, summary_by_hand(DriverTermination::kConverged, 0.5)).passed);
}

TEST_F(RegressionTest, OnlyAConvergedOrCompletedStudyWithAFeasibleBestCanPass) {
  const Regression r = load_regression(write(known_baseline()));
  EXPECT_TRUE(compare(r, summary_by_hand(DriverTermination::kConverged, 0.5)).passed);
  EXPECT_TRUE(compare(r, summary_by_hand(DriverTermination::kCompleted, 0.5)).passed);
  const struct {
    DriverTermination termination;
    const char* reason;
  } failing[] = {
      {DriverTermination::kMaxEvaluations,
       "the study did not converge: termination max_evaluations (its budget was spent after 2 "
       "design points"},
      {DriverTermination::kMaxWallTime, "the study did not converge: termination max_wall_time"},
      {DriverTermination::kInterrupted,
       "the study failed: termination interrupted: the driver's words"},
      {DriverTermination::kEvaluationFailed,
       "the study failed: termination evaluation_failed: the driver's words"},
      {DriverTermination::kSolverFailure,
       "the study failed: termination solver_failure: the driver's words"},
  };
  for (const auto& f : failing) {
    const RegressionResult x = compare(r, summary_by_hand(f.termination, 0.5));
    EXPECT_FALSE(x.passed) << f.reason;
    EXPECT_EQ(x.reason.rfind(f.reason, 0), 0u) << x.reason;
    EXPECT_EQ(x.rows.size(), 3u);  // the numbers are still shown
    for (const RegressionRow& row : x.rows) EXPECT_TRUE(row.pass) << row.quantity;
  }
  // A violated constraint at the best design (0.5 beyond its limit) fails too.
  const RegressionResult infeasible =
      compare(r, summary_by_hand(DriverTermination::kConverged, 0.5, 0.5));
  EXPECT_FALSE(infeasible.passed);
  EXPECT_EQ(infeasible.reason.rfind("the best design is infeasible", 0), 0u) << infeasible.reason;
}

TEST(RegressionReport, NonFiniteValuesAreNullInJsonAndTextIsQuotedInCsv) {
  RegressionResult r;
  r.name = "a, \"b\"";
  r.file = "x.json";
  r.reason = "out of tolerance: objective";
  r.termination = "converged";
  r.rows = {{"u", 1.5, 1.25, 0.5, true}, {"objective", 2.0, kNan, kNan, false}};
  const json j = result_json(r);
  EXPECT_EQ(j["rows"][0]["now"], 1.25);
  EXPECT_TRUE(j["rows"][1]["now"].is_null());
  EXPECT_TRUE(j["rows"][1]["tolerance"].is_null());
  EXPECT_EQ(j["passed"], false);
  RegressionResult empty;
  empty.name = "c";
  empty.file = "y.json";
  empty.reason = "no baseline";
  EXPECT_EQ(results_csv({r, empty}),
            "regression,file,quantity,stored,now,tolerance,pass,regression_passed,reason\n"
            "\"a, \"\"b\"\"\",x.json,u,1.5,1.25,0.5,true,false,out of tolerance: objective\n"
            "\"a, \"\"b\"\"\",x.json,objective,2,nan,nan,false,false,out of tolerance: "
            "objective\n"
            "c,y.json,,,,,false,false,no baseline\n");
}

}  // namespace
}  // namespace bladesail::optim
