// The evaluation recorder (optim/recorder.hpp): rows survive closing and a
// killed process, keys separate inputs, and every bad file is a clear error.
#include "optim/recorder.hpp"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "support/scratch_dir.hpp"

#include "core/error.hpp"

namespace bladesail::optim {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

class RecorderTest : public bladesail::testing::ScratchDirTest {
 protected:
};

RecordedEvaluation completed(const std::string& key) {
  return {key, EvaluationStatus::kCompleted, "", json{{"tip", 0.1 + 0.2}, {"n", 3}}, 1.25};
}

TEST_F(RecorderTest, ARecordedEvaluationIsFoundWithEverythingStored) {
  EvaluationRecorder r(dir_ / "r.sqlite");
  EXPECT_EQ(r.size(), 0u);
  const std::string a = evaluation_key({{"case", 1}});
  const std::string b = evaluation_key({{"case", 2}});
  r.record(completed(a));
  r.record({b, EvaluationStatus::kFailed, "diverged at 1.5 s", json(nullptr), 0.5});
  EXPECT_EQ(r.size(), 2u);
  const std::optional<RecordedEvaluation> ea = r.lookup(a);
  ASSERT_TRUE(ea);
  EXPECT_EQ(ea->key, a);
  EXPECT_EQ(ea->status, EvaluationStatus::kCompleted);
  EXPECT_EQ(ea->failure, "");
  EXPECT_EQ(ea->payload["tip"].get<double>(), 0.1 + 0.2);  // exact: doubles round-trip
  EXPECT_EQ(ea->payload["n"], 3);
  EXPECT_EQ(ea->wall_time_s, 1.25);
  const std::optional<RecordedEvaluation> eb = r.lookup(b);
  ASSERT_TRUE(eb);
  EXPECT_EQ(eb->status, EvaluationStatus::kFailed);
  EXPECT_EQ(eb->failure, "diverged at 1.5 s");
  EXPECT_TRUE(eb->payload.is_null());
}

TEST_F(RecorderTest, KeysSeparateInputsAndAnotherKeyFindsNothing) {
  const std::string k = evaluation_key({{"rotor", {{"blades", 4}}}, {"speed_kt", 20.0}});
  EXPECT_EQ(k.size(), 32u);
  EXPECT_EQ(k.find_first_not_of("0123456789abcdef"), std::string::npos);
  EXPECT_EQ(k, evaluation_key({{"speed_kt", 20.0}, {"rotor", {{"blades", 4}}}}));  // canonical
  EXPECT_NE(k, evaluation_key({{"rotor", {{"blades", 4}}}, {"speed_kt", 20.000001}}));
  EXPECT_NE(k, evaluation_key({{"rotor", {{"blades", 5}}}, {"speed_kt", 20.0}}));
  EvaluationRecorder r(dir_ / "r.sqlite");
  r.record(completed(k));
  EXPECT_FALSE(r.lookup(evaluation_key({{"rotor", {{"blades", 5}}}, {"speed_kt", 20.0}})));
  EXPECT_TRUE(r.lookup(k));
}

TEST_F(RecorderTest, RowsSurviveClosingAndReopening) {
  const std::string k = evaluation_key({{"x", 1}});
  {
    EvaluationRecorder r(dir_ / "r.sqlite");
    r.record(completed(k));
  }
  EvaluationRecorder again(dir_ / "r.sqlite");
  EXPECT_EQ(again.size(), 1u);
  ASSERT_TRUE(again.lookup(k));
  EXPECT_EQ(again.lookup(k)->payload["n"], 3);
  // Recording the same key again replaces the row.
  again.record({k, EvaluationStatus::kFailed, "why", json::object(), 2.0});
  EXPECT_EQ(again.size(), 1u);
  EXPECT_EQ(again.lookup(k)->failure, "why");
}

TEST_F(RecorderTest, ARowSurvivesAKilledProcess) {
  const fs::path file = dir_ / "r.sqlite";
  const std::string k = evaluation_key({{"x", 2}});
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    EvaluationRecorder r(file);
    r.record(completed(k));
    ::kill(::getpid(), SIGKILL);  // no close, no destructor, no checkpoint
    ::_exit(3);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status));
  EvaluationRecorder r(file);
  ASSERT_TRUE(r.lookup(k));
  EXPECT_EQ(r.lookup(k)->wall_time_s, 1.25);
}

TEST_F(RecorderTest, ThreadsRecordConcurrently) {
  EvaluationRecorder r(dir_ / "r.sqlite");
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&r, t] {
      for (int i = 0; i < 10; ++i) r.record(completed(evaluation_key({{"t", t}, {"i", i}})));
    });
  }
  for (std::thread& t : threads) t.join();
  EXPECT_EQ(r.size(), 40u);
}

TEST_F(RecorderTest, ACorruptFileIsAClearError) {
  const fs::path file = dir_ / "r.sqlite";
  std::ofstream(file) << std::string(8192, 'x');
  try {
    EvaluationRecorder r(file);
    FAIL() << "a file of x's opened as a record";
  } catch (const OutputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(file.string()), std::string::npos) << what;
    EXPECT_NE(what.find("not a database"), std::string::npos) << what;
  }
  EXPECT_EQ(fs::file_size(file), 8192u);  // left as it was
}

TEST_F(RecorderTest, AFileThatCannotBeCreatedIsAClearError) {
  const fs::path file = dir_ / "no_such_folder" / "r.sqlite";
  try {
    EvaluationRecorder r(file);
    FAIL() << "opened in a missing folder";
  } catch (const OutputError& e) {
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
  }
}

TEST_F(RecorderTest, ARecordInUseIsRefused) {
  const fs::path file = dir_ / "r.sqlite";
  EvaluationRecorder first(file);
  first.record(completed(evaluation_key({{"x", 3}})));
  try {
    EvaluationRecorder second(file);
    FAIL() << "two recorders on one file";
  } catch (const OutputError& e) {
    EXPECT_NE(std::string(e.what()).find("locked"), std::string::npos) << e.what();
  }
  EXPECT_EQ(first.size(), 1u);
}

}  // namespace
}  // namespace bladesail::optim
