// An interrupted `bladesail shol` (issue 12): SIGINT/SIGTERM mark every output
// incomplete and exit 130/143; `--resume` reuses the transients recorded in
// DIR/shol.sqlite and ends with the results of an uninterrupted sweep; records
// of other inputs are never reused; an existing record needs --resume.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "support/scratch_dir.hpp"

#include "unit/cli/tiny_inputs.hpp"

extern char** environ;

namespace bladesail::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::read_text;
using testing::run_cli;

class SholResumeTest : public bladesail::testing::ScratchDirTest {
 protected:
  /// Two directions and two initial azimuths: a 0 kt pass of 2 transients,
  /// then passes of 4 (an interruption can fall inside a pass).
  fs::path shol(const std::string& file, const json& edits = json::object()) {
    json e{{"directions_deg", {0.0, 90.0}}, {"initial_azimuths_deg", {0.0, 180.0}}};
    e.merge_patch(edits);
    return testing::write_tiny_shol(dir_, file, "s", e);
  }
};

json read_json(const fs::path& file) { return json::parse(read_text(file)); }

/// shol.json less what differs between two runs of the same sweep: dates,
/// wall times and how many transients were reused.
json comparable(json j) {
  j["provenance"].erase("date_utc");
  j["statistics"].erase("wall_time_s");
  j["statistics"].erase("reused_transients");
  for (json& point : j["points"]) {
    for (json& run : point["runs"]) {
      if (run["metrics"].is_object() && run["metrics"].contains("solver")) {
        run["metrics"]["solver"].erase("wall_time_s");
      }
    }
  }
  return j;
}

const char* const kCsvs[] = {"shol.csv", "shol_envelope.csv", "shol_points.csv"};

TEST_F(SholResumeTest, AnInterruptedSholIsMarkedIncompleteAndResumesToTheUninterruptedResult) {
  const fs::path s = shol("s.json");
  const fs::path full = dir_ / "full", part = dir_ / "part";
  const testing::CliResult reference = run_cli({"shol", s.string(), "--out", full.string()});
  ASSERT_EQ(reference.code, kExitOk) << reference.err;
  const json reference_json = read_json(full / "shol.json");
  ASSERT_TRUE(reference_json["complete"].get<bool>());
  ASSERT_GT(reference_json["statistics"]["transients"].get<int>(), 3);
  EXPECT_EQ(reference_json["statistics"]["reused_transients"], 0);
  EXPECT_EQ(read_text(full / "shol.csv").rfind("direction_deg,", 0), 0u);  // no comment

  // SIGINT after 3 transients: the 0 kt pass (2) and one of the second pass.
  const testing::CliResult stopped =
      run_cli({"shol", s.string(), "--out", part.string(), "--interrupt-after", "3"});
  EXPECT_EQ(stopped.code, 130) << stopped.err;
  const std::string resume =
      "bladesail shol " + s.string() + " --out " + part.string() + " --resume";
  EXPECT_NE(stopped.err.find("interrupted by SIGINT"), std::string::npos) << stopped.err;
  EXPECT_NE(stopped.err.find(resume), std::string::npos) << stopped.err;
  const json partial = read_json(part / "shol.json");
  EXPECT_FALSE(partial["complete"].get<bool>());
  EXPECT_TRUE(partial["interrupted"].get<bool>());
  EXPECT_EQ(partial["resume_command"], resume);
  // The second pass's points were left unfinished: only the 0 kt point is kept.
  EXPECT_EQ(partial["statistics"]["transients"], 2);
  EXPECT_EQ(partial["points"].size(), 1u);
  for (const char* csv : kCsvs) {
    EXPECT_EQ(
        read_text(part / csv).rfind("# INCOMPLETE: interrupted, resume with " + resume + "\n", 0),
        0u)
        << csv << ":\n"
        << read_text(part / csv);
  }
  EXPECT_NE(read_text(part / "shol.gp").find("'s (incomplete)'"), std::string::npos);

  // A partial envelope is not drawn as a finished one by --compare.
  const testing::CliResult compared =
      run_cli({"shol", shol("c.json", {{"directions_deg", {0.0}}}).string(), "--out",
               (dir_ / "cmp").string(), "--compare", part.string()});
  ASSERT_EQ(compared.code, kExitOk) << compared.err;
  EXPECT_NE(compared.err.find("holds an incomplete sweep"), std::string::npos) << compared.err;
  EXPECT_NE(read_text(dir_ / "cmp/shol.gp").find("title 's (incomplete)'"), std::string::npos);

  // --resume: the 3 recorded transients reused, the result the uninterrupted one.
  const testing::CliResult resumed =
      run_cli({"shol", s.string(), "--out", part.string(), "--resume"});
  ASSERT_EQ(resumed.code, kExitOk) << resumed.err;
  const json done = read_json(part / "shol.json");
  EXPECT_TRUE(done["complete"].get<bool>());
  EXPECT_FALSE(done["interrupted"].get<bool>());
  EXPECT_FALSE(done.contains("resume_command"));
  EXPECT_EQ(done["statistics"]["reused_transients"], 3);
  EXPECT_EQ(comparable(done), comparable(reference_json));
  for (const char* csv : kCsvs) EXPECT_EQ(read_text(part / csv), read_text(full / csv)) << csv;
  EXPECT_EQ(read_text(part / "shol.gp"), read_text(full / "shol.gp"));

  // Resuming a finished sweep recomputes nothing.
  ASSERT_EQ(run_cli({"shol", s.string(), "--out", part.string(), "--resume"}).code, kExitOk);
  EXPECT_EQ(read_json(part / "shol.json")["statistics"]["reused_transients"],
            reference_json["statistics"]["transients"]);
}

TEST_F(SholResumeTest, ResumeReusesOnlyTransientsOfTheSameInputs) {
  const fs::path out = dir_ / "out";
  ASSERT_EQ(run_cli({"shol", shol("a.json").string(), "--out", out.string()}).code, kExitOk);
  // Another collective: every transient differs, none is reused.
  const testing::CliResult other =
      run_cli({"shol", shol("b.json", {{"controls", {{"collective_deg", 3.0}}}}).string(), "--out",
               out.string(), "--resume"});
  ASSERT_EQ(other.code, kExitOk) << other.err;
  const json b = read_json(out / "shol.json");
  EXPECT_EQ(b["statistics"]["reused_transients"], 0);
  EXPECT_EQ(b["provenance"]["completed"]["shol"]["controls"]["collective_deg"], 3.0);
  // Other criteria only: the transients are the same, the 0 kt ones at least reused.
  const testing::CliResult criteria =
      run_cli({"shol", shol("c.json", {{"criteria", {{"max_down_tip_pct_R", 4.5}}}}).string(),
               "--out", out.string(), "--resume"});
  ASSERT_EQ(criteria.code, kExitOk) << criteria.err;
  EXPECT_GE(read_json(out / "shol.json")["statistics"]["reused_transients"].get<int>(), 2);
}

TEST_F(SholResumeTest, AnExistingRecordWithoutResumeIsRefused) {
  const fs::path s = shol("s.json");
  const fs::path out = dir_ / "out";
  ASSERT_EQ(run_cli({"shol", s.string(), "--out", out.string()}).code, kExitOk);
  ASSERT_TRUE(fs::exists(out / "shol.sqlite"));
  const std::string before = read_text(out / "shol.json");
  const auto start = std::chrono::steady_clock::now();
  const testing::CliResult again = run_cli({"shol", s.string(), "--out", out.string()});
  EXPECT_EQ(again.code, kExitBadInput);
  EXPECT_NE(again.err.find((out / "shol.sqlite").string()), std::string::npos) << again.err;
  EXPECT_NE(again.err.find("--resume"), std::string::npos) << again.err;
  EXPECT_EQ(again.out, "");
  EXPECT_EQ(read_text(out / "shol.json"), before);  // nothing touched
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 5.0);
}

#ifdef BLADESAIL_EXE
TEST_F(SholResumeTest, SigtermToARunningSholExits143WithIncompleteOutputs) {
  // One direction, safe everywhere: one transient per pass over 0, 2, ...,
  // 20 kt, so the sweep is still running when its first results appear.
  const fs::path s = testing::write_tiny_shol(dir_, "s.json", "s",
                                              {{"speed_step_kt", 2},
                                               {"speed_tolerance_kt", 2},
                                               {"criteria", {{"max_down_tip_pct_R", 1000.0}}},
                                               {"operation", {{"revolutions", 40}}}});
  const fs::path out = dir_ / "out";
  const std::string err_file = (dir_ / "err.txt").string();
  std::vector<std::string> args{BLADESAIL_EXE, "shol", s.string(), "--out", out.string()};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, err_file.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t child = 0;
  ASSERT_EQ(posix_spawn(&child, BLADESAIL_EXE, &actions, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&actions);
  // shol.json appears after the first pass: the sweep has passes left.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (!fs::exists(out / "shol.json") && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  ASSERT_EQ(::kill(child, SIGTERM), 0);
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status)) << "ended by signal " << WTERMSIG(status);
  EXPECT_EQ(WEXITSTATUS(status), 143) << read_text(err_file);
  EXPECT_NE(read_text(err_file).find("interrupted by SIGTERM"), std::string::npos)
      << read_text(err_file);
  const json partial = read_json(out / "shol.json");
  EXPECT_FALSE(partial["complete"].get<bool>());
  EXPECT_TRUE(partial["interrupted"].get<bool>());
  EXPECT_EQ(read_text(out / "shol_envelope.csv").rfind("# INCOMPLETE: interrupted", 0), 0u);
  const testing::CliResult resumed =
      run_cli({"shol", s.string(), "--out", out.string(), "--resume"});
  ASSERT_EQ(resumed.code, kExitOk) << resumed.err;
  const json done = read_json(out / "shol.json");
  EXPECT_TRUE(done["complete"].get<bool>());
  EXPECT_GE(done["statistics"]["reused_transients"].get<int>(), 1);
  EXPECT_EQ(done["envelope"][0]["limit_kt"], 20.0);
}
#endif

}  // namespace
}  // namespace bladesail::cli
