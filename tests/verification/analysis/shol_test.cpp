// Verification of the SHOL search: threshold recovery on a known monotone
// response (synthetic, through the evaluator seam), determinism, failure
// handling, and real tiny sweeps through simulate(): consistency and mirror
// symmetry (docs/validation/shol.md).
#include <atomic>
#include <cmath>
#include <fstream>
#include <stdexcept>

#include <gtest/gtest.h>

#include "analysis/shol.hpp"
#include "core/units.hpp"

namespace bladesail::analysis {
namespace {

namespace fs = std::filesystem;
const fs::path kRoot = BLADESAIL_SOURCE_DIR;

/// Known threshold: the response is 18 %R · (V / V*(ψ))², unsafe above V*.
double threshold_kt(double direction_deg) {
  return 27.3 + 14.0 * std::cos(units::deg(direction_deg)) + direction_deg / 97.0;
}

CaseMeasures quadratic_response(const SholCase& c) {
  CaseMeasures m;
  const double ratio = c.speed_kt / threshold_kt(c.direction_deg);
  m.max_down_tip_pct_R = 18.0 * ratio * ratio;
  return m;
}

SholCriteria tunnel_strike() {
  SholCriteria c;
  c.max_down_tip_pct_R = 18.0;
  return c;
}

TEST(Shol, BisectionRecoversAKnownThresholdAndTheGridBracketsIt) {
  SholSearch s;  // 0..345 every 15 deg, 0..60 kt, grid 10 kt, tolerance 1 kt
  s.speed_tolerance_kt = 0.5;
  const SholResult r = run_shol(s, tunnel_strike(), quadratic_response);
  ASSERT_TRUE(r.complete);
  ASSERT_EQ(r.directions.size(), 24u);
  for (const SholDirection& d : r.directions) {
    const double v = threshold_kt(d.direction_deg);
    SCOPED_TRACE(d.direction_deg);
    // The answer is the safe end of a bracket no wider than the tolerance
    // that contains the threshold.
    ASSERT_TRUE(d.unsafe_kt.has_value());
    EXPECT_LE(d.limit_kt, v);
    EXPECT_GT(*d.unsafe_kt, v);
    EXPECT_LE(*d.unsafe_kt - d.limit_kt, s.speed_tolerance_kt + 1e-12);
    EXPECT_GT(d.limit_kt, v - s.speed_tolerance_kt);
    // Grid-only answer and first unsafe grid speed bracket it too.
    ASSERT_TRUE(d.first_unsafe_grid_kt.has_value());
    EXPECT_LE(d.grid_limit_kt, d.limit_kt);
    EXPECT_GT(*d.first_unsafe_grid_kt, v);
    EXPECT_DOUBLE_EQ(*d.first_unsafe_grid_kt - d.grid_limit_kt, s.speed_step_kt);
    EXPECT_EQ(d.governing, "max_down_tip_pct_R");
  }
  // Transients: one shared 0 kt point, then per direction the grid speeds up
  // to the first unsafe one and ceil(log2(10 / 0.5)) = 5 bisection steps.
  long expected = 1;
  for (const SholDirection& d : r.directions) {
    expected += static_cast<long>(std::lround(*d.first_unsafe_grid_kt / 10.0)) + 5;
  }
  EXPECT_EQ(r.transients, expected);
}

TEST(Shol, EdgesSafeEverywhereAndUnsafeAtRest) {
  SholSearch s;
  s.directions_deg = {0.0, 90.0};
  s.max_speed_kt = 45.0;
  // Always safe: the limit is the maximum speed, nothing governs.
  SholResult r = run_shol(s, tunnel_strike(), [](const SholCase&) { return CaseMeasures{}; });
  for (const SholDirection& d : r.directions) {
    EXPECT_DOUBLE_EQ(d.limit_kt, 45.0);
    EXPECT_FALSE(d.first_unsafe_grid_kt.has_value());
    EXPECT_EQ(d.governing, "none (safe to max_speed_kt)");
  }
  EXPECT_EQ(r.transients, 1 + 2 * 5);  // 0 kt shared; 10, 20, 30, 40, 45 per direction
  // Unsafe at rest: no safe WOD in any direction, after one shared transient.
  r = run_shol(s, tunnel_strike(), [](const SholCase&) { return quadratic_response({0, 60}); });
  EXPECT_EQ(r.transients, 1);
  for (const SholDirection& d : r.directions) {
    EXPECT_DOUBLE_EQ(d.limit_kt, 0.0);
    ASSERT_TRUE(d.unsafe_kt.has_value());
    EXPECT_DOUBLE_EQ(*d.unsafe_kt, 0.0);
  }
}

TEST(Shol, WorstInitialAzimuthGovernsAndCriteriaCombine) {
  // Azimuth 60 deg responds 20 % more downwards; upward deflection (limit
  // 5 %R) grows linearly and governs at 90 deg only.
  SholSearch s;
  s.directions_deg = {0.0, 90.0};
  s.initial_azimuths_deg = {0.0, 60.0};
  s.speed_tolerance_kt = 0.25;
  SholCriteria c = tunnel_strike();
  c.max_up_tip_pct_R = 5.0;
  const auto eval = [](const SholCase& sc) {
    CaseMeasures m;
    const double k = sc.initial_azimuth_deg == 60.0 ? 1.2 : 1.0;
    m.max_down_tip_pct_R = k * 18.0 * std::pow(sc.speed_kt / 40.0, 2);  // unsafe above 36.5 kt
    m.max_up_tip_pct_R = sc.direction_deg == 90.0 ? sc.speed_kt / 5.0 : 0.0;  // above 25 kt
    return m;
  };
  const SholResult r = run_shol(s, c, eval);
  const double v_down = 40.0 / std::sqrt(1.2);
  EXPECT_LE(r.directions[0].limit_kt, v_down);
  EXPECT_GT(r.directions[0].limit_kt, v_down - 0.25);
  EXPECT_EQ(r.directions[0].governing, "max_down_tip_pct_R");
  EXPECT_LE(r.directions[1].limit_kt, 25.0);
  EXPECT_GT(r.directions[1].limit_kt, 24.75);
  EXPECT_EQ(r.directions[1].governing, "max_up_tip_pct_R");
  // Every point ran both azimuths.
  for (const SholPoint& p : r.points) EXPECT_EQ(p.runs.size(), 2u);
}

TEST(Shol, ResultsAreTheSameAtAnyThreadCount) {
  SholSearch s;
  s.initial_azimuths_deg = {0.0, 40.0, 80.0};
  std::vector<std::string> dumps;
  for (int threads : {1, 2, 3}) {
    s.threads = threads;
    const SholResult r = run_shol(s, tunnel_strike(), [](const SholCase& c) {
      CaseMeasures m = quadratic_response(c);
      m.max_down_tip_pct_R *= 1.0 + 0.001 * c.initial_azimuth_deg;
      return m;
    });
    std::string d;
    for (const SholPoint& p : r.points) {
      d += std::to_string(p.direction_deg) + "," + std::to_string(p.speed_kt) + "," +
           std::to_string(p.verdict.utilization) + ";";
    }
    dumps.push_back(d);
  }
  EXPECT_EQ(dumps[0], dumps[1]);
  EXPECT_EQ(dumps[0], dumps[2]);
}

TEST(Shol, FailedTransientsAreUnsafeWithTheirReasonAndNeverAbort) {
  // Divergence above 33 kt (reported or thrown): the sweep goes on and the
  // limit falls below the failing speed.
  SholSearch s;
  s.directions_deg = {0.0, 180.0};
  int passes = 0;
  const SholResult r = run_shol(
      s, tunnel_strike(),
      [](const SholCase& c) {
        if (c.speed_kt > 33.0 && c.direction_deg == 0.0) {
          CaseMeasures m;
          m.ok = false;
          m.failure = "blade 1: diverged";
          return m;
        }
        if (c.speed_kt > 33.0) throw std::runtime_error("airwake data ends");
        return CaseMeasures{};
      },
      [&passes](const SholResult& partial) {
        ++passes;
        EXPECT_FALSE(partial.complete);
      });
  EXPECT_EQ(passes, r.passes);
  EXPECT_GT(r.failed_transients, 0);
  for (const SholDirection& d : r.directions) {
    EXPECT_LE(d.limit_kt, 33.0);
    EXPECT_GT(d.limit_kt, 32.0);
    EXPECT_EQ(d.governing, "failed");
  }
  bool saw_thrown = false;
  for (const SholPoint& p : r.points) {
    for (const SholRun& run : p.runs) {
      if (run.measures.failure == "airwake data ends") saw_thrown = true;
    }
  }
  EXPECT_TRUE(saw_thrown);
}

// ---------------------------------------------------------------- real sweeps

/// A temporary folder with a 1-blade, 4-element H-46 rotor and a SHOL file
/// running 2 revolutions at 20 %NR from the undeformed blade (a tiny case).
fs::path tiny_shol(const std::string& name, const nlohmann::json& edits) {
  const fs::path dir = fs::temp_directory_path() / ("bladesail_shol_test_" + name);
  fs::create_directories(dir);
  nlohmann::json rotor;
  std::ifstream(kRoot / "data/rotors/h46.json") >> rotor;
  rotor["hub"]["blades"] = 1;
  rotor["blade"]["elements"] = 4;
  rotor["blade"]["airfoil"] = (kRoot / "data/airfoils/naca0012.json").string();
  std::ofstream(dir / "rotor.json") << rotor.dump(1);
  nlohmann::json shol = {
      {"kind", "shol"},
      {"name", name},
      {"rotor", "rotor.json"},
      {"operation", {{"type", "constant"}, {"rotor_speed_pct", 20}, {"revolutions", 2}}},
      {"controls", {{"collective_deg", 2.0}}},
      {"airwake", {{"type", "horizontal"}}},
      {"aero", {{"model", "quasi_steady"}}},
      {"initial", {{"type", "given"}}},
      {"max_speed_kt", 40},
      {"speed_step_kt", 10},
      {"speed_tolerance_kt", 2.5},
      {"initial_azimuths_deg", {0.0}},
      {"criteria", {{"max_down_tip_pct_R", 4.0}}},
      {"solver", {{"azimuth_step_deg", 10}}},
  };
  shol.merge_patch(edits);
  std::ofstream(dir / "shol.json") << shol.dump(1);
  return dir / "shol.json";
}

TEST(Shol, MirroredDirectionsWithTheOppositeTurningGiveMirroredEnvelopes) {
  // Horizontal airwake, ship symmetric about its centreline, gravity along
  // the shaft: reflecting the set-up in the centreline plane maps a
  // counterclockwise rotor in wind from ψ to a clockwise rotor in wind from
  // −ψ, blade azimuths measured in the direction of rotation from the tail.
  // The flap response is the same up to the Newton iterations, which stop at
  // ‖Δq‖ ≤ 1e-9 ‖q‖ each step and so are not mirror images bitwise: 1e-7
  // relative over the ~150 steps of a run (observed: ≤ 4e-9), while the
  // unmirrored pair below differs by more than 1e-3.
  const SholProblem ccw = load_shol(tiny_shol("mirror", {{"directions_deg", {30.0, 100.0}}}));
  SholProblem cw = ccw;
  cw.rotor.hub.turning = rotor::Turning::kClockwise;
  cw.search.directions_deg = {330.0, 260.0};
  const auto eval_ccw = [&ccw](const SholCase& c) { return ccw.evaluate(c); };
  const auto eval_cw = [&cw](const SholCase& c) { return cw.evaluate(c); };
  const SholResult a = run_shol(ccw.search, ccw.criteria, eval_ccw);
  const SholResult b = run_shol(cw.search, cw.criteria, eval_cw);
  ASSERT_EQ(a.points.size(), b.points.size());
  for (std::size_t i = 0; i < a.points.size(); ++i) {
    const CaseMeasures& ma = a.points[i].runs[0].measures;
    const CaseMeasures& mb = b.points[i].runs[0].measures;
    ASSERT_TRUE(ma.ok && mb.ok) << ma.failure << mb.failure;
    EXPECT_DOUBLE_EQ(a.points[i].speed_kt, b.points[i].speed_kt);
    EXPECT_NEAR(ma.max_down_tip_pct_R, mb.max_down_tip_pct_R, 1e-7 * ma.max_down_tip_pct_R);
    EXPECT_NEAR(ma.max_up_tip_pct_R, mb.max_up_tip_pct_R, 1e-9 + 1e-7 * ma.max_up_tip_pct_R);
  }
  // The sweep found a limit inside the speed range (the case is not trivial).
  for (std::size_t d = 0; d < 2; ++d) {
    EXPECT_DOUBLE_EQ(a.directions[d].limit_kt, b.directions[d].limit_kt);
    EXPECT_GT(a.directions[d].limit_kt, 0.0);
    EXPECT_LT(a.directions[d].limit_kt, 40.0);
  }
  // Not mirrored (same turning, mirrored wind) the response differs: the
  // check above is not vacuous.
  SholCase probe{30.0, 30.0, 0.0, 1};
  SholCase mirrored{330.0, 30.0, 0.0, 1};
  const double d_probe = ccw.evaluate(probe).max_down_tip_pct_R;
  const double d_unmirrored = ccw.evaluate(mirrored).max_down_tip_pct_R;
  EXPECT_GT(std::abs(d_probe - d_unmirrored), 1e-3 * d_probe) << d_probe << " " << d_unmirrored;
}

TEST(Shol, RealSweepIsConsistentWithDirectRunsAndIsWrittenOut) {
  // The tiny sweep in the linear airwake: re-running the case at the limit
  // is safe and at the unsafe end of the bracket unsafe, and the results are
  // reproduced bitwise (deterministic solver).
  const SholProblem p =
      load_shol(tiny_shol("linear", {{"directions_deg", {0.0, 120.0}},
                                     {"airwake", {{"type", "linear"}, {"gust_factor", 0.3}}},
                                     {"criteria", {{"max_down_tip_pct_R", 6.0}}}}));
  SholSearch s = p.search;
  s.threads = 2;
  const SholResult r = run_shol(s, p.criteria, [&p](const SholCase& c) { return p.evaluate(c); });
  EXPECT_EQ(r.failed_transients, 0);
  for (const SholDirection& d : r.directions) {
    ASSERT_TRUE(d.unsafe_kt.has_value()) << d.direction_deg;
    EXPECT_GT(d.limit_kt, 0.0);
    const CaseMeasures at_limit = p.evaluate({d.direction_deg, d.limit_kt, 0.0, 1});
    const CaseMeasures above = p.evaluate({d.direction_deg, *d.unsafe_kt, 0.0, 1});
    EXPECT_TRUE(judge(p.criteria, at_limit).safe);
    EXPECT_FALSE(judge(p.criteria, above).safe);
    const SholPoint& last = r.points[static_cast<std::size_t>(d.points.back())];
    const double stored = last.runs[0].measures.max_down_tip_pct_R;
    const double again = p.evaluate({d.direction_deg, last.speed_kt, 0.0, 1}).max_down_tip_pct_R;
    EXPECT_EQ(stored, again);
  }
  // Output documents.
  const nlohmann::json j = shol_json(p, r);
  EXPECT_EQ(j["envelope"].size(), 2u);
  EXPECT_EQ(j["points"].size(), r.points.size());
  EXPECT_TRUE(j["points"][0]["runs"][0]["metrics"].contains("blades"));
  const std::string gp = shol_gnuplot_script("t", 40.0, {{"other", {{0.0, 10.0}, {360.0, 10.0}}}});
  EXPECT_NE(gp.find("set theta top clockwise"), std::string::npos);
  EXPECT_NE(gp.find("shol_envelope.csv"), std::string::npos);
}

}  // namespace
}  // namespace bladesail::analysis
