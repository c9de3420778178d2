// `bladesail study` end to end on tiny transients: the outputs and a
// ready-to-run optimum, the record that needs --resume and is reused by it,
// a changed study refused on resume unless --force, an interruption that
// leaves incomplete outputs (exit 130) and resumes to the uninterrupted
// answer, and the abort failure policy (exit 1 with the case and reason).
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "support/scratch_dir.hpp"

#include "unit/cli/tiny_inputs.hpp"

namespace bladesail::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::read_text;
using testing::run_cli;

class StudyCommandTest : public bladesail::testing::ScratchDirTest {
 protected:
  /// A study of the tiny case's constant collective over two wind speeds, a
  /// 3-level full factorial (0, 2, 4 deg; the baseline 2 deg is one of them).
  fs::path study(const json& edits = json::object()) {
    const fs::path c = testing::write_tiny_case(dir_, "case.json");
    json s{
        {"kind", "study"},
        {"name", "tiny <study> & \"quotes\""},
        {"case", c.string()},
        {"design_variables",
         json::array({{{"name", "collective"},
                       {"targets", json::array({{{"document", "case"},
                                                 {"pointer", "/controls/collective_deg"}}})},
                       {"lower", 0.0},
                       {"upper", 4.0}}})},
        {"cases", {{"wind_speeds_kt", {10.0, 20.0}}}},
        {"objective", {{"metric", "max_down_tip_pct_R"}, {"aggregate", "max"}}},
        {"driver", {{"algorithm", "doe_full_factorial"}, {"levels", 3}, {"max_evaluations", 10}}}};
    s.merge_patch(edits);
    std::ofstream(dir_ / "study.json") << s.dump(1);
    return dir_ / "study.json";
  }
};

json read_json(const fs::path& f) { return json::parse(read_text(f)); }

TEST_F(StudyCommandTest, WritesItsOutputsAndTheOptimumRunsAsACase) {
  const fs::path out = dir_ / "out";
  const auto r = run_cli({"study", study().string(), "--out", out.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  const json o = read_json(out / "optimum.json");
  EXPECT_EQ(o["termination"], "completed");
  EXPECT_TRUE(o["success"].get<bool>());
  EXPECT_EQ(o["evaluations"]["design_points"], 3);
  EXPECT_EQ(o["evaluations"]["transients_run"], 6);
  // The best is the smallest worst case of the three design points in history.csv.
  const std::string history = read_text(out / "history.csv");
  std::istringstream rows(history);
  std::string line;
  std::getline(rows, line);
  EXPECT_EQ(line.rfind("design_point,status,feasible,objective,best_so_far,collective,", 0), 0u);
  double smallest = 1e300;
  int n = 0;
  while (std::getline(rows, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) f.push_back(cell);
    smallest = std::min(smallest, std::stod(f.at(3)));
    ++n;
  }
  EXPECT_EQ(n, 3);
  EXPECT_EQ(o["objective"]["best"].get<double>(), smallest);
  EXPECT_EQ(o["objective"]["baseline"].get<double>() >= smallest, true);
  // The ready-to-run governing case reproduces the study's value exactly.
  const auto run =
      run_cli({"run", (out / "optimum_case.json").string(), "--out", (dir_ / "rerun").string()});
  ASSERT_EQ(run.code, 0) << run.err;
  const json m = read_json(dir_ / "rerun" / "metrics.json");
  EXPECT_EQ(m["max_down_tip_pct_R"].get<double>(), o["objective"]["best"].get<double>());
  EXPECT_EQ(o["governing_case"]["metrics"]["max_down_tip_pct_R"], m["max_down_tip_pct_R"]);
  for (const char* f : {"summary.txt", "cases.csv", "convergence.gp", "cases.gp",
                        "optimum_rotor.json", "study_definition.json", "study.sqlite"}) {
    EXPECT_TRUE(fs::exists(out / f)) << f;
  }
  // The study's name reaches the scripts only as quoted data.
  EXPECT_NE(read_text(out / "convergence.gp").find("set title 'tiny <study> & \"quotes\"'"),
            std::string::npos);
}

TEST_F(StudyCommandTest, ARecordNeedsResumeWhichReusesEveryEvaluation) {
  const fs::path s = study(), out = dir_ / "out";
  ASSERT_EQ(run_cli({"study", s.string(), "--out", out.string()}).code, 0);
  const std::string first = read_text(out / "cases.csv");
  const auto again = run_cli({"study", s.string(), "--out", out.string()});
  EXPECT_EQ(again.code, 2);
  EXPECT_NE(again.err.find("pass --resume"), std::string::npos) << again.err;
  const auto resumed = run_cli({"study", s.string(), "--out", out.string(), "--resume"});
  ASSERT_EQ(resumed.code, 0) << resumed.err;
  EXPECT_NE(resumed.out.find("0 transients run (6 reused"), std::string::npos) << resumed.out;
  EXPECT_EQ(read_text(out / "cases.csv"), first);
}

TEST_F(StudyCommandTest, AResumeOfAChangedStudyIsRefusedUnlessForced) {
  const fs::path out = dir_ / "out";
  ASSERT_EQ(run_cli({"study", study().string(), "--out", out.string()}).code, 0);
  const fs::path changed = study({{"cases", {{"wind_speeds_kt", {10.0, 20.0, 30.0}}}}});
  const auto refused = run_cli({"study", changed.string(), "--out", out.string(), "--resume"});
  EXPECT_EQ(refused.code, 2);
  EXPECT_NE(refused.err.find("belongs to another study"), std::string::npos) << refused.err;
  const auto forced =
      run_cli({"study", changed.string(), "--out", out.string(), "--resume", "--force"});
  ASSERT_EQ(forced.code, 0) << forced.err;
  // The 10 and 20 kt cases are reused, the 30 kt ones computed.
  EXPECT_NE(forced.out.find("3 transients run (6 reused"), std::string::npos) << forced.out;
}

TEST_F(StudyCommandTest, AnInterruptedStudyIsMarkedIncompleteAndResumesToTheSameAnswer) {
  const fs::path s = study();
  ASSERT_EQ(run_cli({"study", s.string(), "--out", (dir_ / "ref").string()}).code, 0);
  const fs::path out = dir_ / "out";
  const auto stopped =
      run_cli({"study", s.string(), "--out", out.string(), "--interrupt-after", "3"});
  EXPECT_EQ(stopped.code, 130) << stopped.err;
  EXPECT_NE(stopped.err.find("--resume"), std::string::npos);
  EXPECT_EQ(read_text(out / "summary.txt").rfind("INCOMPLETE: interrupted", 0), 0u);
  EXPECT_EQ(read_json(out / "optimum.json")["termination"], "interrupted");
  const auto resumed = run_cli({"study", s.string(), "--out", out.string(), "--resume"});
  ASSERT_EQ(resumed.code, 0) << resumed.err;
  EXPECT_EQ(read_text(out / "cases.csv"), read_text(dir_ / "ref" / "cases.csv"));
  EXPECT_EQ(read_json(out / "optimum.json")["design_variables"],
            read_json(dir_ / "ref" / "optimum.json")["design_variables"]);
}

TEST_F(StudyCommandTest, AbortPolicyExitsOneWithTheFailedCaseAndItsReason) {
  // The landing spot moved aft of the illustrative frigate's spot-1 grid: the
  // airwake data cannot serve the rotor there (out_of_grid "error").
  const json edits = {
      {"design_variables",
       json::array({{{"name", "spot_x"},
                     {"targets",
                      json::array({{{"document", "case"}, {"pointer", "/ship/landing_spot_x_m"}}})},
                     {"lower", -8.0},
                     {"upper", 0.0},
                     {"initial", -8.0}}})},
      {"driver", {{"algorithm", "doe_full_factorial"}, {"levels", 2}, {"max_evaluations", 10}}}};
  const fs::path s = study(edits);
  json c = read_json(dir_ / "case.json");
  c["airwake"] = {
      {"type", "gridded"},
      {"file", (testing::kSourceRoot / "data/airwakes/frigate_illustrative.csv").string()},
      {"spot", 1},
      {"out_of_grid", "error"}};
  c["ship"] = {{"landing_spot_x_m", -8.0}, {"landing_spot_y_m", 0.0}, {"hub_height_m", 5.0}};
  std::ofstream(dir_ / "case.json") << c.dump(1);
  const fs::path out = dir_ / "out";
  const auto r = run_cli({"study", s.string(), "--out", out.string()});
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.err.find("evaluation_failed"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("outside the airwake grid"), std::string::npos) << r.err;
  const json o = read_json(out / "optimum.json");
  EXPECT_FALSE(o["success"].get<bool>());
  EXPECT_EQ(o["termination"], "evaluation_failed");
}

TEST_F(StudyCommandTest, AnInvalidDesignPointExitsTwoNamingTheVariable) {
  // A schedule breakpoint moved onto its neighbour: the patched case breaks
  // the schedule's increasing-breakpoints rule at the DOE's lower level.
  const json edits = {
      {"design_variables",
       json::array({{{"name", "knot"},
                     {"targets", json::array({{{"document", "case"},
                                               {"pointer",
                                                "/controls/schedules/collective_deg/"
                                                "rotor_speed_pct/1"}}})},
                     {"lower", 0.0},
                     {"upper", 40.0},
                     {"initial", 20.0}}})},
      {"driver", {{"algorithm", "doe_full_factorial"}, {"levels", 2}, {"max_evaluations", 10}}}};
  const fs::path s = study(edits);
  json c = read_json(dir_ / "case.json");
  c["controls"] = {
      {"schedules",
       {{"collective_deg", {{"rotor_speed_pct", {0.0, 20.0}}, {"collective_deg", {1.0, 2.0}}}}}}};
  std::ofstream(dir_ / "case.json") << c.dump(1);
  const auto r = run_cli({"study", s.string(), "--out", (dir_ / "out").string()});
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("invalid design point"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("knot"), std::string::npos) << r.err;
}

TEST_F(StudyCommandTest, AParetoStudyWritesItsFrontWithTheKneeAsTheOptimum) {
  const json edits = {{"objective", nullptr},
                      {"objectives",
                       {{{"metric", "max_down_tip_pct_R"}, {"aggregate", "max"}},
                        {{"metric", "max_up_tip_pct_R"}, {"aggregate", "max"}}}},
                      {"driver",
                       {{"algorithm", "pagmo_nsga2"},
                        {"population", 8},
                        {"generations", 2},
                        {"levels", nullptr},
                        {"max_evaluations", nullptr}}}};
  const fs::path out = dir_ / "out";
  const auto r = run_cli({"study", study(edits).string(), "--out", out.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("pareto.csv"), std::string::npos) << r.out;
  const json p = read_json(out / "pareto.json");
  EXPECT_EQ(p["kind"], "pareto_front");
  EXPECT_EQ(p["objectives"], json({"max of max_down_tip_pct_R", "max of max_up_tip_pct_R"}));
  const json& front = p["front"];
  ASSERT_GE(front.size(), 1u);
  // Mutually non-dominated, sorted by the first objective, labelled P1, P2, …
  for (std::size_t a = 0; a < front.size(); ++a) {
    EXPECT_EQ(front[a]["label"].get<std::string>(), std::string("P").append(std::to_string(a + 1)));
    const std::vector<double> fa = front[a]["objectives"];
    if (a > 0) {
      EXPECT_LE(front[a - 1]["objectives"][0].get<double>(), fa[0]);
    }
    for (std::size_t b = 0; b < front.size(); ++b) {
      const std::vector<double> fb = front[b]["objectives"];
      EXPECT_FALSE(fb[0] <= fa[0] && fb[1] <= fa[1] && fb != fa) << a << " dominated by " << b;
    }
  }
  // The optimum is the knee, and pareto.csv says so.
  const json o = read_json(out / "optimum.json");
  EXPECT_EQ(o["pareto"], "pareto.json");
  EXPECT_EQ(o["best"]["design_point"], p["knee"]["design_point"]);
  const std::string csv = read_text(out / "pareto.csv");
  EXPECT_EQ(csv.rfind("label,role,design_point,feasible,on_front,collective,"
                      "max of max_down_tip_pct_R,max of max_up_tip_pct_R\n",
                      0),
            0u)
      << csv;
  const std::string knee_label = p["knee"]["label"];
  EXPECT_NE(csv.find(std::string("\n").append(knee_label).append(",knee")), std::string::npos)
      << csv;
  EXPECT_NE(csv.find("\nbaseline,baseline,0,"), std::string::npos) << csv;
  EXPECT_NE(read_text(out / "pareto.gp").find("set title 'tiny <study> & \"quotes\"'"),
            std::string::npos);
  EXPECT_NE(read_text(out / "summary.txt").find("Pareto front (pagmo_nsga2)"), std::string::npos);
}

TEST_F(StudyCommandTest, AThreeObjectiveFrontIsDrawnAsAScatterPlotMatrix) {
  const json edits = {
      {"objective", nullptr},
      {"objectives",
       {{{"metric", "max_down_tip_pct_R"}, {"aggregate", "max"}},
        {{"metric", "max_up_tip_pct_R"}, {"aggregate", "max"}},
        {{"aggregate", "design_variable"}, {"variable", "collective"}}}},
      {"driver",
       {{"algorithm", "pagmo_nsga2"},
        {"population", 8},
        {"generations", 1},
        {"levels", nullptr},
        {"max_evaluations", nullptr}}}};
  const fs::path out = dir_ / "out";
  const auto r = run_cli({"study", study(edits).string(), "--out", out.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string script = read_text(out / "pareto.gp");
  EXPECT_NE(script.find("set multiplot layout 3,3"), std::string::npos) << script;
  EXPECT_NE(script.find("'value of collective'"), std::string::npos) << script;
  // gnuplot ran the script without complaint (a failed plot leaves a log and "(not drawn)").
  EXPECT_EQ(r.out.find("(not drawn)"), std::string::npos) << r.out << r.err;
  EXPECT_TRUE(fs::exists(out / "pareto.svg"));
  // The tiny case's upward deflection is the same for every design: gnuplot may warn of an
  // empty range (and widens it), nothing else.
  if (fs::exists(out / "pareto_gnuplot.log")) {
    std::istringstream log(read_text(out / "pareto_gnuplot.log"));
    for (std::string line; std::getline(log, line);) {
      EXPECT_TRUE(line.empty() || line.rfind("Warning: empty", 0) == 0) << line;
    }
  }
}

}  // namespace
}  // namespace bladesail::cli
