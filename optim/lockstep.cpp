#include "optim/lockstep.hpp"

#include <condition_variable>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>

namespace bladesail::optim {

namespace {

/// The state the coordinator and the task threads share (under `mutex`).
struct Shared {
  struct Slot {
    LockstepBatch batch;
    bool done = false;
    std::exception_ptr error;
  };
  std::mutex mutex;
  std::condition_variable changed;
  std::optional<std::size_t> turn;  ///< The task that may run; empty: the coordinator.
  bool aborted = false;
  std::vector<Slot> slots;

  void wait_for_turn(std::unique_lock<std::mutex>& lock, std::size_t k) {
    changed.wait(lock, [&] { return turn == k; });
  }
  /// Hands the turn back to the coordinator.
  void yield() {
    turn.reset();
    changed.notify_all();
  }
};

void task_thread(Shared& s, std::size_t k, const LockstepTask& task) {
  {
    std::unique_lock<std::mutex> lock(s.mutex);
    s.wait_for_turn(lock, k);
  }
  const LockstepRequest request = [&s, k](const LockstepBatch& batch) {
    std::unique_lock<std::mutex> lock(s.mutex);
    s.slots[k].batch = batch;
    s.yield();
    s.wait_for_turn(lock, k);
    if (s.aborted) throw LockstepAborted();
  };
  std::exception_ptr error;
  try {
    task(request);
  } catch (...) {
    error = std::current_exception();
  }
  std::lock_guard<std::mutex> lock(s.mutex);
  s.slots[k].error = error;
  s.slots[k].done = true;
  s.yield();
}

}  // namespace

void run_lockstep(const std::vector<LockstepTask>& tasks,
                  const std::function<void(const LockstepBatch&)>& evaluate) {
  Shared s;
  s.slots.resize(tasks.size());
  std::vector<std::thread> threads;
  threads.reserve(tasks.size());
  for (std::size_t k = 0; k < tasks.size(); ++k) {
    threads.emplace_back(task_thread, std::ref(s), k, std::cref(tasks[k]));
  }
  std::exception_ptr evaluate_error;
  std::vector<std::size_t> live;
  for (std::size_t k = 0; k < tasks.size(); ++k) live.push_back(k);
  while (!live.empty()) {
    LockstepBatch round;
    std::vector<std::size_t> waiting;
    for (std::size_t k : live) {
      std::unique_lock<std::mutex> lock(s.mutex);
      s.turn = k;
      s.changed.notify_all();
      s.changed.wait(lock, [&] { return !s.turn.has_value(); });
      if (s.slots[k].done) continue;
      waiting.push_back(k);
      for (auto& x : s.slots[k].batch) round.push_back(std::move(x));
    }
    if (!round.empty() && !s.aborted) {
      try {
        evaluate(round);
      } catch (...) {
        evaluate_error = std::current_exception();
        std::lock_guard<std::mutex> lock(s.mutex);
        s.aborted = true;
      }
    }
    live = std::move(waiting);
  }
  for (std::thread& t : threads) t.join();
  if (evaluate_error) std::rethrow_exception(evaluate_error);
  for (const Shared::Slot& slot : s.slots) {
    if (slot.error) std::rethrow_exception(slot.error);
  }
}

}  // namespace bladesail::optim
