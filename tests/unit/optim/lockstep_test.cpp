// run_lockstep (optim/lockstep.hpp): each round evaluates the union of the
// live tasks' batches once, in task order; tasks that end early drop out;
// an evaluation error aborts every waiting task and is rethrown.
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "optim/lockstep.hpp"

namespace bladesail::optim {
namespace {

/// A task asking for `rounds` batches of `size` points labelled id·100 + round.
LockstepTask task(double id, int rounds, int size) {
  return [=](const LockstepRequest& request) {
    for (int r = 0; r < rounds; ++r) request(LockstepBatch(size, {id * 100 + r}));
  };
}

TEST(Lockstep, EachRoundIsTheUnionOfTheLiveTasksBatchesInTaskOrder) {
  std::vector<LockstepBatch> calls;
  run_lockstep({task(1, 3, 1), task(2, 1, 2), task(3, 2, 1)},
               [&](const LockstepBatch& b) { calls.push_back(b); });
  ASSERT_EQ(calls.size(), 3u);
  EXPECT_EQ(calls[0], (LockstepBatch{{100}, {200}, {200}, {300}}));
  EXPECT_EQ(calls[1], (LockstepBatch{{101}, {301}}));
  EXPECT_EQ(calls[2], (LockstepBatch{{102}}));
}

TEST(Lockstep, AnEvaluationErrorAbortsTheWaitingTasksAndIsRethrown) {
  int aborted = 0;
  auto counting = [&](const LockstepRequest& request) {
    try {
      request({{1.0}});
      request({{2.0}});
    } catch (const LockstepAborted&) {
      ++aborted;
      throw;
    }
  };
  int calls = 0;
  EXPECT_THROW(run_lockstep({counting, counting},
                            [&](const LockstepBatch&) {
                              if (++calls == 2) throw std::runtime_error("evaluator failed");
                            }),
               std::runtime_error);
  EXPECT_EQ(calls, 2);
  EXPECT_EQ(aborted, 2);
}

TEST(Lockstep, ATaskErrorEndsThatTaskOnlyAndIsRethrownAtTheEnd) {
  std::vector<LockstepBatch> calls;
  auto failing = [](const LockstepRequest& request) {
    request({{7.0}});
    throw std::invalid_argument("task failed");
  };
  EXPECT_THROW(
      run_lockstep({failing, task(2, 2, 1)}, [&](const LockstepBatch& b) { calls.push_back(b); }),
      std::invalid_argument);
  ASSERT_EQ(calls.size(), 2u);
  EXPECT_EQ(calls[0], (LockstepBatch{{7.0}, {200}}));
  EXPECT_EQ(calls[1], (LockstepBatch{{201}}));
}

}  // namespace
}  // namespace bladesail::optim
