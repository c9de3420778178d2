// Writing results so that nothing is silently lost (what git and SQLite do
// with a user's data):
//  * prepare_output_dir(): an output folder is created and proven writable (a
//    probe file is created and removed) before any computation starts, so a
//    bad --out costs nothing.
//  * write_file_atomic() / AtomicFile: the bytes go to a new temporary file in
//    the target's folder (hidden name ".NAME.tmp-…", created with O_EXCL),
//    every write is checked, the file is fsync'ed and closed (checked), then
//    renamed over the target and the folder is fsync'ed. A reader sees the old
//    complete file or the new complete one, never a mixture. On any failure
//    the temporary file is removed, the old target is left as it was, and an
//    OutputError names the path, the step and the operating system's reason.
// Files are created with mode 0666 less the umask, like any other program's.
#pragma once

#include <filesystem>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

namespace bladesail {

/// Creates `dir` (and its parents) if missing and checks that it is a folder
/// in which files can be created. Throws InputError (pointer `option`, e.g.
/// "--out") saying what is wrong with the path.
void prepare_output_dir(const std::filesystem::path& dir, const std::string& option);

/// Replaces `target` by `bytes` atomically (see above); throws OutputError.
void write_file_atomic(const std::filesystem::path& target, std::string_view bytes);

/// Removes `files` (those that exist), so that no result older than the run
/// remains beside its new results; OutputError naming a file that cannot go.
void remove_stale_files(const std::vector<std::filesystem::path>& files);

/// A file written through an ostream and made visible by commit(): nothing
/// reaches the disk before commit(), so an AtomicFile abandoned by an
/// exception leaves the old target untouched.
class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path target) : target_(std::move(target)) {}
  std::ostream& stream() { return buffer_; }
  const std::filesystem::path& target() const { return target_; }
  /// write_file_atomic() of everything streamed; throws OutputError.
  void commit();

 private:
  std::filesystem::path target_;
  std::ostringstream buffer_;
};

}  // namespace bladesail
