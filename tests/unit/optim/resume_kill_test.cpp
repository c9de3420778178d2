// A study killed with SIGKILL at arbitrary moments (between evaluations,
// inside the recorder's transactions) and resumed each time reaches the
// answer of an uninterrupted run, and the record holds exactly one row per
// distinct evaluation. The study runs in a forked child so that the kill is
// real; each ctest test is its own process, so no OpenMP thread pool exists
// when it forks (the study runs on one thread).
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <thread>

#include <gtest/gtest.h>

#include "analytic_runner.hpp"
#include "optim/recorder.hpp"
#include "optim/solve.hpp"

namespace bladesail::optim {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::optional<double> rosenbrock(const testing::AnalyticPoint& p) {
  // A run takes about a millisecond, like a (very) short transient.
  std::this_thread::sleep_for(std::chrono::microseconds(800));
  const double a = p.u - 2.0, b = p.v - 2.0;
  return (1.0 - a) * (1.0 - a) + 100.0 * (b - a * a) * (b - a * a);
}

struct KillRuns {
  bool ok = true;         ///< Every child was killed or finished successfully.
  int kills = 0;          ///< Children killed by SIGKILL.
  bool finished = false;  ///< The last child finished the study.
};

/// Runs the study in child processes, each killed with SIGKILL after 5..47 ms
/// (a fixed sequence: the test is repeatable), until one finishes (at most 60).
KillRuns kill_repeatedly(const Study& study, const StudyOptions& recorded) {
  KillRuns k;
  for (int attempt = 0; attempt < 60 && !k.finished && k.ok; ++attempt) {
    const pid_t child = fork();
    if (child < 0) return {false, k.kills, false};
    if (child == 0) {
      const StudySummary s = solve(study, recorded);
      _exit(s.success() ? 0 : 3);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5 + (attempt * 17) % 43));
    kill(child, SIGKILL);
    int status = 0;
    if (waitpid(child, &status, 0) != child) return {false, k.kills, false};
    if (WIFEXITED(status)) {
      k.ok = WEXITSTATUS(status) == 0;
      k.finished = true;
    } else {
      k.ok = WIFSIGNALED(status);
      ++k.kills;
    }
  }
  return k;
}

TEST(ResumeAfterSigkill, SameOptimumAndOneRowPerDistinctEvaluation) {
  const fs::path dir = fs::temp_directory_path() / "bladesail_resume_kill";
  fs::remove_all(dir);
  fs::create_directories(dir);
  json doc = testing::analytic_study({{"algorithm", "nlopt_cobyla"},
                                      {"max_evaluations", 120},
                                      {"ftol_rel", 1e-12},
                                      {"xtol_rel", 1e-9}},
                                     "max", {{"initial_azimuths_deg", {0.0, 120.0}}});
  std::ofstream(dir / "study.json") << doc.dump();
  const Study study = load_study(dir / "study.json");

  StudyOptions plain;
  plain.runner = testing::analytic_runner(rosenbrock);
  const StudySummary reference = solve(study, plain);
  ASSERT_TRUE(reference.success()) << reference.message;
  const std::size_t distinct = reference.history.size() * study.cases.size();

  StudyOptions recorded = plain;
  recorded.record = dir / "study.sqlite";
  const KillRuns k = kill_repeatedly(study, recorded);
  ASSERT_TRUE(k.ok);
  EXPECT_GE(k.kills, 3);
  const bool finished = k.finished;

  std::atomic<long> runs{0};
  recorded.runner = testing::analytic_runner(rosenbrock, {}, &runs);
  const StudySummary resumed = solve(study, recorded);
  ASSERT_TRUE(resumed.success()) << resumed.message;
  EXPECT_EQ(resumed.history.size(), reference.history.size());
  EXPECT_EQ(resumed.history[*resumed.best].x, reference.history[*reference.best].x);
  EXPECT_EQ(resumed.history[*resumed.best].objective, reference.history[*reference.best].objective);
  EXPECT_EQ(resumed.statistics.case_runs + resumed.statistics.reused_runs,
            static_cast<long>(distinct));
  if (finished) {
    EXPECT_EQ(runs.load(), 0);
  }
  EXPECT_EQ(EvaluationRecorder(dir / "study.sqlite").size(), distinct);
  fs::remove_all(dir);
}

std::optional<double> zdt1_f2(const testing::AnalyticPoint& p) {
  std::this_thread::sleep_for(std::chrono::microseconds(800));
  const double f1 = p.u / 4, g = 1 + 9 * (p.v / 4);
  return g * (1 - std::sqrt(f1 / g));
}

/// The x of every design of the final population, in population order.
std::vector<std::vector<double>> population(const StudySummary& s) {
  std::vector<std::vector<double>> xs;
  for (std::size_t i : s.pareto->candidates) xs.push_back(s.history[i].x);
  return xs;
}

TEST(ResumeAfterSigkill, Nsga2ReachesTheSameFinalPopulation) {
  const fs::path dir = fs::temp_directory_path() / "bladesail_resume_kill_nsga2";
  fs::remove_all(dir);
  fs::create_directories(dir);
  json doc = testing::analytic_study(
      {{"algorithm", "pagmo_nsga2"}, {"population", 16}, {"generations", 8}, {"seed", 3}});
  doc.erase("objective");
  doc["objectives"] = {{{"metric", "max_down_tip_pct_R"}, {"aggregate", "max"}},
                       {{"metric", "max_up_tip_pct_R"}, {"aggregate", "max"}}};
  std::ofstream(dir / "study.json") << doc.dump();
  const Study study = load_study(dir / "study.json");

  StudyOptions plain;
  plain.runner = testing::analytic_runner(
      [](const testing::AnalyticPoint& p) -> std::optional<double> { return p.u / 4; }, zdt1_f2);
  const StudySummary reference = solve(study, plain);
  ASSERT_TRUE(reference.success()) << reference.message;

  StudyOptions recorded = plain;
  recorded.record = dir / "study.sqlite";
  const KillRuns k = kill_repeatedly(study, recorded);
  ASSERT_TRUE(k.ok);
  EXPECT_GE(k.kills, 3);
  const StudySummary resumed = solve(study, recorded);
  ASSERT_TRUE(resumed.success()) << resumed.message;
  EXPECT_EQ(population(resumed), population(reference));
  EXPECT_EQ(resumed.pareto->front, reference.pareto->front);
  EXPECT_EQ(resumed.pareto->hypervolume, reference.pareto->hypervolume);
  EXPECT_EQ(EvaluationRecorder(dir / "study.sqlite").size(), reference.history.size());
  fs::remove_all(dir);
}

}  // namespace
}  // namespace bladesail::optim
