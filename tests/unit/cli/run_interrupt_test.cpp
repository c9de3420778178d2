// An interrupted `bladesail run` (SIGINT through the hidden --interrupt-at-s
// hook, which raises it once the transient passes that time): exit 130,
// metrics.json "interrupted" with where and when and no results, and no
// history or plot of an earlier run left beside it; no progress line when
// stderr is not a terminal.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "support/scratch_dir.hpp"

#include "unit/cli/tiny_inputs.hpp"

namespace bladesail::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::kSourceRoot;
using testing::read_text;
using testing::run_cli;

class RunInterrupt : public bladesail::testing::ScratchDirTest {};

TEST_F(RunInterrupt, StopsAtTheStepWritesInterruptedAndExits130) {
  const std::string example = (kSourceRoot / "studies/examples/h46_engage_linear.json").string();
  const fs::path out = dir_ / "run";
  // An earlier, finished run in the folder: its history and plots must go.
  ASSERT_EQ(run_cli({"run", example, "--out", out.string()}).code, kExitOk);
  ASSERT_TRUE(fs::exists(out / "history.csv"));
  ASSERT_TRUE(fs::exists(out / "tip_vs_time.gp"));

  const testing::CliResult r =
      run_cli({"run", example, "--out", out.string(), "--interrupt-at-s", "5"});
  EXPECT_EQ(r.code, 130) << r.err;
  EXPECT_NE(r.out.find("INTERRUPTED at t = 5.0"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("exit 130: interrupted at t = 5.0"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find('\r'), std::string::npos) << "no progress line off a terminal";
  const json m = json::parse(read_text(out / "metrics.json"));
  EXPECT_EQ(m["status"], "interrupted");
  EXPECT_NE(m["failure"]["reason"].get<std::string>().find("interrupted"), std::string::npos);
  // Stopped after the step that passed 5 s (history rows are 0.02 s apart,
  // the driver's steps shorter).
  EXPECT_GE(m["failure"]["time_s"].get<double>(), 5.0);
  EXPECT_LT(m["failure"]["time_s"].get<double>(), 5.05);
  EXPECT_TRUE(m["max_down_tip_pct_R"].is_null());
  EXPECT_TRUE(m["blades"].is_null());
  EXPECT_FALSE(fs::exists(out / "history.csv"));
  EXPECT_FALSE(fs::exists(out / "tip_vs_time.gp"));
  EXPECT_FALSE(fs::exists(out / "tip_vs_time.svg"));
}

TEST_F(RunInterrupt, TorqueDrivenRunStopsInItsFirstIteration) {
  const std::string example = (kSourceRoot / "studies/examples/h46_engage_torque.json").string();
  const testing::CliResult r =
      run_cli({"run", example, "--out", (dir_ / "run").string(), "--interrupt-at-s", "3"});
  EXPECT_EQ(r.code, 130) << r.err;
  const json m = json::parse(read_text(dir_ / "run/metrics.json"));
  EXPECT_EQ(m["status"], "interrupted");
  EXPECT_LT(m["failure"]["time_s"].get<double>(), 3.05);
}

}  // namespace
}  // namespace bladesail::cli
