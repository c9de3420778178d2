// The run-time hooks of a transient (SolverOptions::progress and ::cancel):
// the phases reported for a plain engagement, a periodic start and a
// torque-driven run, with fractions that only grow and reach the end; a
// cancel token stops the run after the current step as a failed,
// "interrupted" run.
#include <atomic>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "analysis/simulate.hpp"

namespace bladesail::analysis {
namespace {

const std::string kExamples = std::string(BLADESAIL_SOURCE_DIR) + "/studies/examples/";

using Reports = std::vector<std::pair<std::string, double>>;

Result run_reporting(const std::string& example, Reports& reports) {
  LoadedCase lc = load_case(kExamples + example);
  lc.solver.progress = [&reports](const std::string& phase, double fraction) {
    reports.emplace_back(phase, fraction);
  };
  return simulate(lc.rotor, lc.c, lc.solver);
}

/// The fractions reported for `phase`, in order.
std::vector<double> fractions(const Reports& reports, const std::string& phase) {
  std::vector<double> out;
  for (const auto& [p, f] : reports) {
    if (p == phase) out.push_back(f);
  }
  return out;
}

void expect_growing_to_the_end(const std::vector<double>& f, double last_row_gap) {
  ASSERT_FALSE(f.empty());
  for (std::size_t i = 1; i < f.size(); ++i) ASSERT_GE(f[i], f[i - 1]) << i;
  EXPECT_GE(f.front(), 0.0);
  EXPECT_LE(f.back(), 1.0 + 1e-12);
  EXPECT_GE(f.back(), 1.0 - last_row_gap);
}

TEST(RunHooks, EngagementReportsItsTransientToTheEnd) {
  Reports reports;
  const Result r = run_reporting("h46_engage_linear.json", reports);
  ASSERT_TRUE(r.ok) << r.failure;
  for (const auto& [phase, f] : reports) ASSERT_EQ(phase, "transient");
  // Reported at every history row (50 Hz over the 26 s run): the last row
  // lies within one row spacing of the end.
  expect_growing_to_the_end(fractions(reports, "transient"), 1.0 / (50.0 * 26.0));
}

TEST(RunHooks, PeriodicStartCountsItsRevolutionsThenTheTransient) {
  Reports reports;
  const Result r = run_reporting("h46_disengage_step.json", reports);
  ASSERT_TRUE(r.ok) << r.failure;
  ASSERT_GE(r.start.revolutions, 1);
  int revolution = 0;
  std::size_t k = 0;
  for (; k < reports.size() && reports[k].first != "transient"; ++k) {
    EXPECT_EQ(reports[k].first, "periodic start, revolution " + std::to_string(++revolution));
    EXPECT_LT(reports[k].second, 0.0);  // no fraction: the revolutions needed are not known
  }
  EXPECT_GE(revolution, 1);
  EXPECT_LE(revolution, r.start.revolutions);  // the first blade's, at most the largest
  for (; k < reports.size(); ++k) ASSERT_EQ(reports[k].first, "transient");
}

TEST(RunHooks, TorqueDrivenRunReportsEachRotorSpeedIteration) {
  Reports reports;
  const Result r = run_reporting("h46_engage_torque.json", reports);
  ASSERT_TRUE(r.ok) << r.failure;
  ASSERT_TRUE(r.coupling.has_value());
  ASSERT_GE(r.coupling->iterations, 2);
  for (int i = 1; i <= r.coupling->iterations; ++i) {
    const std::vector<double> f =
        fractions(reports, "rotor-speed iteration " + std::to_string(i) + ", transient");
    ASSERT_FALSE(f.empty()) << "iteration " << i;
    for (std::size_t j = 1; j < f.size(); ++j) ASSERT_GE(f[j], f[j - 1]);
  }
  EXPECT_TRUE(fractions(reports, "rotor-speed iteration " +
                                     std::to_string(r.coupling->iterations + 1) + ", transient")
                  .empty());
}

TEST(RunHooks, CancelStopsAfterTheCurrentStepAsAnInterruptedFailure) {
  for (const char* example : {"h46_engage_linear.json", "gimbal_engage_lqr.json"}) {
    LoadedCase lc = load_case(kExamples + example);
    std::atomic<bool> cancel{false};
    const double at_s = 0.4 * lc.c.operation.duration_s;
    lc.solver.cancel = &cancel;
    lc.solver.progress = [&](const std::string&, double fraction) {
      if (fraction * lc.c.operation.duration_s >= at_s) cancel = true;
    };
    const Result r = simulate(lc.rotor, lc.c, lc.solver);
    EXPECT_FALSE(r.ok) << example;
    EXPECT_NE(r.failure.find("interrupted"), std::string::npos) << r.failure;
    // The token is read after every accepted step: the run stops within one
    // step (at most the driver's largest, plus a report interval of 1 %).
    EXPECT_GE(r.failure_time_s, at_s) << example;
    EXPECT_LE(r.failure_time_s,
              at_s + lc.solver.driver.max_time_step_s + 0.01 * lc.c.operation.duration_s)
        << example;
  }
}

}  // namespace
}  // namespace bladesail::analysis
