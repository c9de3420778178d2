// The report in a real browser (label `browser`, `make test-browser`, which
// installs Debian's chromium): the report of bundled examples is rendered
// by headless Chromium; the screenshot must not be blank, the page must log
// no console message (no script runs and nothing is fetched, so any message
// is a failure such as a resource that did not load), the DOM Chromium built
// must hold every inlined plot, and every link and image of the file must
// resolve (a fragment to an id of the page, a relative path to a file or
// result folder beside it; nothing absolute: the report is self-contained).
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "browser/cli/png_image.hpp"
#include "core/process.hpp"
#include "support/scratch_dir.hpp"
#include "unit/cli/tiny_inputs.hpp"

namespace bladesail::cli {
namespace {

namespace fs = std::filesystem;
using bladesail::testing::PngImage;
using bladesail::testing::read_png;
using testing::kSourceRoot;
using testing::read_text;
using testing::run_cli;

class ReportInBrowser : public bladesail::testing::ScratchDirTest {
 protected:
  /// Runs headless Chromium on `page` with `extra` arguments; its stdout and
  /// stderr go to dir_/<name>.out and .err.
  ProcessResult chromium(const fs::path& page, const std::string& name,
                         const std::vector<std::string>& extra) {
    std::vector<std::string> args{"--headless",
                                  "--no-sandbox",
                                  "--disable-gpu",
                                  "--disable-dev-shm-usage",
                                  "--no-first-run",
                                  "--hide-scrollbars",
                                  "--user-data-dir=" + (dir_ / ("profile_" + name)).string(),
                                  "--window-size=1200,2400"};
    args.insert(args.end(), extra.begin(), extra.end());
    args.push_back("file://" + fs::absolute(page).string());
    return run_process({"chromium", args, dir_, dir_ / (name + ".out"), dir_ / (name + ".err")});
  }

  PngImage screenshot(const fs::path& page, const std::string& name) {
    const fs::path png = dir_ / (name + ".png");
    const ProcessResult r = chromium(page, name, {"--screenshot=" + png.string()});
    EXPECT_TRUE(r.succeeded()) << r.describe() << "\n" << read_text(dir_ / (name + ".err"));
    return read_png(png);
  }
};

/// How many pixels differ from the most common colour (the background).
std::size_t non_background_pixels(const PngImage& img) {
  std::map<std::uint32_t, std::size_t> count;
  for (std::uint32_t c : img.rgb) ++count[c];
  std::size_t background = 0;
  for (const auto& [colour, n] : count) background = std::max(background, n);
  return img.rgb.size() - background;
}

/// The values of every href="..." and src="..." attribute of `html`.
std::vector<std::string> references(const std::string& html) {
  static const std::regex kAttribute(R"re(\s(?:href|src|xlink:href)\s*=\s*"([^"]*)")re");
  std::vector<std::string> out;
  for (auto it = std::sregex_iterator(html.begin(), html.end(), kAttribute);
       it != std::sregex_iterator(); ++it) {
    out.push_back((*it)[1]);
  }
  return out;
}

std::size_t occurrences(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// The decoder and the screenshot path themselves, on a page of one known colour.
TEST_F(ReportInBrowser, SolidPageScreenshotIsThatColour) {
  const fs::path page = dir_ / "solid.html";
  std::ofstream(page) << "<!DOCTYPE html><html><head><style>html,body{margin:0;height:100%;"
                         "background:#12a456}</style></head><body></body></html>\n";
  const PngImage img = screenshot(page, "solid");
  ASSERT_TRUE(img.error.empty()) << img.error;
  EXPECT_EQ(img.width, 1200);
  EXPECT_EQ(img.height, 2400);
  EXPECT_EQ(std::count(img.rgb.begin(), img.rgb.end(), 0x12a456u),
            static_cast<std::ptrdiff_t>(img.rgb.size()));
}

TEST_F(ReportInBrowser, ReportOfBundledExamplesRendersWithEveryPlotAndLink) {
  const fs::path runs = dir_ / "results";
  const std::string examples = (kSourceRoot / "studies/examples").string();
  for (const char* name : {"h46_engage_linear", "gimbal_engage_lqr"}) {
    const testing::CliResult r = run_cli(
        {"run", examples + "/" + name + ".json", "--out", (runs / name).string(), "--no-plots"});
    ASSERT_EQ(r.code, kExitOk) << r.err;
  }
  const testing::CliResult shol = run_cli({"shol", examples + "/shol_h46_linear.json", "--out",
                                           (runs / "shol").string(), "--threads", "2"});
  ASSERT_EQ(shol.code, kExitOk) << shol.err;
  const fs::path page = dir_ / "report.html";
  const testing::CliResult report = run_cli({"report", runs.string(), "--out", page.string()});
  ASSERT_EQ(report.code, kExitOk) << report.err;
  const std::string html = read_text(page);
  const std::size_t plots = occurrences(html, "<svg");
  ASSERT_GE(plots, 4u) << "the runs' time histories and the SHOL polar are inlined";

  // Every reference resolves, and none leaves the folder.
  for (const std::string& ref : references(html)) {
    ASSERT_FALSE(ref.empty());
    EXPECT_EQ(ref.find("://"), std::string::npos) << ref;
    EXPECT_NE(ref.rfind("//", 0), 0u) << ref;
    if (ref[0] == '#') {
      EXPECT_NE(html.find("id=\"" + ref.substr(1) + "\""), std::string::npos) << ref;
    } else {
      EXPECT_TRUE(fs::exists(page.parent_path() / ref)) << ref;  // a file or a result folder
    }
  }

  // Chromium builds the whole DOM and logs nothing.
  const ProcessResult dom =
      chromium(page, "dom", {"--dump-dom", "--enable-logging=stderr", "--v=1"});
  ASSERT_TRUE(dom.succeeded()) << dom.describe();
  const std::string tree = read_text(dir_ / "dom.out");
  EXPECT_EQ(occurrences(tree, "<svg"), plots);
  EXPECT_GT(occurrences(tree, "<path"), 10u * plots) << "the plots' curves are in the DOM";
  const std::string log = read_text(dir_ / "dom.err");
  EXPECT_EQ(log.find("CONSOLE"), std::string::npos) << log;
  EXPECT_EQ(log.find("Failed to load"), std::string::npos) << log;
  EXPECT_EQ(log.find("Not allowed to load"), std::string::npos) << log;
  // Every file the browser loaded exists and lies beside the page.
  static const std::regex kLoaded(R"re(FileURLLoader::Start: file://(\S+))re");
  int loaded = 0;
  for (auto it = std::sregex_iterator(log.begin(), log.end(), kLoaded);
       it != std::sregex_iterator(); ++it, ++loaded) {
    const fs::path file = (*it)[1].str();
    EXPECT_TRUE(fs::is_regular_file(file)) << file;
    EXPECT_EQ(file.string().rfind(dir_.string(), 0), 0u) << file;
  }
  EXPECT_GE(loaded, 1) << "the log names the loaded page (--v=1)";

  // The page is drawn: well over 2 % of the first screen is not background
  // (text, tables and the first plots), in many colours (the curves).
  const PngImage img = screenshot(page, "report");
  ASSERT_TRUE(img.error.empty()) << img.error;
  EXPECT_GT(non_background_pixels(img), img.rgb.size() / 50);
  const std::set<std::uint32_t> colours(img.rgb.begin(), img.rgb.end());
  EXPECT_GT(colours.size(), 16u);
}

}  // namespace
}  // namespace bladesail::cli
