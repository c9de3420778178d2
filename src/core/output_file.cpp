#include "core/output_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <random>
#include <system_error>

#include "core/error.hpp"

namespace bladesail {

namespace fs = std::filesystem;

namespace {

std::string reason(int error) { return std::system_category().message(error); }

[[noreturn]] void fail(const fs::path& target, const std::string& step, int error) {
  throw OutputError("cannot write " + target.string() + " (" + step + "): " + reason(error));
}

/// A name no other writer uses: ".NAME.tmp-<random hex>" beside `target`.
fs::path temporary_name(const fs::path& target, const std::string& tag) {
  std::random_device device;
  const std::uint64_t r = (static_cast<std::uint64_t>(device()) << 32) ^ device();
  std::ostringstream name;
  name << "." << target.filename().string() << "." << tag << "-" << std::hex << r;
  return target.parent_path() / name.str();
}

/// Opens a new file beside `target` (O_EXCL: never an existing one).
int create_beside(const fs::path& target, const std::string& tag, fs::path& created) {
  for (int attempt = 0; attempt < 100; ++attempt) {
    created = temporary_name(target, tag);
    const int fd = ::open(created.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0 || errno != EEXIST) return fd;
  }
  errno = EEXIST;
  return -1;
}

/// Writes all of `bytes`, retrying short writes; 0 or the errno of the failure.
int write_all(int fd, std::string_view bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    done += static_cast<std::size_t>(n);
  }
  return 0;
}

/// fsync of the folder holding `target`, so the rename itself is durable.
/// Filesystems that cannot sync a folder (EINVAL) are accepted.
int sync_folder(const fs::path& target) {
  const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
  const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return errno;
  const int rc = ::fsync(fd) == 0 || errno == EINVAL ? 0 : errno;
  ::close(fd);
  return rc;
}

}  // namespace

void prepare_output_dir(const fs::path& dir, const std::string& option) {
  const auto bad = [&](const std::string& why) {
    throw InputError("", option, "\"" + dir.string() + "\" " + why);
  };
  if (dir.empty()) bad("is empty; give the folder to write to");
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) bad("exists and is not a folder");
  fs::create_directories(dir, ec);
  if (ec) bad("cannot be created as a folder: " + ec.message());
  if (!fs::is_directory(dir, ec)) bad("is not a folder");
  fs::path probe;
  const int fd = create_beside(dir / "probe", "bladesail-probe", probe);
  if (fd < 0) bad("is a folder in which no file can be created: " + reason(errno));
  ::close(fd);
  if (::unlink(probe.c_str()) != 0)
    bad("holds a probe file that cannot be removed: " + reason(errno));
}

void write_file_atomic(const fs::path& target, std::string_view bytes) {
  fs::path tmp;
  const int fd = create_beside(target, "tmp", tmp);
  if (fd < 0) fail(target, "creating a temporary file beside it", errno);
  const auto abandon = [&](const std::string& step, int error, bool open) {
    if (open) ::close(fd);
    ::unlink(tmp.c_str());
    fail(target, step, error);
  };
  if (const int e = write_all(fd, bytes); e != 0) abandon("writing", e, true);
  if (::fsync(fd) != 0) abandon("flushing to disk", errno, true);
  if (::close(fd) != 0) abandon("closing", errno, false);
  if (::rename(tmp.c_str(), target.c_str()) != 0)
    abandon("renaming the temporary file", errno, false);
  if (const int e = sync_folder(target); e != 0) fail(target, "flushing its folder to disk", e);
}

void AtomicFile::commit() {
  if (!buffer_) throw OutputError("cannot write " + target_.string() + ": formatting failed");
  write_file_atomic(target_, std::move(buffer_).str());
}

void remove_stale_files(const std::vector<fs::path>& files) {
  std::error_code ec;
  for (const fs::path& f : files) {
    if (!fs::remove(f, ec) && ec) {
      throw OutputError("cannot remove the stale " + f.string() + ": " + ec.message());
    }
  }
}

}  // namespace bladesail
