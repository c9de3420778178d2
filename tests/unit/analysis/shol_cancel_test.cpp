// The SHOL search's cancellation token and resumption through the evaluator
// seam (synthetic response, no simulation): a cancelled sweep keeps only
// finished points and says it is interrupted; a sweep whose evaluator returns
// the measures already computed retraces the uninterrupted one; an
// OutputError from the evaluator stops the sweep instead of becoming a failed
// transient; measures round-trip through their JSON payload exactly.
#include <atomic>
#include <cmath>
#include <limits>
#include <map>
#include <mutex>
#include <tuple>

#include <gtest/gtest.h>

#include "analysis/shol.hpp"
#include "core/error.hpp"

namespace bladesail::analysis {
namespace {

CaseMeasures response(const SholCase& c) {
  CaseMeasures m;
  const double ratio = c.speed_kt / (25.0 + c.direction_deg / 10.0 + c.initial_azimuth_deg / 100.0);
  m.max_down_tip_pct_R = 18.0 * ratio * ratio;
  m.max_up_tip_pct_R = 1.0 / 3.0 * ratio;
  return m;
}

SholSearch search() {
  SholSearch s;
  s.directions_deg = {0.0, 90.0, 180.0};
  s.initial_azimuths_deg = {0.0, 45.0};
  s.speed_tolerance_kt = 1.0;
  return s;
}

SholCriteria criteria() { return SholCriteria{}; }

using Key = std::tuple<double, double, double, std::int64_t>;
Key key_of(const SholCase& c) {
  return {c.direction_deg, c.speed_kt, c.initial_azimuth_deg, c.seed};
}

TEST(SholCancel, ACancelledSweepKeepsFinishedPointsAndResumesToTheSameResult) {
  const SholResult reference = run_shol(search(), criteria(), response);
  ASSERT_TRUE(reference.complete);
  ASSERT_FALSE(reference.interrupted);

  // Cancel after 5 transients: the 0 kt pass (2), then 3 of the 6 of pass 2.
  std::atomic<bool> cancel{false};
  std::map<Key, CaseMeasures> recorded;
  std::mutex m;
  int evaluated = 0;
  SholSearch s = search();
  s.cancel = &cancel;
  const SholResult stopped = run_shol(s, criteria(), [&](const SholCase& c) {
    const CaseMeasures out = response(c);
    const std::lock_guard<std::mutex> lock(m);
    recorded[key_of(c)] = out;
    if (++evaluated == 5) cancel.store(true);
    return out;
  });
  EXPECT_EQ(evaluated, 5);  // nothing started after the cancellation
  EXPECT_TRUE(stopped.interrupted);
  EXPECT_FALSE(stopped.complete);
  EXPECT_EQ(stopped.passes, 2);
  // Pass 2 finished one point (2 transients) of three; the other two dropped.
  EXPECT_EQ(stopped.points.size(), 2u);
  EXPECT_EQ(stopped.transients, 4);
  const std::string comment = incomplete_comment(stopped, "bladesail shol a.json --out b --resume");
  EXPECT_EQ(comment,
            "# INCOMPLETE: interrupted, resume with bladesail shol a.json --out b --resume");

  // Resume: recorded measures reused, the rest computed.
  const SholResult resumed = run_shol(search(), criteria(), [&](const SholCase& c) {
    {
      const std::lock_guard<std::mutex> lock(m);
      if (auto it = recorded.find(key_of(c)); it != recorded.end()) {
        CaseMeasures r = it->second;
        r.reused = true;
        return r;
      }
    }
    return response(c);
  });
  EXPECT_TRUE(resumed.complete);
  EXPECT_EQ(resumed.reused_transients, 5);
  ASSERT_EQ(resumed.points.size(), reference.points.size());
  for (std::size_t i = 0; i < resumed.points.size(); ++i) {
    EXPECT_EQ(resumed.points[i].speed_kt, reference.points[i].speed_kt);
    EXPECT_EQ(resumed.points[i].verdict.utilization, reference.points[i].verdict.utilization);
  }
  for (std::size_t i = 0; i < resumed.directions.size(); ++i) {
    EXPECT_EQ(resumed.directions[i].limit_kt, reference.directions[i].limit_kt);
    EXPECT_EQ(resumed.directions[i].points, reference.directions[i].points);
  }
}

TEST(SholCancel, ACancellationAfterTheLastTransientLeavesTheSweepComplete) {
  std::atomic<bool> cancel{false};
  SholSearch s = search();
  s.directions_deg = {0.0};
  s.max_speed_kt = 10.0;
  s.speed_step_kt = 10.0;
  s.speed_tolerance_kt = 10.0;
  s.cancel = &cancel;
  // 0 and 10 kt, both safe: 2 passes of 2 transients; cancel at the last one.
  int n = 0;
  const SholResult r = run_shol(s, criteria(), [&](const SholCase& c) {
    if (++n == 4) cancel.store(true);
    return response(c);
  });
  EXPECT_EQ(n, 4);
  EXPECT_TRUE(r.complete);
  EXPECT_FALSE(r.interrupted);
  EXPECT_EQ(incomplete_comment(r, "x"), "");
}

TEST(SholCancel, AnOutputErrorStopsTheSweepInsteadOfFailingATransient) {
  int n = 0;
  EXPECT_THROW(run_shol(search(), criteria(),
                        [&](const SholCase& c) {
                          if (++n == 3) throw OutputError("cannot write the record: disk full");
                          return response(c);
                        }),
               OutputError);
  EXPECT_EQ(n, 3);  // nothing started after it (one thread)
}

TEST(SholCancel, MeasuresRoundTripThroughTheirPayloadExactly) {
  CaseMeasures m;
  m.ok = false;
  m.failure = "diverged";
  m.max_down_tip_pct_R = 0.1 + 0.2;
  m.max_up_tip_pct_R = std::numeric_limits<double>::quiet_NaN();
  m.droop_impacts = 3;
  m.flap_impacts = 1;
  m.max_abs_root_flap_moment_N_m = std::numeric_limits<double>::infinity();
  m.max_abs_root_lag_moment_N_m = -std::numeric_limits<double>::infinity();
  m.max_rotor_aero_torque_N_m = 1.0 / 3.0;
  m.metrics = {{"case", "x"}, {"v", 2.5}};
  m.reused = true;
  const nlohmann::json j = nlohmann::json::parse(measures_json(m).dump());
  EXPECT_FALSE(j.contains("reused"));
  const CaseMeasures back = measures_from_json(j);
  EXPECT_EQ(back.ok, m.ok);
  EXPECT_EQ(back.failure, m.failure);
  EXPECT_EQ(back.max_down_tip_pct_R, m.max_down_tip_pct_R);
  EXPECT_TRUE(std::isnan(back.max_up_tip_pct_R));
  EXPECT_EQ(back.droop_impacts, 3);
  EXPECT_EQ(back.flap_impacts, 1);
  EXPECT_EQ(back.max_abs_root_flap_moment_N_m, m.max_abs_root_flap_moment_N_m);
  EXPECT_EQ(back.max_abs_root_lag_moment_N_m, m.max_abs_root_lag_moment_N_m);
  EXPECT_EQ(back.max_rotor_aero_torque_N_m, m.max_rotor_aero_torque_N_m);
  EXPECT_EQ(back.metrics, m.metrics);
  EXPECT_FALSE(back.reused);
  EXPECT_THROW(measures_from_json({{"ok", true}}), ComputationError);
}

}  // namespace
}  // namespace bladesail::analysis
