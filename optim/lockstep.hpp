// Several blocking drivers side by side over one evaluator: each task (a
// chain of ε-constraint subproblems, say) runs on its own thread and calls
// `request(batch)` where a driver would evaluate; the tasks run one at a time
// in rounds, and each round's batches are evaluated together, so that the
// parallel evaluator sees one large batch instead of several small ones.
//
// Conventions:
//  * Rounds: every live task, in task order, runs until it requests a batch
//    or ends; then `evaluate` gets the concatenation of that round's batches
//    (task order) once. The sequence of calls is therefore a function of the
//    tasks alone (no timing), and so are their results: a resumed study
//    replays it.
//  * Only one task runs at any time, and never while `evaluate` runs: tasks
//    may read and write shared state (the study's history) without locks, and
//    libraries that are not thread-safe (NLopt's global random state, Ipopt's
//    linear solvers) are safe inside them.
//  * Errors: an exception leaving a task ends that task; it is rethrown by
//    run_lockstep() after every task has ended (the first by task order). An
//    exception from `evaluate` makes every waiting request throw
//    LockstepAborted (drivers stop their solver on it) and is rethrown.
#pragma once

#include <functional>
#include <stdexcept>
#include <vector>

namespace bladesail::optim {

using LockstepBatch = std::vector<std::vector<double>>;
/// Blocks until the batch has been evaluated with the round's others.
using LockstepRequest = std::function<void(const LockstepBatch&)>;
using LockstepTask = std::function<void(const LockstepRequest&)>;

struct LockstepAborted : std::runtime_error {
  LockstepAborted() : std::runtime_error("the evaluation of a batch failed in another task") {}
};

void run_lockstep(const std::vector<LockstepTask>& tasks,
                  const std::function<void(const LockstepBatch&)>& evaluate);

}  // namespace bladesail::optim
