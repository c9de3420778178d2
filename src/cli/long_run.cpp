#include "cli/long_run.hpp"

#include <unistd.h>

#include <ostream>

#include "core/error.hpp"

namespace bladesail::cli {

namespace fs = std::filesystem;

namespace {

/// What the signal handler sets. The one process-wide state of the program,
/// the documented exception to "no globals": a signal handler can reach
/// nothing else. Lock-free atomics (async-signal-safe), constant-initialized
/// (no initialization guard runs in the handler). Long runs read it only
/// through the token they are given.
struct Interruption {
  std::atomic<bool> requested{false};
  std::atomic<int> signal{0};
  std::atomic<const char*> note{nullptr};  ///< What the handler writes (a literal).
  std::atomic<std::size_t> note_size{0};
};
static_assert(std::atomic<bool>::is_always_lock_free && std::atomic<int>::is_always_lock_free);

Interruption& interruption() {
  static Interruption state;
  return state;
}

void on_interrupt(int sig) {
  interruption().signal.store(sig);
  interruption().requested.store(true);
  if (write(STDERR_FILENO, interruption().note.load(), interruption().note_size.load()) < 0) {
    // Nothing to do: the note is a courtesy.
  }
}

}  // namespace

InterruptHandlers::InterruptHandlers(std::string_view note) {
  interruption().requested.store(false);
  interruption().signal.store(0);
  interruption().note.store(note.data());
  interruption().note_size.store(note.size());
  struct sigaction sa {};
  sa.sa_handler = on_interrupt;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESETHAND | SA_RESTART;
  for (std::size_t i = 0; i < 2; ++i) {
    sigaction(kSignals[i], nullptr, &old_[i]);
    installed_[i] = old_[i].sa_handler != SIG_IGN;
    if (installed_[i]) sigaction(kSignals[i], &sa, nullptr);
  }
}

InterruptHandlers::~InterruptHandlers() {
  for (std::size_t i = 0; i < 2; ++i) {
    if (installed_[i]) sigaction(kSignals[i], &old_[i], nullptr);
  }
}

const std::atomic<bool>* InterruptHandlers::token() const { return &interruption().requested; }
int InterruptHandlers::signal() const { return interruption().signal.load(); }

int interrupted_exit_code(int sig) { return 128 + (sig == SIGTERM ? SIGTERM : SIGINT); }

std::string shell_word(const std::string& arg) {
  const bool plain = !arg.empty() && arg.find_first_not_of(
                                         "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz"
                                         "0123456789_./-+,:=@%") == std::string::npos;
  if (plain) return arg;
  std::string q = "'";
  for (char c : arg) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string resume_command(const std::string& command, const std::string& file,
                           const std::string& out) {
  return "bladesail " + command + " " + shell_word(file) + " --out " + shell_word(out) +
         " --resume";
}

void check_record(const fs::path& record, bool resume, const std::string& command,
                  const std::string& what, std::ostream& err) {
  std::error_code ec;
  const bool exists = fs::exists(fs::symlink_status(record, ec));
  if (exists && !resume) {
    throw InputError(record.string(), "",
                     "holds the evaluations of an earlier " + what +
                         " in this folder: pass --resume to continue it (evaluations of the "
                         "same inputs are reused, others computed), or choose another --out "
                         "folder");
  }
  if (!exists && resume) {
    err << "bladesail " << command << ": --resume: nothing recorded in " << record.string()
        << " yet: starting the " << what << "\n";
  }
}

}  // namespace bladesail::cli
