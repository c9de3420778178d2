// The run plots (report/run_plots.hpp) of hand-made run folders whose
// answers are known: which plots a history gets, that every column a script
// reads exists, the contact shading and stop lines from the columns and the
// rotor's stops, the tip clearance line, input names only as gnuplot
// literals, and the errors for folders that hold no completed run.
#include "report/run_plots.hpp"

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/scratch_dir.hpp"

#include "core/error.hpp"
#include "core/process.hpp"

namespace bladesail::report {
namespace {

namespace fs = std::filesystem;
using bladesail::testing::read_text;
using nlohmann::json;

bool have_gnuplot() { return run_process({"gnuplot", {"--version"}, {}, {}, {}}).succeeded(); }

/// Rotor speed (%NR) of the 11 rows t = 0, 0.1, ..., 1 s: up through the
/// droop stop's retraction at 50 %NR, down through its re-engagement below 40.
const std::vector<double> kSpeed{0, 10, 20, 30, 40, 50, 60, 50, 45, 40, 30};
/// The droop stop engaged at each row by the rotor's rule (retracts when
/// above 50, re-engages when below 40): worked out by hand.
const std::vector<bool> kDroopEngaged{true,  true,  true,  true,  true, true,
                                      false, false, false, false, true};
/// flap_stop_contact of blade 1 and 2 at each row.
const std::vector<int> kFlapContact1{-1, -1, 0, 0, 0, 0, 0, 0, 0, 0, -1};
const std::vector<int> kFlapContact2{0, 0, 0, 1, 1, 0, 0, 0, 0, 0, 0};

json articulated_metrics(const std::string& name) {
  const json stops = {
      {"droop", {{"angle_deg", -1.0}, {"retract_above_pct", 50}, {"reengage_below_pct", 40}}},
      {"flap", {{"angle_deg", 3.0}}},
      {"lag", {{"angle_deg", -12.0}}}};
  return {{"status", "completed"},
          {"case", name},
          {"rotor", "two-blade rotor"},
          {"tip_clearance_pct_R", 12.5},
          {"provenance", {{"completed", {{"rotor", {{"hub", {{"stops", stops}}}}}}}}}};
}

/// A 2-blade articulated history: the columns bladesail run writes, in order.
std::string articulated_history() {
  std::ostringstream s;
  s << "time_s,rotor_speed_pct,azimuth_deg";
  const char* names[] = {"tip_flap_pct_R",      "tip_lag_pct_R",          "tip_twist_deg",
                         "flap_hinge_deg",      "lag_hinge_deg",          "root_flap_moment_N_m",
                         "root_lag_moment_N_m", "root_torsion_moment_N_m"};
  for (int b = 1; b <= 2; ++b) {
    for (const char* n : names) s << "," << n << "_" << b;
  }
  s << ",rotor_aero_torque_N_m,flap_stop_contact_1,lag_stop_contact_1,flap_stop_contact_2,"
       "lag_stop_contact_2\n";
  for (std::size_t i = 0; i < kSpeed.size(); ++i) {
    s << 0.1 * static_cast<double>(i) << "," << kSpeed[i] << "," << 10 * i;
    for (int b = 0; b < 2; ++b) {
      for (int k = 0; k < 8; ++k) s << "," << -0.5 * static_cast<double>(i) + k + b;
    }
    s << "," << 100.0 * static_cast<double>(i) << "," << kFlapContact1[i] << ",0,"
      << kFlapContact2[i] << ",0\n";
  }
  return s.str();
}

void write_run(const fs::path& dir, const json& metrics, const std::string& history) {
  fs::create_directories(dir);
  std::ofstream(dir / "metrics.json") << metrics.dump(1);
  std::ofstream(dir / "history.csv") << history;
}

std::vector<std::string> header_of(const std::string& csv_text) {
  std::istringstream in(csv_text);
  std::string line, cell;
  while (std::getline(in, line) && line.rfind('#', 0) == 0) {
  }
  std::vector<std::string> out;
  std::istringstream cells(line);
  while (std::getline(cells, cell, ',')) out.push_back(cell);
  return out;
}

/// Every column name a script reads (`using 'a':'b'`, `column('c')`), with
/// the data file it reads it from.
std::vector<std::pair<std::string, std::string>> columns_read(const std::string& script) {
  std::vector<std::pair<std::string, std::string>> out;
  std::istringstream in(script);
  std::string line;
  const std::regex name(R"((?:using |:|column\()'([A-Za-z0-9_]+)')");
  while (std::getline(in, line)) {
    if (line.find("using") == std::string::npos) continue;
    std::string file = "history.csv";
    for (const char* extract : {"hinge_stops.csv", "hub_restraint.csv"}) {
      if (line.find(std::string("'") + extract + "'") != std::string::npos) file = extract;
    }
    for (std::sregex_iterator m(line.begin(), line.end(), name), end; m != end; ++m) {
      out.emplace_back(file, (*m)[1].str());
    }
  }
  return out;
}

std::vector<std::string> stems(const std::vector<Plot>& plots) {
  std::vector<std::string> out;
  for (const Plot& p : plots) out.push_back(p.stem);
  return out;
}

class RunPlots : public bladesail::testing::ScratchDirTest {};

TEST_F(RunPlots, AnArticulatedRunGetsEveryPlotButTheHubsAndEachColumnReadExists) {
  write_run(dir_ / "run", articulated_metrics("case"), articulated_history());
  std::ostringstream err;
  const std::vector<Plot> plots = write_run_plots(dir_ / "run", dir_ / "out", "test", err);
  EXPECT_EQ(stems(plots),
            (std::vector<std::string>{"tip_vs_time", "tip_vs_speed", "hinge_angles", "rotor_speed",
                                      "root_moments", "rotor_torque"}));
  // The output folder is created and the history copied beside the scripts
  // (they name no outside path).
  EXPECT_EQ(read_text(dir_ / "out/history.csv"), articulated_history());
  for (const Plot& p : plots) {
    EXPECT_FALSE(p.title.empty());
    const std::string gp = read_text(dir_ / "out" / (p.stem + ".gp"));
    ASSERT_FALSE(gp.empty()) << p.stem;
    EXPECT_NE(gp.find("set output '" + p.stem + ".svg'"), std::string::npos) << gp;
    const auto read = columns_read(gp);
    EXPECT_FALSE(read.empty()) << p.stem;
    for (const auto& [file, column] : read) {
      const std::vector<std::string> h = header_of(read_text(dir_ / "out" / file));
      EXPECT_NE(std::find(h.begin(), h.end(), column), h.end()) << p.stem << ": " << column;
    }
    EXPECT_EQ(p.drawn, have_gnuplot()) << p.stem << ": " << err.str();
    EXPECT_EQ(fs::exists(dir_ / "out" / (p.stem + ".svg")), p.drawn);
  }
  if (have_gnuplot()) {
    EXPECT_EQ(err.str(), "");
  }
}

TEST_F(RunPlots, ContactIntervalsAreShadedFromTheColumnsInTheBladesColours) {
  write_run(dir_, articulated_metrics("case"), articulated_history());
  std::ostringstream err;
  (void)write_run_plots(dir_, dir_, "test", err);
  const std::string gp = read_text(dir_ / "hinge_angles.gp");
  // Blade 1 on its droop stop over rows 0-1 (to the free row 2 at 0.2 s) and
  // at the last row; blade 2 on its flap stop over rows 3-4 (to 0.5 s); no
  // lag contact: three rectangles in the flap panel, none in the lag panel.
  const std::string flap_panel = gp.substr(0, gp.find("unset object"));
  EXPECT_NE(flap_panel.find("rect from first 0, graph 0 to first 0.2, graph 1 behind fc rgb "
                            "'#1f77b4'"),
            std::string::npos)
      << gp;
  EXPECT_NE(flap_panel.find("rect from first 1, graph 0 to first 1, graph 1 behind fc rgb "
                            "'#1f77b4'"),
            std::string::npos);
  EXPECT_NE(flap_panel.find("rect from first 0.3, graph 0 to first 0.5, graph 1 behind fc rgb "
                            "'#ff7f0e'"),
            std::string::npos);
  std::size_t rects = 0;
  for (std::size_t at = gp.find(" rect "); at != std::string::npos;
       at = gp.find(" rect ", at + 1)) {
    ++rects;
  }
  EXPECT_EQ(rects, 3u);
  EXPECT_EQ(flap_panel.find("lag_hinge_deg"), std::string::npos);
  EXPECT_NE(gp.find("'lag_hinge_deg_2'"), std::string::npos);
}

TEST_F(RunPlots, StopLinesAreDrawnOnlyWhereTheStopIsEngaged) {
  write_run(dir_, articulated_metrics("case"), articulated_history());
  std::ostringstream err;
  (void)write_run_plots(dir_, dir_, "test", err);
  std::istringstream csv(read_text(dir_ / "hinge_stops.csv"));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line.rfind('#', 0), 0u);
  std::getline(csv, line);
  // The stops the rotor has (no lead stop), flap hinge first.
  EXPECT_EQ(line, "time_s,droop_deg,flap_deg,lag_deg");
  for (std::size_t i = 0; i < kSpeed.size(); ++i) {
    ASSERT_TRUE(std::getline(csv, line));
    const std::string droop =
        line.substr(line.find(',') + 1, line.find(",3,") - line.find(',') - 1);
    EXPECT_EQ(droop, kDroopEngaged[i] ? "-1" : "NaN") << "row " << i << ": " << line;
    EXPECT_NE(line.find(",3,-12"), std::string::npos) << line;  // never retract
  }
  const std::string gp = read_text(dir_ / "hinge_angles.gp");
  EXPECT_NE(gp.find("'hinge_stops.csv' using 'time_s':'droop_deg'"), std::string::npos);
  EXPECT_EQ(gp.find("lead_deg"), std::string::npos);
}

TEST_F(RunPlots, FlapStopsRetractedByACaseScheduleAreNotDrawn) {
  // Their engagement follows the case's schedule, not the rotor's speeds: no
  // line rather than a wrong one; the lag stop keeps its line.
  json m = articulated_metrics("case");
  m["provenance"]["completed"]["case"]["controls"]["schedules"]["stop_retraction_fraction"] =
      json::object();
  write_run(dir_, m, articulated_history());
  std::ostringstream err;
  (void)write_run_plots(dir_, dir_, "test", err);
  const std::string stops = read_text(dir_ / "hinge_stops.csv");
  EXPECT_NE(stops.find("\ntime_s,lag_deg\n"), std::string::npos) << stops;
  EXPECT_NE(read_text(dir_ / "hinge_angles.gp").find("flap stops on a schedule: not drawn"),
            std::string::npos);
}

TEST_F(RunPlots, TheTipPlotsDrawTheClearanceBelowTheRotorPlane) {
  write_run(dir_, articulated_metrics("case"), articulated_history());
  std::ostringstream err;
  const std::vector<Plot> plots = write_run_plots(dir_, dir_, "test", err);
  for (const char* stem : {"tip_vs_time", "tip_vs_speed"}) {
    const std::string gp = read_text(dir_ / (std::string(stem) + ".gp"));
    // tip_flap_pct_R is positive up: a downward clearance of 12.5 %R is the line at -12.5.
    EXPECT_NE(gp.find("clearance = 12.5"), std::string::npos) << gp;
    EXPECT_NE(gp.find("-clearance with lines"), std::string::npos) << gp;
    EXPECT_NE(gp.find("'tip_flap_pct_R_2'"), std::string::npos) << gp;
  }
  EXPECT_NE(plots[0].title.find("-12.5 %R"), std::string::npos) << plots[0].title;
  EXPECT_NE(read_text(dir_ / "tip_vs_speed.gp").find("using 'rotor_speed_pct':'tip_flap_pct_R_1'"),
            std::string::npos);
}

TEST_F(RunPlots, AHingelessRunHasNoHingePlotAndACoupledHubATiltPlot) {
  // A teetering rotor's history: no stop contact columns, the teeter angle,
  // the restraint contact (on from 0.2 s to the free row at 0.4 s).
  std::ostringstream h;
  h << "time_s,rotor_speed_pct,azimuth_deg";
  const char* names[] = {"tip_flap_pct_R",      "tip_lag_pct_R",          "tip_twist_deg",
                         "flap_hinge_deg",      "lag_hinge_deg",          "root_flap_moment_N_m",
                         "root_lag_moment_N_m", "root_torsion_moment_N_m"};
  for (const char* n : names) h << "," << n << "_1";
  h << ",rotor_aero_torque_N_m,teeter_deg,hub_moment_N_m,restraint_contact\n";
  const int contact[] = {0, 0, 1, 1, 0};
  for (int i = 0; i < 5; ++i) {
    h << 0.1 * i << ",100,0,1,2,3,4,5,6,7,8,9," << 12.0 * i / 4 << ",0," << contact[i] << "\n";
  }
  json m = articulated_metrics("teeter");
  m["provenance"]["completed"]["rotor"]["hub"] = {{"type", "teetering"},
                                                  {"teeter", {{"stops", {{"angle_deg", 11.7}}}}}};
  write_run(dir_, m, h.str());
  std::ostringstream err;
  const std::vector<Plot> plots = write_run_plots(dir_, dir_, "test", err);
  EXPECT_EQ(stems(plots), (std::vector<std::string>{"tip_vs_time", "tip_vs_speed", "rotor_speed",
                                                    "root_moments", "rotor_torque", "hub_tilt"}));
  const std::string gp = read_text(dir_ / "hub_tilt.gp");
  EXPECT_NE(gp.find("rect from first 0.2, graph 0 to first 0.4, graph 1"), std::string::npos) << gp;
  EXPECT_NE(gp.find("using 'time_s':'teeter_deg'"), std::string::npos);
  // The teeter stops at ±11.7 deg, engaged throughout (they never retract).
  const std::string stops = read_text(dir_ / "hub_restraint.csv");
  EXPECT_NE(stops.find("time_s,restraint_deg,restraint_neg_deg\n0,11.7,-11.7\n"), std::string::npos)
      << stops;
}

TEST_F(RunPlots, TheCaseNameReachesTheScriptsOnlyAsAGnuplotLiteral) {
  const std::string name = "it's `touch MARKER1` $(touch MARKER2)\n!touch MARKER3 @x";
  write_run(dir_, articulated_metrics(name), articulated_history());
  std::ostringstream err;
  const std::vector<Plot> plots = write_run_plots(dir_, dir_, "test", err);
  // The literal: ' doubled, the new line removed; nothing else of the name.
  const std::string literal = "'it''s `touch MARKER1` $(touch MARKER2)!touch MARKER3 @x'";
  for (const Plot& p : plots) {
    const std::string gp = read_text(dir_ / (p.stem + ".gp"));
    std::size_t markers = 0, literals = 0;
    for (std::size_t at = gp.find("MARKER1"); at != std::string::npos;
         at = gp.find("MARKER1", at + 1)) {
      ++markers;
    }
    for (std::size_t at = gp.find(literal); at != std::string::npos;
         at = gp.find(literal, at + 1)) {
      ++literals;
    }
    EXPECT_EQ(literals, 1u) << p.stem << ":\n" << gp;
    EXPECT_EQ(markers, literals) << p.stem;
  }
  if (!have_gnuplot()) GTEST_SKIP() << "gnuplot is not installed (CI installs gnuplot-nox)";
  EXPECT_EQ(err.str(), "");
  for (const fs::directory_entry& e : fs::directory_iterator(dir_)) {
    EXPECT_EQ(e.path().filename().string().rfind("MARKER", 0), std::string::npos) << e.path();
  }
  for (const Plot& p : plots) {
    ASSERT_TRUE(p.drawn) << p.stem;
    EXPECT_NE(read_text(dir_ / (p.stem + ".svg"))
                  .find("it's `touch MARKER1` $(touch MARKER2)!touch MARKER3 @x"),
              std::string::npos)
        << p.stem;
  }
}

TEST_F(RunPlots, AFolderWithoutACompletedRunIsBadInputNamingTheFile) {
  json failed = articulated_metrics("case");
  failed["status"] = "failed";
  write_run(dir_ / "failed", failed, articulated_history());
  std::ostringstream err;
  try {
    (void)write_run_plots(dir_ / "failed", dir_ / "failed", "test", err);
    ADD_FAILURE() << "a failed run was plotted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find((dir_ / "failed/metrics.json").string() +
                                         ": /status: "
                                         "expected \"completed\""),
              std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(fs::exists(dir_ / "failed/tip_vs_time.gp"));
  // A history without the torque column: the file and the missing column named.
  std::string history = articulated_history();
  history.replace(history.find("rotor_aero_torque_N_m"), 21, "something_else");
  write_run(dir_ / "short", articulated_metrics("case"), history);
  try {
    (void)write_run_plots(dir_ / "short", dir_ / "short", "test", err);
    ADD_FAILURE() << "a history without rotor_aero_torque_N_m was plotted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find((dir_ / "short/history.csv").string()), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("rotor_aero_torque_N_m"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)write_run_plots(dir_ / "absent", dir_ / "absent", "test", err), InputError);
}

TEST_F(RunPlots, RemoveRunPlotsLeavesTheResultsAndForeignFiles) {
  write_run(dir_, articulated_metrics("case"), articulated_history());
  std::ostringstream err;
  (void)write_run_plots(dir_, dir_, "test", err);
  std::ofstream(dir_ / "notes.gp") << "mine\n";
  remove_run_plots(dir_);
  std::set<std::string> left;
  for (const fs::directory_entry& e : fs::directory_iterator(dir_)) {
    left.insert(e.path().filename().string());
  }
  EXPECT_EQ(left, (std::set<std::string>{"history.csv", "metrics.json", "notes.gp"}));
}

}  // namespace
}  // namespace bladesail::report
