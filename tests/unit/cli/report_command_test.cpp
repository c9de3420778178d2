// `bladesail report` on real output folders of tiny transients (a run and
// two one-direction SHOL sweeps, the second compared with the first, made
// once for the suite): exit codes, the default report file, a report
// elsewhere whose links still resolve, and the run without gnuplot.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

#include <gtest/gtest.h>

#include "cli/app.hpp"
#include "support/html_check.hpp"
#include "tiny_inputs.hpp"

namespace bladesail::cli {
namespace {

namespace fs = std::filesystem;
using bladesail::testing::attribute_values;
using bladesail::testing::table_rows;
using bladesail::testing::well_formed_error;
using testing::read_text;
using testing::run_cli;

class ReportCommandTest : public ::testing::Test {
 protected:
  /// DIR/run, DIR/base (SHOL) and DIR/compared (SHOL --compare DIR/base), once.
  static void SetUpTestSuite() {
    // One folder per process: ctest runs each test in a process of its own.
    dir_ =
        fs::temp_directory_path() / ("bladesail_ReportCommandTest_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "in");
    const fs::path c = testing::write_tiny_case(dir_, "case.json");
    const fs::path s = testing::write_tiny_shol(dir_, "shol.json", "tiny <b>SHOL</b>");
    const fs::path in = dir_ / "in";
    ASSERT_EQ(run_cli({"run", c.string(), "--out", (in / "run").string()}).code, 0);
    ASSERT_EQ(run_cli({"shol", s.string(), "--out", (in / "base").string()}).code, 0);
    ASSERT_EQ(run_cli({"shol", s.string(), "--out", (in / "compared").string(), "--compare",
                       (in / "base").string()})
                  .code,
              0);
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  static fs::path dir_;
};

fs::path ReportCommandTest::dir_;

TEST_F(ReportCommandTest, ARunFolderGetsItsReportBesideIt) {
  const auto r = run_cli({"report", (dir_ / "in" / "run").string()});
  ASSERT_EQ(r.code, kExitOk) << r.err;
  const fs::path file = dir_ / "in" / "run" / "report.html";
  EXPECT_NE(r.out.find(file.string()), std::string::npos) << r.out;
  const std::string html = read_text(file);
  EXPECT_EQ(well_formed_error(html), "");
  EXPECT_NE(html.find("Run: tiny case"), std::string::npos);
  EXPECT_NE(html.find("Status: completed"), std::string::npos);
}

TEST_F(ReportCommandTest, AFolderOfFoldersWrittenElsewhereHasEveryLinkResolving) {
  const fs::path file = dir_ / "elsewhere" / "all.html";
  const auto r = run_cli({"report", (dir_ / "in").string(), "--out", file.string()});
  ASSERT_EQ(r.code, kExitOk) << r.err;
  const std::string html = read_text(file);
  EXPECT_EQ(well_formed_error(html), "");
  // gnuplot's own SVGs inlined: still no URL, no script.
  EXPECT_EQ(html.find("http:"), std::string::npos);
  EXPECT_EQ(html.find("<script"), std::string::npos);
  for (const std::string& href : attribute_values(html, "href")) {
    if (href[0] != '#') {
      EXPECT_TRUE(fs::exists(file.parent_path() / href)) << href;
    }
  }
  // One direction per SHOL: one row each; the compared sweep says so.
  EXPECT_EQ(table_rows(html, "envelope").size(), 2u);
  EXPECT_NE(html.find("SHOL: tiny &lt;b&gt;SHOL&lt;/b&gt;"), std::string::npos);
  EXPECT_NE(html.find("the envelopes compared (--compare)"), std::string::npos);
  EXPECT_TRUE(fs::exists(dir_ / "elsewhere" / "all_files" / "s3_shol" / "shol.gp"));
  EXPECT_TRUE(fs::exists(dir_ / "elsewhere" / "all_files" / "s3_shol" / "shol_compare_1.csv"));
}

TEST_F(ReportCommandTest, WithoutGnuplotTheReportIsWrittenAndStderrSaysSo) {
  const char* old = std::getenv("PATH");
  const std::string saved = old ? old : "";
  ::setenv("PATH", (dir_ / "no_programs_here").c_str(), 1);
  const auto r =
      run_cli({"report", (dir_ / "in" / "base").string(), "--out", (dir_ / "np.html").string()});
  ::setenv("PATH", saved.c_str(), 1);
  EXPECT_EQ(r.code, kExitOk) << r.err;
  EXPECT_NE(r.err.find("1 of 1 plots not drawn"), std::string::npos) << r.err;
  EXPECT_NE(read_text(dir_ / "np.html").find("Plot not drawn"), std::string::npos);
}

TEST_F(ReportCommandTest, AFolderThatIsNoOutputFolderExitsTwoNamingIt) {
  fs::create_directories(dir_ / "nothing");
  const auto r = run_cli({"report", (dir_ / "nothing").string()});
  EXPECT_EQ(r.code, kExitBadInput);
  EXPECT_NE(r.err.find((dir_ / "nothing").string() + ": is not a bladesail output folder"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "nothing" / "report.html"));
}

}  // namespace
}  // namespace bladesail::cli
