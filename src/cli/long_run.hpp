// What the long-running commands (shol, study) share: Ctrl-C / SIGTERM
// handling that lets running transients finish, the exit status of an
// interrupted run, the check that a folder's evaluation record is resumed
// only on purpose, and the resume command line a user can paste.
#pragma once

#include <signal.h>

#include <atomic>
#include <filesystem>
#include <iosfwd>
#include <string>
#include <string_view>

namespace bladesail::cli {

/// Installs a handler for SIGINT and SIGTERM for its lifetime (restoring the
/// previous handlers), except for a signal the process was started ignoring
/// (nohup, a background job): it stays ignored. The handler only sets the
/// token (and notes on stderr that running transients finish); SA_RESETHAND:
/// a second signal takes the default action and ends the process at once
/// (every finished evaluation is already recorded); SA_RESTART: system calls
/// of other threads are not cut.
class InterruptHandlers {
 public:
  /// The note the handler writes on stderr (it must outlive the handlers: a literal).
  static constexpr std::string_view kTransientsFinish =
      "\nbladesail: interrupted: letting the running transients finish (they are recorded); "
      "interrupt again to stop at once\n";
  explicit InterruptHandlers(std::string_view note = kTransientsFinish);
  ~InterruptHandlers();
  InterruptHandlers(const InterruptHandlers&) = delete;
  InterruptHandlers& operator=(const InterruptHandlers&) = delete;

  /// True once a signal arrived.
  const std::atomic<bool>* token() const;
  /// The signal that arrived (0: none).
  int signal() const;

 private:
  static constexpr int kSignals[2] = {SIGINT, SIGTERM};
  struct sigaction old_[2]{};
  bool installed_[2] = {false, false};
};

/// The exit status of a command stopped by `sig`: 128 + the signal number,
/// what a shell reports (130 for SIGINT, 143 for SIGTERM).
int interrupted_exit_code(int sig);

/// `arg` as a reader can paste it into a shell: single-quoted unless plain
/// (for messages only: no program ever runs it through a shell).
std::string shell_word(const std::string& arg);

/// "bladesail COMMAND FILE --out DIR --resume", each argument as shell_word().
std::string resume_command(const std::string& command, const std::string& file,
                           const std::string& out);

/// Refuses to mix two runs: an existing `record` needs `resume`; a resume
/// with nothing recorded notes it on `err` and starts afresh. `command`
/// ("shol") and `what` ("sweep") word the messages.
void check_record(const std::filesystem::path& record, bool resume, const std::string& command,
                  const std::string& what, std::ostream& err);

}  // namespace bladesail::cli
