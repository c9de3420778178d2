// A full disk (a small tmpfs mounted by the test; root only, label `root`):
// `bladesail run` exits 1 with the reason and the results of the previous run
// in the folder stay as they were. Skipped when not root or when mounting is
// not permitted (e.g. in an unprivileged container).
#include <sys/mount.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "optim/recorder.hpp"
#include "unit/cli/tiny_inputs.hpp"

namespace bladesail::cli {
namespace {

namespace fs = std::filesystem;
using testing::read_text;

class DiskFullTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (geteuid() != 0) GTEST_SKIP() << "needs root to mount a tmpfs";
    dir_ = fs::temp_directory_path() / "bladesail_disk_full_test";
    if (fs::exists(dir_ / "disk")) ::umount2((dir_ / "disk").c_str(), MNT_DETACH);
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "disk");
    if (::mount("tmpfs", (dir_ / "disk").c_str(), "tmpfs", 0, "size=1m") != 0) {
      GTEST_SKIP() << "cannot mount a tmpfs here: " << std::strerror(errno);
    }
    mounted_ = true;
  }
  void TearDown() override {
    if (mounted_) ::umount2((dir_ / "disk").c_str(), MNT_DETACH);
    if (!dir_.empty()) fs::remove_all(dir_);
  }

  /// Fills the tmpfs: writes until the file system refuses.
  void fill_disk() const {
    std::ofstream filler(dir_ / "disk" / "filler", std::ios::binary);
    const std::string block(4096, 'f');
    while (filler.write(block.data(), static_cast<std::streamsize>(block.size()))) {
    }
  }

  fs::path dir_;
  bool mounted_ = false;
};

TEST_F(DiskFullTest, AWriteToAFullDiskExitsOneAndLeavesThePreviousResults) {
  const fs::path out = dir_ / "disk" / "out";
  const fs::path first = testing::write_tiny_case(dir_, "first.json", {{"name", "first"}});
  // --no-plots: the folder then holds the two results only.
  const testing::CliResult ok =
      testing::run_cli({"run", first.string(), "--out", out.string(), "--no-plots"});
  ASSERT_EQ(ok.code, kExitOk) << ok.err;
  const std::string metrics = read_text(out / "metrics.json");
  const std::string history = read_text(out / "history.csv");
  ASSERT_NE(metrics.find("\"first\""), std::string::npos);

  fill_disk();
  const fs::path second = testing::write_tiny_case(dir_, "second.json", {{"name", "second"}});
  const testing::CliResult full =
      testing::run_cli({"run", second.string(), "--out", out.string(), "--no-plots"});
  EXPECT_EQ(full.code, kExitFailed) << full.err;
  EXPECT_NE(full.err.find("No space left on device"), std::string::npos) << full.err;
  EXPECT_NE(full.err.find(out.string()), std::string::npos) << full.err;
  EXPECT_EQ(read_text(out / "metrics.json"), metrics);
  EXPECT_EQ(read_text(out / "history.csv"), history);
  for (const fs::directory_entry& e : fs::directory_iterator(out)) {
    const std::string name = e.path().filename().string();
    EXPECT_TRUE(name == "metrics.json" || name == "history.csv") << name;
  }
}

TEST_F(DiskFullTest, TheEvaluationRecorderOnAFullDiskThrowsAndKeepsItsRows) {
  const fs::path file = dir_ / "disk" / "r.sqlite";
  const std::string kept = optim::evaluation_key({{"kept", 1}});
  {
    optim::EvaluationRecorder r(file);
    r.record({kept, optim::EvaluationStatus::kCompleted, "", {{"v", 1}}, 1.0});
    fill_disk();
    const std::string big(256 * 1024, 'p');  // needs pages the disk no longer has
    try {
      r.record({optim::evaluation_key({{"lost", 1}}),
                optim::EvaluationStatus::kCompleted,
                "",
                {{"v", big}},
                1.0});
      FAIL() << "a row was written to a full disk";
    } catch (const OutputError& e) {
      EXPECT_NE(std::string(e.what()).find("full"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
    }
  }
  fs::remove(dir_ / "disk" / "filler");
  optim::EvaluationRecorder again(file);
  ASSERT_TRUE(again.lookup(kept));
  EXPECT_EQ(again.lookup(kept)->payload["v"], 1);
  EXPECT_EQ(again.size(), 1u);
}

}  // namespace
}  // namespace bladesail::cli
