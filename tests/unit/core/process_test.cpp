// Running programs without a shell (core/process.hpp): arguments reach the
// program verbatim, the working folder and the redirections hold, a missing
// program is a clear result rather than an exception.
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "support/scratch_dir.hpp"

#include "core/process.hpp"

namespace bladesail {
namespace {

namespace fs = std::filesystem;

using testing::read_text;

class ProcessTest : public bladesail::testing::ScratchDirTest {
 protected:
};

TEST_F(ProcessTest, ArgumentsReachTheProgramVerbatimAndNothingIsExecuted) {
  const std::vector<std::string> args{"a b", "'q'", "\"d\"", "`touch M1`", "$(touch M2);", "!x\ny"};
  const ProcessResult r = run_process({"echo", args, dir_, "out.txt", "err.txt"});
  ASSERT_TRUE(r.succeeded()) << r.describe();
  EXPECT_EQ(read_text(dir_ / "out.txt"), "a b 'q' \"d\" `touch M1` $(touch M2); !x\ny\n");
  EXPECT_FALSE(fs::exists(dir_ / "M1"));
  EXPECT_FALSE(fs::exists(dir_ / "M2"));
  EXPECT_EQ(read_text(dir_ / "err.txt"), "");
}

TEST_F(ProcessTest, RunsInTheWorkingFolderAndReportsTheExitStatus) {
  fs::create_directories(dir_ / "with 'quote'");
  const ProcessResult pwd = run_process({"pwd", {}, dir_ / "with 'quote'", "here.txt", {}});
  ASSERT_TRUE(pwd.succeeded()) << pwd.describe();
  EXPECT_EQ(read_text(dir_ / "with 'quote'" / "here.txt"),
            fs::canonical(dir_ / "with 'quote'").string() + "\n");
  const ProcessResult ls = run_process({"ls", {"no such file"}, dir_, {}, "ls.err"});
  EXPECT_EQ(ls.outcome, ProcessResult::Outcome::kExited);
  EXPECT_NE(ls.exit_code, 0);
  EXPECT_FALSE(ls.succeeded());
  EXPECT_NE(read_text(dir_ / "ls.err").find("no such file"), std::string::npos);
  EXPECT_EQ(run_process({"false", {}, {}, {}, {}}).describe(), "exited with status 1");
}

TEST_F(ProcessTest, AMissingProgramOrFolderIsAResultWithAReason) {
  const ProcessResult missing = run_process({"bladesail-no-such-program", {}, dir_, {}, {}});
  EXPECT_EQ(missing.outcome, ProcessResult::Outcome::kNotFound);
  EXPECT_NE(missing.describe().find("bladesail-no-such-program"), std::string::npos);
  EXPECT_NE(missing.describe().find("No such file or directory"), std::string::npos);
  const ProcessResult no_dir = run_process({"true", {}, dir_ / "gone", {}, {}});
  EXPECT_FALSE(no_dir.succeeded());
  EXPECT_NE(no_dir.describe(), "");
  const ProcessResult no_log = run_process({"true", {}, {}, {}, dir_ / "gone" / "log"});
  EXPECT_EQ(no_log.outcome, ProcessResult::Outcome::kNotStarted);
  EXPECT_NE(no_log.describe().find((dir_ / "gone" / "log").string()), std::string::npos);
}

}  // namespace
}  // namespace bladesail
