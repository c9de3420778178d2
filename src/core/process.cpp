#include "core/process.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <system_error>

extern char** environ;  // POSIX: the environment passed on to the program

namespace bladesail {

namespace fs = std::filesystem;

namespace {

std::string reason(int error) { return std::system_category().message(error); }

/// Owns the file actions and the descriptors opened for the child.
struct SpawnSetup {
  posix_spawn_file_actions_t actions{};
  std::vector<int> fds;
  SpawnSetup() { posix_spawn_file_actions_init(&actions); }
  ~SpawnSetup() {
    posix_spawn_file_actions_destroy(&actions);
    for (int fd : fds) ::close(fd);
  }
  SpawnSetup(const SpawnSetup&) = delete;
  SpawnSetup& operator=(const SpawnSetup&) = delete;
};

/// Opens `file` (or /dev/null) in the parent and makes it the child's `target`
/// descriptor; an error message, or "" on success.
std::string redirect(SpawnSetup& setup, const fs::path& file, const fs::path& dir, int target,
                     int flags) {
  const fs::path path = file.empty()                         ? fs::path("/dev/null")
                        : file.is_relative() && !dir.empty() ? dir / file
                                                             : file;
  const int fd = ::open(path.c_str(), flags | O_CLOEXEC, 0666);
  if (fd < 0) return "cannot open " + path.string() + ": " + reason(errno);
  setup.fds.push_back(fd);
  const int rc = posix_spawn_file_actions_adddup2(&setup.actions, fd, target);
  return rc == 0 ? "" : "cannot redirect to " + path.string() + ": " + reason(rc);
}

}  // namespace

std::string ProcessResult::describe() const {
  switch (outcome) {
    case Outcome::kExited:
      return "exited with status " + std::to_string(exit_code);
    case Outcome::kSignalled:
      return "ended by signal " + std::to_string(signal) + " (" + strsignal(signal) + ")";
    case Outcome::kNotFound:
    case Outcome::kNotStarted:
      return error;
  }
  return error;
}

ProcessResult run_process(const ProcessSpec& spec) {
  ProcessResult result;
  SpawnSetup setup;
  for (const std::string& why : {redirect(setup, {}, {}, STDIN_FILENO, O_RDONLY),
                                 redirect(setup, spec.stdout_file, spec.working_dir, STDOUT_FILENO,
                                          O_WRONLY | O_CREAT | O_TRUNC),
                                 redirect(setup, spec.stderr_file, spec.working_dir, STDERR_FILENO,
                                          O_WRONLY | O_CREAT | O_TRUNC)}) {
    if (!why.empty()) {
      result.error = why;
      return result;
    }
  }
  if (!spec.working_dir.empty()) {
    posix_spawn_file_actions_addchdir_np(&setup.actions, spec.working_dir.c_str());
  }
  std::vector<std::string> args{spec.program};
  args.insert(args.end(), spec.arguments.begin(), spec.arguments.end());
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int rc =
      posix_spawnp(&pid, spec.program.c_str(), &setup.actions, nullptr, argv.data(), environ);
  if (rc != 0) {
    result.outcome =
        rc == ENOENT ? ProcessResult::Outcome::kNotFound : ProcessResult::Outcome::kNotStarted;
    result.error = "cannot run " + spec.program +
                   (spec.working_dir.empty() ? "" : " in " + spec.working_dir.string()) + ": " +
                   reason(rc) + (rc == ENOENT ? " (is it installed and on PATH?)" : "");
    return result;
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) {
      result.error = "cannot wait for " + spec.program + ": " + reason(errno);
      return result;
    }
  }
  if (WIFEXITED(status)) {
    result.outcome = ProcessResult::Outcome::kExited;
    result.exit_code = WEXITSTATUS(status);
  } else {
    result.outcome = ProcessResult::Outcome::kSignalled;
    result.signal = WTERMSIG(status);
  }
  return result;
}

}  // namespace bladesail
