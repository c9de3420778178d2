// `bladesail study` with "pareto": {"shol": FILE} (issue 14) on tiny
// transients: one SHOL envelope per distinct design among the baseline, the
// knee and the extremes, the overlay script naming each; the knee's envelope
// is the one `bladesail shol` computes by hand on the knee's ready-to-run
// rotor; a bad SHOL file or a case target the SHOL lacks is refused at load
// (exit 2, /pareto/shol); failed SHOL transients exit 1 under the SHOL's
// "fail" policy; an interruption during the sweeps exits 130 and a resume
// reuses the recorded transients.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/scratch_dir.hpp"

#include "unit/cli/tiny_inputs.hpp"

namespace bladesail::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::read_text;
using testing::run_cli;

json read_json(const fs::path& f) { return json::parse(read_text(f)); }

/// One row of pareto.csv (no field of these studies holds a comma or quote).
struct CsvRow {
  std::string label, role;
  std::vector<std::string> variables;  ///< As written (shortest round-trip numbers).
};

std::vector<CsvRow> pareto_rows(const fs::path& csv, std::size_t variables) {
  std::istringstream in(read_text(csv));
  std::string line;
  std::getline(in, line);  // header
  std::vector<CsvRow> rows;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) f.push_back(cell);
    CsvRow r{f.at(0), f.at(1), {}};
    for (std::size_t i = 0; i < variables; ++i) r.variables.push_back(f.at(5 + i));
    rows.push_back(r);
  }
  return rows;
}

/// The tiny SHOL with a down-tip limit between the designs' deflections
/// (about 2.97 to 3.19 %R at these winds) and a bisection to 2.5 kt, so that
/// designs differ in their envelopes.
const json kSholEdits = {{"criteria", {{"max_down_tip_pct_R", 3.0}}}, {"speed_tolerance_kt", 2.5}};

class ParetoSholTest : public bladesail::testing::ScratchDirTest {
 protected:
  /// A Pareto study (down vs up tip deflection, NSGA-II 8 × 2) of the tiny
  /// case's collective and the rotor's flap stop angle, with the tiny
  /// one-direction SHOL (0/10/20 kt) as its "pareto"/"shol" (a path relative
  /// to the study file).
  fs::path study(const json& edits = json::object()) {
    const fs::path c = testing::write_tiny_case(dir_, "case.json");
    testing::write_tiny_shol(dir_, "shol.json", "tiny shol", kSholEdits);
    json s{{"kind", "study"},
           {"name", "tiny pareto"},
           {"case", c.string()},
           {"design_variables",
            json::array({{{"name", "collective"},
                          {"targets", json::array({{{"document", "case"},
                                                    {"pointer", "/controls/collective_deg"}}})},
                          {"lower", 0.0},
                          {"upper", 4.0}},
                         {{"name", "flap_stop"},
                          {"targets", json::array({{{"document", "rotor"},
                                                    {"pointer", "/hub/stops/flap/angle_deg"}}})},
                          {"lower", 1.0},
                          {"upper", 5.0},
                          {"initial", 3.0}}})},
           {"cases", {{"wind_speeds_kt", {10.0, 20.0}}}},
           {"objectives",
            {{{"metric", "max_down_tip_pct_R"}, {"aggregate", "max"}},
             {{"metric", "max_up_tip_pct_R"}, {"aggregate", "max"}}}},
           {"driver", {{"algorithm", "pagmo_nsga2"}, {"population", 8}, {"generations", 2}}},
           {"pareto", {{"shol", "shol.json"}}}};
    s.merge_patch(edits);
    std::ofstream(dir_ / "study.json") << s.dump(1);
    return dir_ / "study.json";
  }

  /// The folder of each distinct design among the baseline, the knee and
  /// the extremes (by their variables in pareto.csv), and its roles.
  static std::map<std::string, std::vector<std::string>> expected_designs(const fs::path& out) {
    const std::vector<CsvRow> rows = pareto_rows(out / "pareto.csv", 2);
    std::vector<const CsvRow*> chosen{&rows.back()};  // the baseline row is last
    EXPECT_EQ(rows.back().label, "baseline");
    for (const CsvRow& r : rows) {
      if (r.role.find("knee") != std::string::npos) chosen.push_back(&r);
    }
    for (const CsvRow& r : rows) {
      if (r.role.find("knee") == std::string::npos && r.role.find("best ") != std::string::npos)
        chosen.push_back(&r);
    }
    std::map<std::string, std::vector<std::string>> folders;  // folder -> variables
    std::vector<std::vector<std::string>> seen;
    for (const CsvRow* r : chosen) {
      if (std::find(seen.begin(), seen.end(), r->variables) != seen.end()) continue;
      seen.push_back(r->variables);
      folders[r->label] = r->variables;
    }
    return folders;
  }
};

TEST_F(ParetoSholTest, DrawsOneEnvelopePerDistinctDesignAndTheOverlayNamesEach) {
  const fs::path out = dir_ / "out";
  const auto r = run_cli({"study", study().string(), "--out", out.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto expected = expected_designs(out);
  ASSERT_GE(expected.size(), 2u);  // at least the baseline and the knee differ here
  std::set<std::string> folders;
  for (const fs::directory_entry& e : fs::directory_iterator(out / "pareto_shol")) {
    folders.insert(e.path().filename().string());
  }
  std::set<std::string> want;
  for (const auto& [folder, x] : expected) want.insert(folder);
  EXPECT_EQ(folders, want);
  const std::string gp = read_text(out / "pareto_shol.gp");
  const json pareto = read_json(out / "pareto.json");
  const std::string knee = pareto["knee"]["label"];
  for (const auto& [folder, x] : expected) {
    const fs::path d = out / "pareto_shol" / folder;
    const json result = read_json(d / "shol.json");
    EXPECT_TRUE(result["complete"].get<bool>()) << folder;
    EXPECT_EQ(read_text(d / "shol_envelope.csv").rfind("direction_deg,limit_kt\n", 0), 0u);
    // The design's SHOL holds its variables: the collective in the SHOL, the
    // flap stop in its rotor.
    const json shol = read_json(d / "design_shol.json");
    EXPECT_EQ(shol["controls"]["collective_deg"].get<double>(), std::stod(x[0])) << folder;
    EXPECT_EQ(shol["rotor"], "design_rotor.json");
    EXPECT_EQ(read_json(d / "design_rotor.json")["hub"]["stops"]["flap"]["angle_deg"].get<double>(),
              std::stod(x[1]))
        << folder;
    EXPECT_NE(gp.find("'pareto_shol/" + folder + "/shol_envelope.csv'"), std::string::npos)
        << folder << "\n"
        << gp;
  }
  EXPECT_NE(gp.find("title 'baseline"), std::string::npos) << gp;
  EXPECT_NE(gp.find("knee " + knee), std::string::npos) << gp;
  EXPECT_NE(gp.find("best max of max_down_tip_pct_R"), std::string::npos) << gp;
  EXPECT_NE(gp.find("best max of max_up_tip_pct_R"), std::string::npos) << gp;
  EXPECT_NE(gp.find("set output 'pareto_shol.svg'"), std::string::npos) << gp;
  EXPECT_NE(r.out.find("pareto_shol.svg"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("SHOL envelopes: " + std::to_string(expected.size()) + " designs"),
            std::string::npos)
      << r.out;
}

TEST_F(ParetoSholTest, TheKneesEnvelopeIsThatOfBladesailSholOnTheOptimumRotor) {
  const fs::path out = dir_ / "out";
  const auto r = run_cli({"study", study().string(), "--out", out.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  // The knee is the study's optimum: optimum_rotor.json holds its flap stop;
  // its collective, a case variable, goes into the hand-written SHOL.
  const json o = read_json(out / "optimum.json");
  const json pareto = read_json(out / "pareto.json");
  ASSERT_EQ(o["best"]["design_point"], pareto["knee"]["design_point"]);
  const double collective = o["design_variables"][0]["value"];
  const auto expected = expected_designs(out);
  std::string folder = pareto["knee"]["label"];
  if (expected.count(folder) == 0) folder = "baseline";  // the knee is the baseline design
  json edits = kSholEdits;
  edits["rotor"] = (out / "optimum_rotor.json").string();
  edits["controls"] = {{"collective_deg", collective}};
  const fs::path hand = testing::write_tiny_shol(dir_, "hand.json", "by hand", edits);
  const auto h = run_cli({"shol", hand.string(), "--out", (dir_ / "hand").string()});
  ASSERT_EQ(h.code, 0) << h.err;
  for (const char* f : {"shol.csv", "shol_envelope.csv", "shol_points.csv"}) {
    EXPECT_EQ(read_text(out / "pareto_shol" / folder / f), read_text(dir_ / "hand" / f)) << f;
  }
  // Not a vacuous equality: another design of the study has another envelope.
  bool another = false;
  for (const auto& [f, x] : expected) {
    another = another || read_text(out / "pareto_shol" / f / "shol.csv") !=
                             read_text(dir_ / "hand" / "shol.csv");
  }
  EXPECT_TRUE(another) << "every design has the knee's envelope: the inputs do not discriminate";
}

TEST_F(ParetoSholTest, ABadSholFileIsRefusedAtLoadWithItsPointer) {
  const auto missing = run_cli({"study", study({{"pareto", {{"shol", "nowhere.json"}}}}).string(),
                                "--out", (dir_ / "a").string()});
  EXPECT_EQ(missing.code, 2) << missing.err;
  EXPECT_NE(missing.err.find("/pareto/shol"), std::string::npos) << missing.err;
  EXPECT_NE(missing.err.find("nowhere.json"), std::string::npos) << missing.err;
  // The case file is a valid input, but not a SHOL definition.
  const auto not_shol = run_cli({"study", study({{"pareto", {{"shol", "case.json"}}}}).string(),
                                 "--out", (dir_ / "b").string()});
  EXPECT_EQ(not_shol.code, 2) << not_shol.err;
  EXPECT_NE(not_shol.err.find("/pareto/shol"), std::string::npos) << not_shol.err;
  EXPECT_NE(not_shol.err.find("not a valid SHOL definition"), std::string::npos) << not_shol.err;
  EXPECT_FALSE(fs::exists(dir_ / "b" / "study.sqlite"));  // nothing ran
}

TEST_F(ParetoSholTest, ACaseTargetTheSholLacksIsRefusedAtLoad) {
  // The wind of a case is the SHOL's sweep variable: a SHOL file has no /wind.
  json vars = json::array(
      {{{"name", "wind"},
        {"targets", json::array({{{"document", "case"}, {"pointer", "/wind/direction_deg"}}})},
        {"lower", 0.0},
        {"upper", 20.0}}});
  const auto r = run_cli(
      {"study", study({{"design_variables", vars}}).string(), "--out", (dir_ / "out").string()});
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("/pareto/shol"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("\"wind\" sets the case's /wind/direction_deg"), std::string::npos) << r.err;
}

TEST_F(ParetoSholTest, OnlyAParetoStudyTakesASholFile) {
  const json one = {
      {"objectives", nullptr},
      {"objective", {{"metric", "max_down_tip_pct_R"}, {"aggregate", "max"}}},
      {"driver",
       {{"algorithm", "nlopt_cobyla"}, {"population", nullptr}, {"generations", nullptr}}}};
  const auto r = run_cli({"study", study(one).string(), "--out", (dir_ / "out").string()});
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("/pareto/shol"), std::string::npos) << r.err;
}

TEST_F(ParetoSholTest, FailedSholTransientsExitOneUnderTheSholsFailPolicyZeroUnderReport) {
  // A periodic start allowed half a revolution to settle cannot settle: every
  // SHOL transient fails, while the study's own cases (a given start) run.
  const fs::path s = study();
  json shol = read_json(dir_ / "shol.json");
  shol["initial"] = {{"type", "periodic"}, {"max_revolutions", 0.5}};
  std::ofstream(dir_ / "shol.json") << shol.dump(1);
  const fs::path out = dir_ / "out";
  const auto failed = run_cli({"study", s.string(), "--out", out.string()});
  EXPECT_EQ(failed.code, 1) << failed.err;
  EXPECT_NE(failed.err.find("SHOL of baseline: "), std::string::npos) << failed.err;
  EXPECT_NE(failed.err.find("\"failure_policy\" is \"fail\""), std::string::npos) << failed.err;
  EXPECT_TRUE(read_json(out / "optimum.json")["success"].get<bool>());  // the study itself
  EXPECT_GT(
      read_json(out / "pareto_shol" / "baseline" / "shol.json")["statistics"]["failed_transients"]
          .get<int>(),
      0);
  EXPECT_TRUE(fs::exists(out / "pareto_shol.gp"));
  shol["failure_policy"] = "report";
  std::ofstream(dir_ / "shol.json") << shol.dump(1);
  const auto reported = run_cli({"study", s.string(), "--out", (dir_ / "report").string()});
  EXPECT_EQ(reported.code, 0) << reported.err;
  EXPECT_NE(reported.err.find("transient(s) failed and were counted unsafe"), std::string::npos)
      << reported.err;
}

TEST_F(ParetoSholTest, AnInterruptionDuringTheSweepsExits130AndAResumeReusesTheTransients) {
  const fs::path s = study(), ref = dir_ / "ref", out = dir_ / "out";
  ASSERT_EQ(run_cli({"study", s.string(), "--out", ref.string()}).code, 0);
  // The hook counts the study's case evaluations, then the SHOL transients:
  // stop after the first SHOL transient.
  const long study_runs = read_json(ref / "optimum.json")["evaluations"]["transients_run"];
  const auto stopped = run_cli({"study", s.string(), "--out", out.string(), "--interrupt-after",
                                std::to_string(study_runs + 1)});
  EXPECT_EQ(stopped.code, 130) << stopped.err;
  EXPECT_NE(stopped.err.find("interrupted during the SHOL sweeps"), std::string::npos)
      << stopped.err;
  EXPECT_FALSE(read_json(out / "pareto_shol" / "baseline" / "shol.json")["complete"].get<bool>());
  const auto again = run_cli({"study", s.string(), "--out", out.string()});
  EXPECT_EQ(again.code, 2) << again.err;  // a record needs --resume
  const auto resumed = run_cli({"study", s.string(), "--out", out.string(), "--resume"});
  ASSERT_EQ(resumed.code, 0) << resumed.err;
  const json b = read_json(out / "pareto_shol" / "baseline" / "shol.json");
  EXPECT_TRUE(b["complete"].get<bool>());
  EXPECT_GE(b["statistics"]["reused_transients"].get<int>(), 1);
  for (const fs::directory_entry& e : fs::directory_iterator(ref / "pareto_shol")) {
    const std::string f = e.path().filename().string();
    EXPECT_EQ(read_text(out / "pareto_shol" / f / "shol.csv"), read_text(e.path() / "shol.csv"))
        << f;
  }
}

}  // namespace
}  // namespace bladesail::cli
