// `bladesail regress` end to end on tiny transients (a 3-level full
// factorial of the tiny case's collective over two wind speeds): no baseline
// fails and says how to record one, --update records it (keeping the rest of
// the file) after which a rerun passes, a perturbed stored value fails its
// row with exit 1, a budget too small to converge fails with its reason, a
// folder takes only its regression files, --out writes the table and each
// study's outputs (nothing is written without it), --json, bad input exits
// 2, and an interruption exits 130 without recording a baseline.
#include <algorithm>
#include <filesystem>
#include <fstream>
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
using nlohmann::ordered_json;
using testing::read_text;
using testing::run_cli;

class RegressCommandTest : public bladesail::testing::ScratchDirTest {
 protected:
  /// DIR/reg/tiny.json, its study in DIR/reg/studies/ (case and rotor there too).
  fs::path regression(const json& driver = {{"algorithm", "doe_full_factorial"},
                                            {"levels", 3},
                                            {"max_evaluations", 10}}) {
    const fs::path studies = dir_ / "reg" / "studies";
    fs::create_directories(studies);
    const fs::path c = testing::write_tiny_case(studies, "case.json");
    const json s{
        {"kind", "study"},
        {"name", "tiny study"},
        {"case", c.string()},
        {"design_variables",
         json::array({{{"name", "collective"},
                       {"targets", json::array({{{"document", "case"},
                                                 {"pointer", "/controls/collective_deg"}}})},
                       {"lower", 0.0},
                       {"upper", 4.0}}})},
        {"cases", {{"wind_speeds_kt", {10.0, 20.0}}}},
        {"objective", {{"metric", "max_down_tip_pct_R"}, {"aggregate", "max"}}},
        {"driver", driver}};
    std::ofstream(studies / "tiny.study.json") << s.dump(1);
    const ordered_json r{{"kind", "regression"},
                         {"name", "tiny"},
                         {"study", "studies/tiny.study.json"},
                         {"tolerances", {{"objective", {{"rel", 0.0}}}}}};
    std::ofstream(dir_ / "reg" / "tiny.json") << r.dump(1);
    return dir_ / "reg" / "tiny.json";
  }

  /// regression() with its baseline recorded by `regress --update`.
  fs::path recorded() {
    const fs::path f = regression();
    const auto u = run_cli({"regress", "--update", f.string()});
    EXPECT_EQ(u.code, 0) << u.err;
    return f;
  }
};

json read_json(const fs::path& f) { return json::parse(read_text(f)); }

TEST_F(RegressCommandTest, UpdateRecordsTheBaselineAfterWhichARerunPasses) {
  const fs::path f = regression();
  const std::string before = read_text(f);
  const auto none = run_cli({"regress", f.string()});
  EXPECT_EQ(none.code, 1);
  EXPECT_NE(none.out.find("no baseline recorded yet"), std::string::npos) << none.out;
  EXPECT_EQ(read_text(f), before);

  const auto u = run_cli({"regress", "--update", f.string()});
  ASSERT_EQ(u.code, 0) << u.err;
  EXPECT_NE(u.out.find("tiny (" + f.string() + "): baseline updated"), std::string::npos) << u.out;
  EXPECT_NE(u.out.find("  collective: none -> "), std::string::npos) << u.out;
  EXPECT_NE(u.out.find("  objective: none -> "), std::string::npos) << u.out;
  EXPECT_NE(u.out.find("1 of 1 baselines updated"), std::string::npos) << u.out;

  ordered_json after = ordered_json::parse(read_text(f));
  const ordered_json baseline = after["baseline"];
  after.erase("baseline");
  EXPECT_EQ(after, ordered_json::parse(before));  // the rest of the file, in its order
  EXPECT_EQ(baseline["algorithm"], "doe_full_factorial");
  EXPECT_EQ(baseline["termination"], "completed");
  // A 3-level design of [0, 4]: the best collective is one of 0, 2, 4.
  const double c = baseline["variables"]["collective"].get<double>();
  EXPECT_TRUE(c == 0.0 || c == 2.0 || c == 4.0) << c;

  const auto again = run_cli({"regress", f.string()});
  ASSERT_EQ(again.code, 0) << again.out << again.err;
  EXPECT_NE(again.out.find("bladesail regress: 1 of 1 regressions pass\n"), std::string::npos)
      << again.out;
  EXPECT_EQ(again.out.find("FAIL"), std::string::npos) << again.out;
  // A second update changes nothing but the date.
  const auto same = run_cli({"regress", "--update", f.string()});
  ASSERT_EQ(same.code, 0) << same.err;
  EXPECT_NE(same.out.find("(unchanged)"), std::string::npos) << same.out;
}

TEST_F(RegressCommandTest, APerturbedStoredValueFailsItsRowAndExitsOne) {
  const fs::path f = recorded();
  ordered_json doc = ordered_json::parse(read_text(f));
  // 0.1 deg off: the tolerance is 0.001 × |stored| + 0.01 × 4 ≤ 0.044 deg.
  doc["baseline"]["variables"]["collective"] =
      doc["baseline"]["variables"]["collective"].get<double>() + 0.1;
  std::ofstream(f) << doc.dump(1);
  const auto r = run_cli({"regress", f.string()});
  EXPECT_EQ(r.code, 1) << r.err;
  std::istringstream lines(r.out);
  std::string line, collective_row, objective_row;
  while (std::getline(lines, line)) {
    if (line.rfind("tiny ", 0) != 0) continue;
    if (line.find(" collective ") != std::string::npos) collective_row = line;
    if (line.find(" objective ") != std::string::npos) objective_row = line;
  }
  EXPECT_NE(collective_row.find("FAIL"), std::string::npos) << r.out;
  EXPECT_NE(objective_row.find("PASS"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("FAIL tiny (" + f.string() + "): out of tolerance: collective"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("0 of 1 regressions pass (1 FAIL)"), std::string::npos) << r.out;
}

TEST_F(RegressCommandTest, AStudyThatDoesNotConvergeFailsWithItsReason) {
  // Recorded with COBYLA at its default tolerances, then given 2 design points.
  const json cobyla{{"algorithm", "nlopt_cobyla"}, {"max_evaluations", 60}};
  const fs::path f = regression(cobyla);
  const auto u = run_cli({"regress", "--update", f.string()});
  ASSERT_EQ(u.code, 0) << u.out << u.err;
  const ordered_json recorded_doc = ordered_json::parse(read_text(f));
  json study = read_json(dir_ / "reg/studies/tiny.study.json");
  study["driver"]["max_evaluations"] = 2;
  std::ofstream(dir_ / "reg/studies/tiny.study.json") << study.dump(1);
  const auto r = run_cli({"regress", f.string()});
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.out.find("did not converge: termination max_evaluations"), std::string::npos)
      << r.out;
  // --update does not record a study that did not converge.
  const auto no = run_cli({"regress", "--update", f.string()});
  EXPECT_EQ(no.code, 1);
  EXPECT_NE(no.out.find("baseline NOT updated: the study did not converge"), std::string::npos)
      << no.out;
  EXPECT_EQ(ordered_json::parse(read_text(f)), recorded_doc);
}

TEST_F(RegressCommandTest, AFolderTakesItsRegressionFilesOnlyAndOutWritesTheTable) {
  const fs::path f = recorded();
  // Another kind beside the regression file is skipped.
  std::ofstream(dir_ / "reg" / "a_case.json") << read_text(dir_ / "reg/studies/case.json");
  const fs::path out = dir_ / "out";
  const auto r = run_cli({"regress", (dir_ / "reg").string(), "--out", out.string(), "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const json report = json::parse(r.out);
  EXPECT_TRUE(report["passed"].get<bool>());
  ASSERT_EQ(report["regressions"].size(), 1u);
  const json& t = report["regressions"][0];
  EXPECT_EQ(t["name"], "tiny");
  EXPECT_EQ(t["termination"], "completed");
  ASSERT_EQ(t["rows"].size(), 2u);
  EXPECT_EQ(t["rows"][0]["quantity"], "collective");
  EXPECT_EQ(t["rows"][1]["quantity"], "objective");
  EXPECT_EQ(t["rows"][0]["now"], t["rows"][0]["stored"]);
  EXPECT_EQ(read_json(out / "regress.json"), report);
  const std::string csv = read_text(out / "regress.csv");
  EXPECT_EQ(
      csv.rfind("regression,file,quantity,stored,now,tolerance,pass,regression_passed,reason\n"
                "tiny,",
                0),
      0u)
      << csv;
  EXPECT_EQ(read_json(out / "tiny" / "optimum.json")["termination"], "completed");
  for (const char* file : {"history.csv", "summary.txt", "cases.csv", "study.sqlite"}) {
    EXPECT_TRUE(fs::exists(out / "tiny" / file)) << file;
  }
}

TEST_F(RegressCommandTest, OneFailingRegressionOfTwoExitsOneAndBothAreReported) {
  const fs::path f = recorded();
  ordered_json doc = ordered_json::parse(read_text(f));
  doc["name"] = "tiny_off";
  // The objective's tolerance is 0 × |stored| + 0.01 × objective_range: moved
  // by objective_range + 1 it fails.
  doc["baseline"]["objective"] = doc["baseline"]["objective"].get<double>() +
                                 doc["baseline"]["objective_range"].get<double>() + 1.0;
  std::ofstream(dir_ / "reg" / "tiny_off.json") << doc.dump(1);
  const fs::path out = dir_ / "out";
  const auto r = run_cli({"regress", (dir_ / "reg").string(), "--out", out.string()});
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.out.find("FAIL tiny_off (" + (dir_ / "reg" / "tiny_off.json").string() +
                       "): out of tolerance: objective"),
            std::string::npos)
      << r.out;
  EXPECT_EQ(r.out.find("FAIL tiny ("), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("bladesail regress: 1 of 2 regressions pass (1 FAIL)"), std::string::npos)
      << r.out;
  const json report = read_json(out / "regress.json");
  EXPECT_FALSE(report["passed"].get<bool>());
  ASSERT_EQ(report["regressions"].size(), 2u);
  EXPECT_TRUE(report["regressions"][0]["passed"].get<bool>());  // tiny.json sorts first
  EXPECT_FALSE(report["regressions"][1]["passed"].get<bool>());
  EXPECT_FALSE(report["regressions"][1]["rows"][1]["pass"].get<bool>());
}

TEST_F(RegressCommandTest, WithoutOutNothingIsWritten) {
  const fs::path f = recorded();
  const auto list = [&] {
    std::vector<fs::path> files;
    for (const auto& e : fs::recursive_directory_iterator(dir_)) files.push_back(e.path());
    std::sort(files.begin(), files.end());
    return files;
  };
  const std::vector<fs::path> before = list();
  const std::string text = read_text(f);
  ASSERT_EQ(run_cli({"regress", f.string()}).code, 0);
  EXPECT_EQ(list(), before);
  EXPECT_EQ(read_text(f), text);
}

TEST_F(RegressCommandTest, BadInputExitsTwoBeforeAnythingRuns) {
  const fs::path f = recorded();
  ordered_json doc = ordered_json::parse(read_text(f));
  doc["tolerances"]["variabels"] = json::object();
  std::ofstream(dir_ / "reg" / "bad.json") << doc.dump(1);
  const auto bad = run_cli({"regress", (dir_ / "reg").string()});
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("/tolerances/variabels: unknown key"), std::string::npos) << bad.err;
  EXPECT_EQ(bad.err.find("running"), std::string::npos) << bad.err;  // nothing ran
  EXPECT_EQ(run_cli({"regress", (dir_ / "missing.json").string()}).code, 2);
  fs::create_directories(dir_ / "empty");
  const auto empty = run_cli({"regress", (dir_ / "empty").string()});
  EXPECT_EQ(empty.code, 2);
  EXPECT_NE(empty.err.find("no regression file"), std::string::npos) << empty.err;
  const auto kind = run_cli({"regress", (dir_ / "reg/studies/tiny.study.json").string()});
  EXPECT_EQ(kind.code, 2);
  EXPECT_NE(kind.err.find("/kind"), std::string::npos) << kind.err;
}

TEST_F(RegressCommandTest, AnInterruptionExitsOneThirtyAndRecordsNothing) {
  const fs::path f = regression();
  const std::string before = read_text(f);
  const auto r = run_cli({"regress", "--update", f.string(), "--interrupt-after", "2"});
  EXPECT_EQ(r.code, 130) << r.err;
  EXPECT_NE(r.out.find("baseline NOT updated"), std::string::npos) << r.out;
  EXPECT_EQ(read_text(f), before);
}

}  // namespace
}  // namespace bladesail::cli
