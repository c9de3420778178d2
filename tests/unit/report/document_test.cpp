// The report of synthetic output folders: one well-formed, self-contained
// file (no script, no URL, no stylesheet link) whose links all resolve,
// whose every input text is escaped, and whose sections hold the numbers of
// their input files. Plots: a folder's script is redrawn beside the report
// and inlined, or, without gnuplot, a visible note stands in its place.
#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "report/document.hpp"
#include "support/html_check.hpp"
#include "support/scratch_dir.hpp"
#include "synthetic_folders.hpp"

namespace bladesail::report {
namespace {

namespace fs = std::filesystem;
using namespace testing;  // NOLINT: the synthetic folders, in a test file
using bladesail::testing::attribute_values;
using bladesail::testing::read_text;
using bladesail::testing::table_rows;
using bladesail::testing::well_formed_error;

const std::string kNasty = "<script>alert(1)</script> \"q\" 'a' & b";

class ScopedPath {
 public:
  explicit ScopedPath(const std::string& value) {
    if (const char* old = std::getenv("PATH")) old_ = old;
    ::setenv("PATH", value.c_str(), 1);
  }
  ~ScopedPath() { old_ ? ::setenv("PATH", old_->c_str(), 1) : ::unsetenv("PATH"); }

 private:
  std::optional<std::string> old_;
};

bool gnuplot_on_path() {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  std::string d;
  while (std::getline(dirs, d, ':')) {
    std::error_code ec;
    if (!d.empty() && fs::exists(fs::path(d) / "gnuplot", ec)) return true;
  }
  return false;
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string percent_decode(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '%' && i + 2 < s.size()) {
      out += static_cast<char>(std::stoi(s.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      out += s[i];
    }
  }
  return out;
}

class DocumentTest : public bladesail::testing::ScratchDirTest {
 protected:
  /// A collection of every kind, every user text holding kNasty.
  void make_all() {
    make_run(dir_ / "in" / "run", kNasty);
    make_failed_run(dir_ / "in" / "failed", kNasty);
    make_shol(dir_ / "in" / "shols" / "shol", kNasty);
    make_study(dir_ / "in" / "study", kNasty);
    make_study(dir_ / "in" / "pareto", kNasty, true);
    make_regress(dir_ / "in" / "regress", kNasty);
  }
  std::string report(const fs::path& dir, ReportOutcome* outcome = nullptr) {
    std::ostringstream err;
    const ReportOutcome r = write_report(dir, dir_ / "out" / "r.html", err);
    if (outcome) *outcome = r;
    err_ = err.str();
    return read_text(r.file);
  }
  std::string err_;
};

TEST_F(DocumentTest, InputTextsAreEscapedAndNoScriptOrExternalReferenceExists) {
  make_all();
  const std::string html = report(dir_ / "in");
  EXPECT_EQ(well_formed_error(html), "");
  const std::string l = lower(html);
  for (const char* bad : {"<script", "http:", "https:", "<link", "<iframe", "<img", " src="}) {
    EXPECT_EQ(l.find(bad), std::string::npos) << bad;
  }
  const std::string escaped =
      "&lt;script&gt;alert(1)&lt;/script&gt; &quot;q&quot; &#39;a&#39; &amp; b";
  EXPECT_NE(html.find("Run: " + escaped), std::string::npos);
  EXPECT_NE(html.find("SHOL: " + escaped), std::string::npos);
  EXPECT_NE(html.find("Study: " + escaped), std::string::npos);
  EXPECT_NE(html.find("Newton diverged: " + escaped), std::string::npos);  // failure reason
  EXPECT_NE(html.find(escaped + " a</td>"), std::string::npos);            // variable name
  EXPECT_NE(html.find("objective moved: " + escaped), std::string::npos);  // regress reason
}

TEST_F(DocumentTest, EveryLinkResolvesAndTheContentsLinkEverySection) {
  make_all();
  const std::string html = report(dir_ / "in");
  const std::vector<std::string> ids = attribute_values(html, "id");
  int anchors = 0, files = 0;
  for (const std::string& href : attribute_values(html, "href")) {
    if (href.rfind("#", 0) == 0) {
      ++anchors;
      EXPECT_NE(std::find(ids.begin(), ids.end(), href.substr(1)), ids.end()) << href;
    } else {
      ++files;
      EXPECT_TRUE(fs::exists(dir_ / "out" / percent_decode(href))) << href;
    }
  }
  // Contents: the collection, shols/, and 6 output folders; the collections' own lists.
  EXPECT_EQ(anchors, 8 + 6 + 1) << html;
  EXPECT_GT(files, 6);
  for (int s = 1; s <= 8; ++s) {
    std::string section = "<section id=\"s";
    section += std::to_string(s) + "\"";
    EXPECT_NE(html.find(section), std::string::npos) << s;
  }
}

TEST_F(DocumentTest, TheStudyListsEveryVariableWithItsBoundsAndTheOneAtABound) {
  make_study(dir_ / "in", "s");
  const auto rows = table_rows(report(dir_ / "in"), "variables");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"s a", "0.6", "0.88", "0.85", "0.6", "at bound"}));
  EXPECT_EQ(rows[1], (std::vector<std::string>{"b", "20", "100", "50", "42.2", ""}));
  const auto cases = table_rows(read_text(dir_ / "out" / "r.html"), "cases");
  ASSERT_EQ(cases.size(), 2u);
  EXPECT_EQ(cases[0], (std::vector<std::string>{"c1", "s", "1", "21.3", "18.2"}));
  EXPECT_EQ(cases[1], (std::vector<std::string>{"c2", "two", "2", "failed: s", "15"}));
  const auto constraints = table_rows(read_text(dir_ / "out" / "r.html"), "constraints");
  ASSERT_EQ(constraints.size(), 1u);
  EXPECT_EQ(constraints[0].back(), "inactive");
  const auto failed = table_rows(read_text(dir_ / "out" / "r.html"), "failed-points");
  ASSERT_EQ(failed.size(), 1u);
  EXPECT_EQ(failed[0], (std::vector<std::string>{"1", "failed", "s, \"x\"\nline 2"}));
}

TEST_F(DocumentTest, TheParetoFrontTableHoldsEveryDesignAndTheBaseline) {
  make_study(dir_ / "in", "s", true);
  const auto rows = table_rows(report(dir_ / "in"), "pareto");
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"P1", "front", "1", "yes", "yes", "18.2", "5114",
                                               "30", "0.7"}));
  EXPECT_EQ(rows[2][0], "baseline");
  EXPECT_NE(read_text(dir_ / "out" / "r.html").find("P1 (design point 1, distance 0.5)"),
            std::string::npos);
}

TEST_F(DocumentTest, TheRegressTableHasOneRowPerQuantityWithItsVerdict) {
  make_regress(dir_ / "in", "two");
  const std::string html = report(dir_ / "in" / "");  // a trailing '/' still names the folder
  EXPECT_NE(html.find("<h2>Regression: in</h2>"), std::string::npos);
  const auto rows = table_rows(html, "regress");
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0],
            (std::vector<std::string>{"one", "objective", "21.03", "21.03", "0.1", "PASS"}));
  EXPECT_EQ(rows[1][5], "PASS");
  EXPECT_EQ(rows[2], (std::vector<std::string>{"two", "objective", "10", "12", "0.1", "FAIL"}));
  EXPECT_NE(html.find("FAIL two (two.json): objective moved: two"), std::string::npos);
}

TEST_F(DocumentTest, TheSholSectionGivesTheLimitPerDirectionAndWhatSetIt) {
  make_shol(dir_ / "in", "s", false);
  const std::string html = report(dir_ / "in");
  const auto rows = table_rows(html, "envelope");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0][0], "0");
  EXPECT_EQ(rows[0][1], "35.5");
  EXPECT_EQ(rows[0][3], "max_down_tip_pct_R");
  EXPECT_EQ(rows[0][4], "40 kt: az 0 deg, seed 1: max_down_tip_pct_R");
  EXPECT_EQ(rows[1][1], "50");
  EXPECT_EQ(table_rows(html, "failures").at(0).back(), "diverged: s");
  EXPECT_NE(html.find("INCOMPLETE sweep (interrupted)"), std::string::npos);
}

TEST_F(DocumentTest, TheRunShowsItsMetricsWithWhereTheyOccurAndItsInputs) {
  make_run(dir_ / "in", "c");
  const std::string html = report(dir_ / "in");
  const auto rotor = table_rows(html, "rotor");
  ASSERT_GE(rotor.size(), 3u);
  EXPECT_EQ(rotor[0], (std::vector<std::string>{"max_down_tip_pct_R", "11.5", "", "", ""}));
  EXPECT_EQ(rotor[2], (std::vector<std::string>{"rotor_aero_torque_N_m / max", "3963.5", "25.7",
                                                "99.8", "102.6"}));
  const auto blade = table_rows(html, "blade");
  EXPECT_NE(
      std::find(blade.begin(), blade.end(),
                std::vector<std::string>{"max_down_tip_pct_R", "11.5", "4.1", "13.2", "344.4"}),
      blade.end());
  const auto inputs = table_rows(html, "keys");
  EXPECT_NE(std::find(inputs.begin(), inputs.end(),
                      std::vector<std::string>{"Wind", "40 kt from 300 deg"}),
            inputs.end());
}

TEST_F(DocumentTest, AFailedRunShowsItsStatusAndReasonAndNoNumbers) {
  make_failed_run(dir_ / "in", "c");
  const std::string html = report(dir_ / "in");
  EXPECT_NE(html.find("Status: failed"), std::string::npos);
  EXPECT_NE(html.find("Reason: Newton diverged: c (at t = 2.5 s)"), std::string::npos);
  EXPECT_TRUE(table_rows(html, "metrics").empty());
}

/// A study folder named "s" whose cases.gp draws cases.csv (one case).
void make_study_with_cases_plot(const fs::path& dir) {
  make_study(dir, "s");
  write_text(dir / "cases.csv", "case,name,weight,baseline,best\nc1,s,1,21.3,18.2\n");
  write_text(dir / "cases.gp",
             "set datafile separator ','\nset terminal svg\nset output 'cases.svg'\n"
             "plot 'cases.csv' skip 1 using 0:4 with points\n");
}

TEST_F(DocumentTest, WithoutGnuplotTheReportIsWrittenWithANoteWhereEachPlotWouldBe) {
  make_study_with_cases_plot(dir_ / "in");
  ReportOutcome r;
  std::string html;
  {
    const ScopedPath no_gnuplot((dir_ / "no_programs_here").string());
    html = report(dir_ / "in", &r);
  }
  EXPECT_EQ(r.plots, 1);
  EXPECT_EQ(r.not_drawn, 1);
  EXPECT_NE(html.find("Plot not drawn"), std::string::npos);
  EXPECT_NE(err_.find("gnuplot could not draw cases.svg"), std::string::npos) << err_;
  // The script and its data are beside the report, ready to be drawn.
  EXPECT_TRUE(fs::exists(r.files_dir / "s1_study" / "cases.gp"));
  EXPECT_TRUE(fs::exists(r.files_dir / "s1_study" / "cases.csv"));
  EXPECT_EQ(well_formed_error(html), "");
}

TEST_F(DocumentTest, AScriptIsCopiedWithTheDataItNamesInsideItsFolderOnly) {
  make_study(dir_ / "in", "s", true);
  write_text(dir_ / "in" / "pareto_shol" / "knee" / "shol_envelope.csv", "0,1\n");
  write_text(dir_ / "outside.csv", "0,1\n");
  write_text(dir_ / "in" / "pareto_shol.gp",
             "# 'commented.csv'\nset output 'pareto_shol.svg'\n"
             "plot 'pareto_shol/knee/shol_envelope.csv' using 1:2 title 'it''s', \\\n"
             "     '../outside.csv' using 1:2, '/etc/hostname.csv' using 1:2\n");
  ReportOutcome r;
  {
    const ScopedPath no_gnuplot((dir_ / "no_programs_here").string());
    (void)report(dir_ / "in", &r);
  }
  const fs::path copy = r.files_dir / "s1_pareto";
  EXPECT_TRUE(fs::exists(copy / "pareto_shol.gp"));
  EXPECT_TRUE(fs::exists(copy / "pareto_shol" / "knee" / "shol_envelope.csv"));
  EXPECT_FALSE(fs::exists(r.files_dir / "outside.csv"));
  EXPECT_EQ(r.not_drawn, 1);
}

TEST_F(DocumentTest, WithGnuplotAFolderPlotIsRedrawnBesideTheReportAndInlined) {
  if (!gnuplot_on_path()) GTEST_SKIP() << "gnuplot is not installed";
  make_study_with_cases_plot(dir_ / "in");
  ReportOutcome r;
  const std::string html = report(dir_ / "in", &r);
  EXPECT_EQ(r.not_drawn, 0) << err_;
  EXPECT_TRUE(fs::exists(r.files_dir / "s1_study" / "cases.svg"));
  EXPECT_NE(html.find("<svg"), std::string::npos);
  EXPECT_NE(html.find("id=\"s1p1-gnuplot_canvas\""), std::string::npos);
  EXPECT_EQ(well_formed_error(html), "");
}

TEST_F(DocumentTest, AnUnrecognizedFolderWritesNothing) {
  fs::create_directories(dir_ / "in");
  std::ostringstream err;
  EXPECT_THROW((void)write_report(dir_ / "in", dir_ / "in" / "report.html", err), InputError);
  EXPECT_FALSE(fs::exists(dir_ / "in" / "report.html"));
}

}  // namespace
}  // namespace bladesail::report
