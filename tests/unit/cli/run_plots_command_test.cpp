// `bladesail run --plots/--no-plots` and `bladesail shol --no-plots`: the run
// plots drawn beside the results and named on the results line, none with
// --no-plots or after a failed run (an earlier run's removed), and without
// gnuplot on PATH one note, the scripts kept and exit 0.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/scoped_env.hpp"
#include "support/scratch_dir.hpp"

#include "core/process.hpp"
#include "unit/cli/tiny_inputs.hpp"

namespace bladesail::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::read_text;
using testing::run_cli;

bool have_gnuplot() { return run_process({"gnuplot", {"--version"}, {}, {}, {}}).succeeded(); }

/// The plots of the tiny case (one articulated blade, no coupled hub).
const std::vector<std::string> kStems{"tip_vs_time", "tip_vs_speed", "hinge_angles",
                                      "rotor_speed", "root_moments", "rotor_torque"};

using bladesail::testing::ScopedEnv;

/// The files of `dir` that are plots: scripts, SVGs, extracts, gnuplot logs.
std::vector<std::string> plot_files(const fs::path& dir) {
  std::vector<std::string> out;
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
    const std::string n = e.path().filename().string();
    const std::string ext = e.path().extension().string();
    if (ext == ".gp" || ext == ".svg" || ext == ".log" || n == "hinge_stops.csv") out.push_back(n);
  }
  return out;
}

class RunPlotsCommand : public bladesail::testing::ScratchDirTest {};

TEST_F(RunPlotsCommand, ARunDrawsItsPlotsAndNamesThem) {
  const fs::path out = dir_ / "out";
  const testing::CliResult r =
      run_cli({"run", testing::write_tiny_case(dir_, "c.json").string(), "--out", out.string()});
  ASSERT_EQ(r.code, kExitOk) << r.err;
  for (const std::string& s : kStems) EXPECT_TRUE(fs::exists(out / (s + ".gp"))) << s;
  EXPECT_EQ(json::parse(read_text(out / "metrics.json"))["tip_clearance_pct_R"], 18.0);
  if (!have_gnuplot()) GTEST_SKIP() << "gnuplot is not installed (CI installs gnuplot-nox)";
  EXPECT_EQ(r.err, "");
  for (const std::string& s : kStems) {
    EXPECT_NE(read_text(out / (s + ".svg")).find("<svg"), std::string::npos) << s;
    EXPECT_NE(r.out.find(out.string() + "/" + s + ".svg"), std::string::npos) << r.out;
  }
  EXPECT_NE(r.out.find("history.csv, plots: " + out.string() + "/tip_vs_time.svg"),
            std::string::npos)
      << r.out;
}

TEST_F(RunPlotsCommand, NoPlotsWritesNoneAndRemovesAnEarlierRunsPlots) {
  const fs::path out = dir_ / "out";
  const std::string c = testing::write_tiny_case(dir_, "c.json").string();
  ASSERT_EQ(run_cli({"run", c, "--out", out.string()}).code, kExitOk);
  ASSERT_FALSE(plot_files(out).empty());
  const testing::CliResult r = run_cli({"run", c, "--out", out.string(), "--no-plots"});
  ASSERT_EQ(r.code, kExitOk) << r.err;
  EXPECT_EQ(plot_files(out), std::vector<std::string>{});
  EXPECT_TRUE(fs::exists(out / "history.csv"));
  EXPECT_EQ(r.out.find("plots"), std::string::npos) << r.out;
}

TEST_F(RunPlotsCommand, WithoutGnuplotOneNoteTheScriptsKeptAndExitZero) {
  const fs::path out = dir_ / "out";
  const std::string c = testing::write_tiny_case(dir_, "c.json").string();
  testing::CliResult r;
  {
    const ScopedEnv no_gnuplot("PATH", (dir_ / "no_programs_here").c_str());
    r = run_cli({"run", c, "--out", out.string()});
  }
  EXPECT_EQ(r.code, kExitOk) << r.err;
  EXPECT_EQ(r.err,
            "bladesail run: gnuplot not found: the plots are not drawn; install "
            "gnuplot-nox, then run `gnuplot NAME.gp` in " +
                out.string() + "\n");
  for (const std::string& s : kStems) {
    EXPECT_TRUE(fs::exists(out / (s + ".gp"))) << s;
    EXPECT_FALSE(fs::exists(out / (s + ".svg"))) << s;
  }
  EXPECT_NE(r.out.find("plot scripts: " + out.string() + "/tip_vs_time.gp"), std::string::npos)
      << r.out;
}

TEST_F(RunPlotsCommand, AFailedRunLeavesNoPlots) {
  const fs::path out = dir_ / "out";
  ASSERT_EQ(
      run_cli({"run", testing::write_tiny_case(dir_, "c.json").string(), "--out", out.string()})
          .code,
      kExitOk);
  ASSERT_FALSE(plot_files(out).empty());
  // A violent run-up (0 → 100 %NR in 0.2 s) throws the lag hinge past the
  // 30° of the small-angle model: the run fails.
  std::ofstream(dir_ / "fast.csv") << "time_s,rotor_speed_pct\n0,0\n0.2,100\n";
  const fs::path failing = testing::write_tiny_case(dir_, "f.json",
                                                    {{"operation",
                                                      {{"type", "engage"},
                                                       {"profile", (dir_ / "fast.csv").string()},
                                                       {"rotor_speed_pct", nullptr},
                                                       {"revolutions", nullptr}}}});
  const testing::CliResult r = run_cli({"run", failing.string(), "--out", out.string()});
  ASSERT_EQ(r.code, kExitFailed) << r.err << r.out;
  EXPECT_EQ(json::parse(read_text(out / "metrics.json"))["status"], "failed");
  EXPECT_EQ(plot_files(out), std::vector<std::string>{});
  EXPECT_FALSE(fs::exists(out / "history.csv"));
}

TEST_F(RunPlotsCommand, SholNoPlotsWritesTheScriptButDrawsNothing) {
  const fs::path out = dir_ / "out";
  const testing::CliResult r =
      run_cli({"shol", testing::write_tiny_shol(dir_, "s.json", "s").string(), "--out",
               out.string(), "--no-plots"});
  ASSERT_EQ(r.code, kExitOk) << r.err;
  EXPECT_TRUE(fs::exists(out / "shol.gp"));
  EXPECT_FALSE(fs::exists(out / "shol.svg"));
  EXPECT_EQ(r.err.find("gnuplot"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("(not drawn)"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace bladesail::cli
