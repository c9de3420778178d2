// The output and process side of the command line (issue 12): no shell, names
// and paths as data in plot scripts, every exception a clear exit 1 or 2, an
// unusable --out refused before any computation, stale plots removed, failed
// SHOL transients listed, drawn apart and failing the command by default.
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <new>
#include <optional>

#include <gtest/gtest.h>

#include "support/scoped_env.hpp"
#include "support/scratch_dir.hpp"

#include "core/error.hpp"
#include "core/process.hpp"
#include "unit/cli/tiny_inputs.hpp"

namespace bladesail::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::kSourceRoot;
using testing::read_text;
using testing::run_cli;

bool have_gnuplot() { return run_process({"gnuplot", {"--version"}, {}, {}, {}}).succeeded(); }

class OutputTest : public bladesail::testing::ScratchDirTest {
 protected:
};

// ------------------------------------------------------------ exceptions

TEST(RunGuarded, EveryExceptionBecomesOneMessageAndExitOneOrTwo) {
  struct Case {
    std::function<int()> body;
    int code;
    std::string says;
  };
  const std::vector<Case> cases{
      {[]() -> int { throw std::bad_alloc(); }, kExitFailed, "out of memory"},
      {[]() -> int {
         throw fs::filesystem_error("cannot create", fs::path("/x/y"),
                                    std::make_error_code(std::errc::not_a_directory));
       },
       kExitFailed, "/x/y"},
      {[]() -> int { return json(1).get<std::string>().size(); }, kExitBadInput, "JSON value"},
      {[]() -> int { return json::parse("[1e400]").size(); }, kExitBadInput, "JSON value"},
      {[]() -> int { throw OutputError("cannot write a: No space left on device"); }, kExitFailed,
       "No space left on device"},
      {[]() -> int { throw InputError("f.json", "/a", "expected a number"); }, kExitBadInput,
       "f.json: /a: expected a number"},
      {[]() -> int { throw std::logic_error("oops"); }, kExitFailed, "internal error: oops"},
      {[]() -> int { throw 42; }, kExitFailed, "unknown exception"},
  };
  for (const Case& c : cases) {
    std::ostringstream stream;
    EXPECT_EQ(run_guarded(c.body, stream), c.code) << stream.str();
    const std::string err = stream.str();
    EXPECT_NE(err.find(c.says), std::string::npos) << err;
    // One message, one line.
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  }
}

// ------------------------------------------------------------ unusable --out

TEST_F(OutputTest, AnUnusableOutFolderIsRefusedBeforeAnyComputation) {
  // The run would take minutes (thousands of revolutions): refused within
  // seconds, it was refused before computing.
  const fs::path long_case =
      testing::write_tiny_case(dir_, "long.json", {{"operation", {{"revolutions", 20000}}}});
  const fs::path long_shol = testing::write_tiny_shol(dir_, "long_shol.json", "long",
                                                      {{"operation", {{"revolutions", 20000}}}});
  const fs::path section = kSourceRoot / "studies/examples/section_step.json";
  const fs::path rotor = kSourceRoot / "data/rotors/h46.json";
  std::ofstream(dir_ / "a_file") << "not a folder\n";
  for (const fs::path& bad :
       {dir_ / "a_file", dir_ / "a_file" / "sub", fs::path("/proc/bladesail_no_such_out")}) {
    for (const std::vector<std::string>& args :
         {std::vector<std::string>{"run", long_case.string(), "--out", bad.string()},
          {"shol", long_shol.string(), "--out", bad.string()},
          {"aero", section.string(), "--out", bad.string()},
          {"modal", rotor.string(), "--speeds-pct", "0", "--out", bad.string()}}) {
      SCOPED_TRACE(args[0] + " --out " + bad.string());
      const auto start = std::chrono::steady_clock::now();
      const testing::CliResult r = run_cli(args);
      const double seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      EXPECT_EQ(r.code, kExitBadInput) << r.err;
      EXPECT_NE(r.err.find("--out: \"" + bad.string() + "\""), std::string::npos) << r.err;
      EXPECT_EQ(r.out, "");
      EXPECT_LT(seconds, 10.0);
    }
  }
  EXPECT_EQ(read_text(dir_ / "a_file"), "not a folder\n");
}

TEST_F(OutputTest, RunWritesItsResultsAndNoTemporaryFiles) {
  const fs::path c = testing::write_tiny_case(dir_, "case.json");
  const testing::CliResult r = run_cli({"run", c.string(), "--out", (dir_ / "out").string()});
  ASSERT_EQ(r.code, kExitOk) << r.err;
  EXPECT_EQ(json::parse(read_text(dir_ / "out/metrics.json"))["case"], "tiny case");
  EXPECT_EQ(read_text(dir_ / "out/history.csv").rfind("time_s,rotor_speed_pct,", 0), 0u);
  for (const fs::directory_entry& e : fs::directory_iterator(dir_ / "out")) {
    EXPECT_NE(e.path().filename().string()[0], '.') << e.path();
  }
}

// ------------------------------------------------------------ no shell, names as data

/// Every file named MARKER* under `root` (recursively) or in the current folder.
std::vector<fs::path> markers(const fs::path& root) {
  std::vector<fs::path> found;
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(root)) {
    if (e.path().filename().string().rfind("MARKER", 0) == 0) found.push_back(e.path());
  }
  for (const fs::directory_entry& e : fs::directory_iterator(fs::current_path())) {
    if (e.path().filename().string().rfind("MARKER", 0) == 0) found.push_back(e.path());
  }
  return found;
}

TEST_F(OutputTest, ShellAndGnuplotSyntaxInNamesAndPathsIsDrawnAsTextAndRunsNothing) {
  if (!have_gnuplot()) GTEST_SKIP() << "gnuplot is not installed (CI installs gnuplot-nox)";
  // Quotes, backquotes, $(...), ;, new lines (which end a gnuplot command and
  // make "!..." a shell escape) and gnuplot macros, in the SHOL names, in the
  // --out folder and in the --compare folder.
  const std::string other_name = "cmp's \"x\" `touch MARKER1` $(touch MARKER2)\n!touch MARKER3 @a";
  const std::string name =
      "it's \"q\" `touch MARKER4` $(touch MARKER5); !touch MARKER6\n!touch "
      "MARKER7 & <b>";
  const std::string nasty = "a'b\"c`touch MARKER8`$(touch MARKER9);d!e\n!touch MARKERA f";
  const fs::path other = dir_ / ("compare " + nasty);
  const fs::path out = dir_ / ("out " + nasty);
  const testing::CliResult first =
      run_cli({"shol", testing::write_tiny_shol(dir_, "other.json", other_name).string(), "--out",
               other.string()});
  ASSERT_EQ(first.code, kExitOk) << first.err;
  const testing::CliResult r =
      run_cli({"shol", testing::write_tiny_shol(dir_, "this.json", name).string(), "--out",
               out.string(), "--compare", other.string()});
  ASSERT_EQ(r.code, kExitOk) << r.err;
  EXPECT_EQ(r.err.find("gnuplot could not draw"), std::string::npos) << r.err;
  EXPECT_TRUE(markers(dir_).empty()) << markers(dir_).front();
  for (const fs::path& m : markers(dir_)) fs::remove(m);
  // The plot exists and shows both names as text (new lines removed; gnuplot
  // writes & and < as XML references).
  ASSERT_TRUE(fs::exists(out / "shol.svg"));
  EXPECT_FALSE(fs::exists(out / "shol_gnuplot.log"));
  const std::string svg = read_text(out / "shol.svg");
  EXPECT_NE(svg.find("it's \"q\" `touch MARKER4` $(touch MARKER5); !touch MARKER6!touch MARKER7 "
                     "&amp; &lt;b"),
            std::string::npos);
  EXPECT_NE(svg.find("cmp's \"x\" `touch MARKER1` $(touch MARKER2)!touch MARKER3 @a"),
            std::string::npos);
  // The overlay was copied into the output folder: the script names no outside path.
  EXPECT_TRUE(fs::exists(out / "shol_compare_1.csv"));
  EXPECT_EQ(read_text(out / "shol.gp").find(other.string()), std::string::npos);
}

TEST_F(OutputTest, ACompareFolderWithoutResultsIsBadInput) {
  fs::create_directories(dir_ / "empty");
  const testing::CliResult r =
      run_cli({"shol", testing::write_tiny_shol(dir_, "s.json", "s").string(), "--out",
               (dir_ / "out").string(), "--compare", (dir_ / "empty").string()});
  EXPECT_EQ(r.code, kExitBadInput);
  EXPECT_NE(r.err.find((dir_ / "empty" / "shol.json").string()), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "out"));  // refused before anything was created
}

// ------------------------------------------------------------ stale plots

using bladesail::testing::ScopedEnv;

TEST_F(OutputTest, APlotThatCannotBeDrawnLeavesNoOldPlot) {
  const fs::path out = dir_ / "out";
  fs::create_directories(out);
  for (const char* f :
       {"shol.svg", "shol_gnuplot.log", "shol_compare_3.csv", "shol_compare_x.csv"}) {
    std::ofstream(out / f) << "from an earlier run\n";
  }
  const fs::path shol = testing::write_tiny_shol(dir_, "s.json", "s");
  testing::CliResult r;
  {
    const ScopedEnv no_gnuplot("PATH", (dir_ / "no_programs_here").c_str());
    r = run_cli({"shol", shol.string(), "--out", out.string()});
  }
  EXPECT_EQ(r.code, kExitOk) << r.err;
  EXPECT_NE(r.err.find("gnuplot could not draw shol.svg"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("(not drawn)"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(out / "shol.svg"));
  EXPECT_FALSE(fs::exists(out / "shol_gnuplot.log"));
  EXPECT_FALSE(fs::exists(out / "shol_compare_3.csv"));
  EXPECT_TRUE(fs::exists(out / "shol_compare_x.csv"));  // not ours: left alone
  EXPECT_TRUE(fs::exists(out / "shol.gp"));
  EXPECT_TRUE(fs::exists(out / "shol.json"));
}

TEST_F(OutputTest, ModalFanPlotDrawsARotorNameWithQuotesAndBackslashesAsText) {
  if (!have_gnuplot()) GTEST_SKIP() << "gnuplot is not installed (CI installs gnuplot-nox)";
  json rotor;
  std::ifstream(testing::write_tiny_rotor(dir_)) >> rotor;
  rotor["name"] =
      "it's \"q\" \\' \\\\ back\\slash `touch MARKERB` $(touch MARKERC)\n!touch MARKERD";
  std::ofstream(dir_ / "named.json") << rotor.dump(1);
  const fs::path out = dir_ / "out";
  const testing::CliResult r = run_cli(
      {"modal", (dir_ / "named.json").string(), "--speeds-pct", "0,50,100", "--out", out.string()});
  ASSERT_EQ(r.code, kExitOk) << r.err;
  // gnuplot ran the script to its end (exit 0): no note, no log, the plot.
  EXPECT_EQ(r.err.find("gnuplot could not draw"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out / "fan_gnuplot.log"));
  EXPECT_TRUE(markers(dir_).empty()) << markers(dir_).front();
  const std::string svg = read_text(out / "fan.svg");
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("it's \"q\" \\' \\\\ back\\slash `touch MARKERB` $(touch MARKERC)!touch "
                     "MARKERD"),
            std::string::npos);
}

TEST_F(OutputTest, ModalWithoutGnuplotKeepsTheScriptAndSaysSo) {
  const fs::path out = dir_ / "out";
  fs::create_directories(out);
  std::ofstream(out / "fan.svg") << "from an earlier run\n";
  const fs::path rotor = testing::write_tiny_rotor(dir_);
  testing::CliResult r;
  {
    const ScopedEnv no_gnuplot("PATH", (dir_ / "no_programs_here").c_str());
    r = run_cli({"modal", rotor.string(), "--speeds-pct", "0,100", "--out", out.string()});
  }
  EXPECT_EQ(r.code, kExitOk) << r.err;
  EXPECT_NE(r.err.find("gnuplot could not draw fan.svg"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out / "fan.svg"));
  EXPECT_TRUE(fs::exists(out / "fan.gp"));
  EXPECT_TRUE(fs::exists(out / "fan.csv"));
}

// ------------------------------------------------------------ failed transients

/// A SHOL whose every transient fails: a periodic start that may not take a
/// single revolution to settle.
json failing_edits() { return {{"initial", {{"type", "periodic"}, {"max_revolutions", 0.5}}}}; }

TEST_F(OutputTest, FailedTransientsFailTheCommandByDefaultAndAreListedWithTheirReasons) {
  const fs::path out = dir_ / "out";
  const testing::CliResult r =
      run_cli({"shol", testing::write_tiny_shol(dir_, "s.json", "s", failing_edits()).string(),
               "--out", out.string()});
  EXPECT_EQ(r.code, kExitFailed) << r.err;
  EXPECT_NE(r.err.find("transient(s) failed and were counted unsafe"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("\"failure_policy\" is \"fail\""), std::string::npos) << r.err;
  const json j = json::parse(read_text(out / "shol.json"));
  EXPECT_EQ(j["failure_policy"], "fail");
  ASSERT_FALSE(j["failures"].empty());
  const std::string reason = j["failures"][0]["reason"];
  EXPECT_FALSE(reason.empty());
  EXPECT_NE(r.err.find(reason), std::string::npos) << r.err;
  EXPECT_EQ(j["failures"].size(), j["statistics"]["failed_transients"].get<std::size_t>());
  // shol_points.csv marks them, and the plot draws them apart from
  // criterion exceedances, with a legend entry.
  EXPECT_NE(read_text(out / "shol_points.csv").find(",failed\n"), std::string::npos);
  EXPECT_NE(read_text(out / "shol_points.csv").find(",1\n"), std::string::npos);
  const std::string gp = read_text(out / "shol.gp");
  EXPECT_NE(gp.find("$7 == 1"), std::string::npos);
  EXPECT_NE(gp.find("'transient failed (counted unsafe)'"), std::string::npos);
  EXPECT_NE(gp.find("'criterion exceeded'"), std::string::npos);
  if (have_gnuplot()) {
    EXPECT_NE(read_text(out / "shol.svg").find("transient failed (counted unsafe)"),
              std::string::npos);
  }
}

TEST_F(OutputTest, TheReportPolicyAcceptsFailedTransientsButStillListsThem) {
  json edits = failing_edits();
  edits["failure_policy"] = "report";
  const testing::CliResult r =
      run_cli({"shol", testing::write_tiny_shol(dir_, "s.json", "s", edits).string(), "--out",
               (dir_ / "out").string()});
  EXPECT_EQ(r.code, kExitOk) << r.err;
  EXPECT_NE(r.err.find("transient(s) failed and were counted unsafe"), std::string::npos) << r.err;
  EXPECT_EQ(json::parse(read_text(dir_ / "out/shol.json"))["failure_policy"], "report");
}

TEST_F(OutputTest, AMistypedFailurePolicyIsBadInput) {
  const testing::CliResult r = run_cli(
      {"shol",
       testing::write_tiny_shol(dir_, "s.json", "s", {{"failure_policy", "ignore"}}).string(),
       "--out", (dir_ / "out").string()});
  EXPECT_EQ(r.code, kExitBadInput);
  EXPECT_NE(r.err.find("/failure_policy"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace bladesail::cli
