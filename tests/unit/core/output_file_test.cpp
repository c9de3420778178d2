// The atomic, checked writer and the output-folder check (core/output_file.hpp):
// on every failure the old file stays as it was, no temporary file is left,
// and the error names the path and the operating system's reason.
#include <sys/resource.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "support/scratch_dir.hpp"

#include "core/error.hpp"
#include "core/output_file.hpp"

namespace bladesail {
namespace {

namespace fs = std::filesystem;

using testing::read_text;

class OutputFileTest : public bladesail::testing::ScratchDirTest {
 protected:
  /// The names in dir_, to see that no temporary file was left behind.
  std::vector<std::string> names() const {
    std::vector<std::string> n;
    for (const fs::directory_entry& e : fs::directory_iterator(dir_)) {
      n.push_back(e.path().filename().string());
    }
    std::sort(n.begin(), n.end());
    return n;
  }

  /// The message of the OutputError `write` throws ("" if none).
  template <class F>
  static std::string output_error(F write) {
    try {
      write();
    } catch (const OutputError& e) {
      return e.what();
    }
    return "";
  }
};

TEST_F(OutputFileTest, ReplacesTheTargetWithTheNewBytes) {
  write_file_atomic(dir_ / "a.json", "old\n");
  write_file_atomic(dir_ / "a.json", std::string(100000, 'x'));
  EXPECT_EQ(read_text(dir_ / "a.json"), std::string(100000, 'x'));
  AtomicFile f(dir_ / "a.json");
  f.stream() << "streamed " << 42 << "\n";
  EXPECT_EQ(read_text(dir_ / "a.json"), std::string(100000, 'x'));  // nothing before commit()
  f.commit();
  EXPECT_EQ(read_text(dir_ / "a.json"), "streamed 42\n");
  EXPECT_EQ(names(), std::vector<std::string>{"a.json"});
}

TEST_F(OutputFileTest, AnAbandonedFileLeavesTheOldOneUntouched) {
  write_file_atomic(dir_ / "a.csv", "old\n");
  {
    AtomicFile f(dir_ / "a.csv");
    f.stream() << "half a table";
  }  // destroyed without commit(), as when an exception passes
  EXPECT_EQ(read_text(dir_ / "a.csv"), "old\n");
  EXPECT_EQ(names(), std::vector<std::string>{"a.csv"});
}

TEST_F(OutputFileTest, AMissingFolderIsAnErrorNamingThePathAndTheReason) {
  const fs::path target = dir_ / "gone" / "metrics.json";
  const std::string why = output_error([&] { write_file_atomic(target, "x"); });
  EXPECT_NE(why.find(target.string()), std::string::npos) << why;
  EXPECT_NE(why.find("No such file or directory"), std::string::npos) << why;
}

TEST_F(OutputFileTest, AFailedRenameLeavesTheOldTargetAndNoTemporaryFile) {
  // The target is a non-empty folder: rename(2) refuses to replace it.
  fs::create_directories(dir_ / "shol.json");
  std::ofstream(dir_ / "shol.json" / "keep") << "kept\n";
  const std::string why = output_error([&] { write_file_atomic(dir_ / "shol.json", "new"); });
  EXPECT_NE(why.find((dir_ / "shol.json").string()), std::string::npos) << why;
  EXPECT_NE(why.find("renaming"), std::string::npos) << why;
  EXPECT_EQ(read_text(dir_ / "shol.json" / "keep"), "kept\n");
  EXPECT_EQ(names(), std::vector<std::string>{"shol.json"});
}

TEST_F(OutputFileTest, AFailedWriteLeavesTheOldFileAndNoTemporaryFile) {
  // A file size limit makes write(2) fail part-way (EFBIG), as a full disk
  // does (ENOSPC; that case is the root-only tmpfs test).
  write_file_atomic(dir_ / "history.csv", "old\n");
  rlimit old{};
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &old), 0);
  const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
  rlimit small = old;
  small.rlim_cur = 4096;
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
  const std::string why =
      output_error([&] { write_file_atomic(dir_ / "history.csv", std::string(65536, 'x')); });
  setrlimit(RLIMIT_FSIZE, &old);
  std::signal(SIGXFSZ, old_handler);
  EXPECT_NE(why.find((dir_ / "history.csv").string()), std::string::npos) << why;
  EXPECT_NE(why.find("File too large"), std::string::npos) << why;
  EXPECT_EQ(read_text(dir_ / "history.csv"), "old\n");
  EXPECT_EQ(names(), std::vector<std::string>{"history.csv"});
}

/// The message of the InputError prepare_output_dir throws ("" if none).
std::string prepare_error(const fs::path& dir) {
  try {
    prepare_output_dir(dir, "--out");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST_F(OutputFileTest, PrepareCreatesTheFolderAndLeavesNoProbe) {
  EXPECT_EQ(prepare_error(dir_ / "a" / "b"), "");
  EXPECT_TRUE(fs::is_directory(dir_ / "a" / "b"));
  EXPECT_TRUE(fs::is_empty(dir_ / "a" / "b"));
  EXPECT_EQ(prepare_error(dir_ / "a" / "b"), "");  // an existing folder is fine
}

TEST_F(OutputFileTest, PrepareRefusesWhatCannotHoldResults) {
  std::ofstream(dir_ / "file") << "x";
  const std::string file = prepare_error(dir_ / "file");
  EXPECT_NE(file.find("--out: \"" + (dir_ / "file").string() + "\""), std::string::npos) << file;
  EXPECT_NE(file.find("not a folder"), std::string::npos) << file;
  const std::string under = prepare_error(dir_ / "file" / "sub");
  EXPECT_NE(under.find("cannot be created"), std::string::npos) << under;
  EXPECT_NE(under.find("Not a directory"), std::string::npos) << under;
  EXPECT_NE(prepare_error("/proc/bladesail_no_such_out"), "");
  EXPECT_NE(prepare_error(""), "");
  EXPECT_EQ(read_text(dir_ / "file"), "x");
}

TEST_F(OutputFileTest, PrepareRefusesAFolderWithoutWritePermission) {
  if (geteuid() == 0) GTEST_SKIP() << "root may write anywhere";
  fs::create_directories(dir_ / "ro");
  fs::permissions(dir_ / "ro", fs::perms::owner_read | fs::perms::owner_exec);
  const std::string why = prepare_error(dir_ / "ro");
  fs::permissions(dir_ / "ro", fs::perms::owner_all);
  EXPECT_NE(why.find("Permission denied"), std::string::npos) << why;
}

}  // namespace
}  // namespace bladesail
