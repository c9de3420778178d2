// core/input_file: only regular files within the size limit are read, and
// each read returns the absolute path and the XXH3-128 of the bytes. The
// reference hashes are computed here with xxHash directly, not through
// content_hash().
#include "core/input_file.hpp"

#include <sys/stat.h>
#include <xxhash.h>

#include <cinttypes>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "core/content_hash.hpp"
#include "core/csv_table.hpp"
#include "core/error.hpp"
#include "core/json_file.hpp"

namespace bladesail {
namespace {

namespace fs = std::filesystem;

std::string reference_hash(const std::string& bytes) {
  const XXH128_hash_t h = XXH3_128bits(bytes.data(), bytes.size());
  char text[40];
  std::snprintf(text, sizeof text, "%016" PRIx64 "%016" PRIx64,
                static_cast<std::uint64_t>(h.high64), static_cast<std::uint64_t>(h.low64));
  return text;
}

/// The message of the InputError that `f` throws ("" if none).
template <typename F>
std::string input_error_of(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

class InputFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("bladesail_input_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    unsetenv(kMaxInputEnvironmentVariable);
  }
  void TearDown() override {
    unsetenv(kMaxInputEnvironmentVariable);
    fs::remove_all(dir_);
  }
  fs::path write(const std::string& name, const std::string& bytes) const {
    std::ofstream(dir_ / name, std::ios::binary) << bytes;
    return dir_ / name;
  }
  fs::path dir_;
};

TEST_F(InputFileTest, ReadsBytesWithAbsolutePathAndHash) {
  const std::string bytes = "alpha_deg,cl\n-180,0\n180,0\n";
  const fs::path file = write("table.csv", bytes);
  const fs::path relative = fs::relative(file);
  const InputFile in = read_input_file(relative, 1000);
  EXPECT_EQ(in.bytes, bytes);
  EXPECT_EQ(in.source.path, fs::absolute(file).lexically_normal().string());
  EXPECT_TRUE(fs::path(in.source.path).is_absolute());
  EXPECT_EQ(in.source.hash, reference_hash(bytes));
  EXPECT_EQ(in.source.hash.size(), 32u);
  EXPECT_EQ(content_hash(""), reference_hash(""));
  EXPECT_NE(content_hash("a"), content_hash("b"));
}

TEST_F(InputFileTest, FifoIsRefusedWithoutBlocking) {
  const fs::path fifo = dir_ / "pipe.json";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  // Before the fix, std::ifstream blocked here forever waiting for a writer.
  const std::string why = input_error_of([&] { (void)read_input_file(fifo, 1000); });
  EXPECT_NE(why.find("FIFO"), std::string::npos) << why;
  EXPECT_NE(why.find("regular files"), std::string::npos) << why;
  EXPECT_NE(why.find(fifo.string()), std::string::npos) << why;
  // Every reader goes through it.
  EXPECT_NE(input_error_of([&] { (void)read_json_file(fifo); }).find("FIFO"), std::string::npos);
  EXPECT_NE(input_error_of([&] { (void)CsvTable::read(fifo); }).find("FIFO"), std::string::npos);
}

TEST_F(InputFileTest, DirectoriesAndDevicesAreRefused) {
  EXPECT_NE(input_error_of([&] { (void)read_input_file(dir_); }).find("a directory"),
            std::string::npos);
  EXPECT_NE(input_error_of([&] { (void)read_input_file("/dev/zero"); }).find("character device"),
            std::string::npos);
  EXPECT_NE(
      input_error_of([&] { (void)read_input_file(dir_ / "absent.json"); }).find("No such file"),
      std::string::npos);
}

TEST_F(InputFileTest, FilesAboveTheLimitAreRefused) {
  const fs::path file = write("big.csv", std::string(11, 'x'));
  EXPECT_EQ(read_input_file(file, 11).bytes.size(), 11u);
  const std::string why = input_error_of([&] { (void)read_input_file(file, 10); });
  EXPECT_NE(why.find("larger than the input size limit"), std::string::npos) << why;
  EXPECT_NE(why.find(kMaxInputEnvironmentVariable), std::string::npos) << why;
}

TEST_F(InputFileTest, FilesReportingNoSizeAreBoundedToo) {
  // /proc files report size 0; the limit holds on the bytes actually read.
  EXPECT_NE(input_error_of([&] {
              (void)read_input_file("/proc/self/maps", 16);
            }).find("larger than the input size limit"),
            std::string::npos);
}

TEST_F(InputFileTest, TheEnvironmentVariableSetsTheLimit) {
  EXPECT_EQ(input_size_limit(), kDefaultMaxInputBytes);
  EXPECT_EQ(kDefaultMaxInputBytes, 256u << 20);
  setenv(kMaxInputEnvironmentVariable, "1", 1);
  EXPECT_EQ(input_size_limit(), 1u << 20);
  const fs::path file = write("big.json", "[" + std::string((1u << 20) + 10, ' ') + "]");
  EXPECT_NE(input_error_of([&] { (void)read_json_file(file); }).find("limit of 1 MiB"),
            std::string::npos);
  for (const char* bad : {"0", "-3", "12abc", ""}) {
    setenv(kMaxInputEnvironmentVariable, bad, 1);
    EXPECT_NE(input_error_of([] {
                (void)input_size_limit();
              }).find("environment variable BLADESAIL_MAX_INPUT_MB"),
              std::string::npos)
        << bad;
  }
}

TEST_F(InputFileTest, SourcesAreListedOncePerPath) {
  std::vector<SourceFile> list{{"/a", "1"}};
  add_sources(list, {{"/b", "2"}, {"/a", "1"}, {"/c", "3"}});
  ASSERT_EQ(list.size(), 3u);
  EXPECT_EQ(list[1].path, "/b");
  EXPECT_EQ(list[2].path, "/c");
}

TEST_F(InputFileTest, CsvTablesRecordTheirSource) {
  const std::string bytes = "a,b\n1,2\n";
  const CsvTable t = CsvTable::read(write("t.csv", bytes));
  EXPECT_EQ(t.source().hash, reference_hash(bytes));
  EXPECT_EQ(t.source().path, (dir_ / "t.csv").string());
}

}  // namespace
}  // namespace bladesail
