#include "core/input_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstdlib>
#include <cstring>

#include "core/content_hash.hpp"
#include "core/error.hpp"

namespace bladesail {

namespace {

/// Closes the descriptor on every path out of read_input_file.
class Descriptor {
 public:
  explicit Descriptor(int fd) : fd_(fd) {}
  ~Descriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  Descriptor(const Descriptor&) = delete;
  Descriptor& operator=(const Descriptor&) = delete;
  int get() const { return fd_; }

 private:
  int fd_;
};

std::string kind_of(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

std::string mib(std::uint64_t bytes) {
  return std::to_string((bytes + (std::uint64_t{1} << 20) - 1) >> 20) + " MiB";
}

[[noreturn]] void too_large(const std::filesystem::path& file, std::uint64_t max_bytes) {
  throw InputError(file.string(), "",
                   "the file is larger than the input size limit of " + mib(max_bytes) + " (set " +
                       kMaxInputEnvironmentVariable + " to a larger number of MiB to read it)");
}

}  // namespace

std::uint64_t input_size_limit() {
  const char* value = std::getenv(kMaxInputEnvironmentVariable);
  if (value == nullptr) return kDefaultMaxInputBytes;
  const std::string_view text(value);
  std::uint64_t n = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), n);
  constexpr std::uint64_t kMaxMib = std::uint64_t{1} << 40;  // keeps n << 20 in range
  if (text.empty() || ec != std::errc() || end != text.data() + text.size() || n == 0 ||
      n > kMaxMib) {
    throw InputError(std::string("environment variable ") + kMaxInputEnvironmentVariable, "",
                     "expected a positive whole number of MiB, got \"" + std::string(text) + "\"");
  }
  return n << 20;
}

InputFile read_input_file(const std::filesystem::path& file, std::uint64_t max_bytes) {
  // O_NONBLOCK: opening a FIFO for reading must not wait for a writer.
  const Descriptor fd(::open(file.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY));
  if (fd.get() < 0) {
    const int err = errno;
    throw InputError(file.string(), "",
                     std::string("cannot open the file: ") + std::strerror(err) +
                         (err == ENOENT ? " (check the path; relative paths in an input file "
                                          "are relative to that file's folder)"
                                        : ""));
  }
  struct stat st {};
  if (::fstat(fd.get(), &st) != 0) {
    throw InputError(file.string(), "",
                     std::string("cannot stat the file: ") + std::strerror(errno));
  }
  if (!S_ISREG(st.st_mode)) {
    throw InputError(file.string(), "",
                     "is " + kind_of(st.st_mode) + "; inputs are read only from regular files");
  }
  if (static_cast<std::uint64_t>(st.st_size) > max_bytes) too_large(file, max_bytes);
  InputFile in;
  in.bytes.reserve(static_cast<std::size_t>(st.st_size));
  char buffer[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd.get(), buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      throw InputError(file.string(), "", std::string("read error: ") + std::strerror(errno));
    }
    if (n == 0) break;
    // The size reported by fstat may be 0 (/proc) or the file may grow.
    if (in.bytes.size() + static_cast<std::size_t>(n) > max_bytes) too_large(file, max_bytes);
    in.bytes.append(buffer, static_cast<std::size_t>(n));
  }
  in.source.path = std::filesystem::absolute(file).lexically_normal().string();
  in.source.hash = content_hash(in.bytes);
  return in;
}

InputFile read_input_file(const std::filesystem::path& file) {
  return read_input_file(file, input_size_limit());
}

void add_source(std::vector<SourceFile>& list, const SourceFile& source) {
  const bool known = std::any_of(list.begin(), list.end(),
                                 [&](const SourceFile& s) { return s.path == source.path; });
  if (!known) list.push_back(source);
}

void add_sources(std::vector<SourceFile>& list, const std::vector<SourceFile>& more) {
  for (const SourceFile& s : more) add_source(list, s);
}

}  // namespace bladesail
