// The study's input caches (analysis/input_cache.hpp, once_cache.hpp): data
// files are read once (later transients build with the files gone), one
// preparation per key however many threads ask, failed builds not kept,
// the LRU bound honoured.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <filesystem>
#include <latch>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "analysis/case_schema.hpp"
#include "analysis/input_cache.hpp"
#include "analysis/once_cache.hpp"
#include "core/error.hpp"
#include "core/json_file.hpp"
#include "core/schema.hpp"
#include "core/units.hpp"
#include "rotor/rotor.hpp"

namespace bladesail {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const fs::path kRoot = BLADESAIL_SOURCE_DIR;

/// A copy of the H-46 rotor, its airfoil, the engagement profile and the
/// frigate airwake under a temporary directory, with a spectrum table:
/// <dir>/data/... and the case documents in <dir>/cases.
class InputCacheTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("bladesail_input_cache_" +
            std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    for (const char* f : {"rotors/h46.json", "airfoils/naca0012.json", "airfoils/naca0012.csv",
                          "airfoils/naca0012_spoiler.csv", "profiles/h46_engage.csv",
                          "airwakes/frigate_illustrative.csv"}) {
      fs::create_directories((dir_ / "data" / f).parent_path());
      fs::copy_file(kRoot / "data" / f, dir_ / "data" / f);
    }
    // A second airwake file that only the third transient asks for.
    fs::copy_file(kRoot / "data/airwakes/frigate_illustrative.csv",
                  dir_ / "data/airwakes/unseen.csv");
    write_text(dir_ / "data/spectrum.csv", "frequency_hz,psd\n0.1,1\n1,0.5\n10,0.01\n");
    fs::create_directories(dir_ / "cases");
  }
  void TearDown() override { fs::remove_all(dir_); }

  static void write_text(const fs::path& file, const std::string& text) {
    std::FILE* f = std::fopen(file.c_str(), "w");
    ASSERT_NE(f, nullptr);
    std::fputs(text.c_str(), f);
    std::fclose(f);
  }

  /// The completed rotor document (its airfoil relative to data/rotors).
  json rotor_document() const {
    const fs::path file = dir_ / "data/rotors/h46.json";
    return schema::complete(read_json_file(file), rotor::rotor_schema(),
                            schema::context_for_file(file));
  }

  /// A completed case: tabulated profile, gridded airwake, tabulated
  /// spectrum, with the given wind, collective and airwake file.
  json case_document(double speed_kt, double direction_deg, double collective_deg,
                     const std::string& airwake) const {
    const json doc = {
        {"kind", "case"},
        {"name", "cached"},
        {"rotor", "../data/rotors/h46.json"},
        {"operation", {{"type", "engage"}, {"profile", "../data/profiles/h46_engage.csv"}}},
        {"controls", {{"collective_deg", collective_deg}}},
        {"wind", {{"speed_kt", speed_kt}, {"direction_deg", direction_deg}}},
        {"airwake", {{"type", "gridded"}, {"file", "../data/airwakes/" + airwake}, {"spot", 1}}},
        {"turbulence", {{"model", "tabulated_spectrum"}, {"spectrum", "../data/spectrum.csv"}}},
    };
    // Completion checks that the files exist, so the documents of a study
    // are completed before the data are moved away below.
    return schema::complete(doc, analysis::case_schema(),
                            schema::context_for_file(dir_ / "cases/case.json"));
  }

  fs::path dir_;
};

TEST_F(InputCacheTest, ReadsEachDataFileOnceAndBuildsLaterTransientsFromMemory) {
  analysis::InputCache cache;
  const json rotor = rotor_document();
  const fs::path rotor_dir = dir_ / "data/rotors", case_dir = dir_ / "cases";
  const json first_case = case_document(30.0, 0.0, 0.0, "frigate_illustrative.csv");
  const json second_case = case_document(20.0, 300.0, 2.0, "frigate_illustrative.csv");
  const json third_case = case_document(20.0, 300.0, 2.0, "unseen.csv");

  const analysis::TransientInputs a =
      analysis::build_transient(rotor, rotor_dir, first_case, case_dir, "design 1", cache);
  // Airfoil (descriptor with its two tables), airwake, profile, spectrum.
  EXPECT_EQ(cache.file_reads(), 4u);
  EXPECT_EQ(cache.preparations().builds(), 1u);
  ASSERT_NE(a.prepared, nullptr);
  EXPECT_NO_THROW(a.prepared->check(a.rotor, analysis::start_collective_rad(a.c), a.solver));

  fs::rename(dir_ / "data", dir_ / "moved");
  const analysis::TransientInputs b =
      analysis::build_transient(rotor, rotor_dir, second_case, case_dir, "design 2", cache);
  EXPECT_EQ(cache.file_reads(), 4u) << "a data file was read again";
  EXPECT_EQ(cache.file_hits(), 4u);
  EXPECT_EQ(b.c.airfoil, a.c.airfoil);  // the same object, shared
  EXPECT_EQ(b.environment.data, a.environment.data);
  // Built for its own wind and collective: a second preparation.
  EXPECT_DOUBLE_EQ(b.c.environment->definition().wind.direction_rad, 300.0 * units::kPi / 180.0);
  EXPECT_DOUBLE_EQ(analysis::start_collective_rad(b.c), 2.0 * units::kPi / 180.0);
  EXPECT_EQ(cache.preparations().builds(), 2u);
  EXPECT_NE(b.prepared, a.prepared);

  try {
    (void)analysis::build_transient(rotor, rotor_dir, third_case, case_dir, "design 3", cache);
    FAIL() << "the unseen airwake file was not asked for";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("unseen.csv"), std::string::npos) << e.what();
  }
}

TEST_F(InputCacheTest, ErrorsNameTheLabelAndThePointer) {
  analysis::InputCache cache;
  json bad = case_document(30.0, 0.0, 0.0, "frigate_illustrative.csv");
  bad["solver"]["modes"] = 0;
  try {
    (void)analysis::build_transient(rotor_document(), dir_ / "data/rotors", bad, dir_ / "cases",
                                    "design 7", cache);
    FAIL() << "modes = 0 accepted";
  } catch (const InputError& e) {
    ASSERT_FALSE(e.issues().empty());
    EXPECT_EQ(e.issues().front().file, "design 7");
    EXPECT_EQ(e.issues().front().pointer, "/solver");
  }
}

TEST_F(InputCacheTest, TwoThreadsAskingForOnePreparationShareOneBuild) {
  const rotor::Rotor rotor = rotor::rotor_from_json(rotor_document(), dir_ / "data/rotors");
  analysis::PreparationCache cache;
  const analysis::SolverOptions options;
  std::shared_ptr<const analysis::PreparedRotor> p1, p2;
  std::latch start(2);
  std::thread t1([&] {
    start.arrive_and_wait();
    p1 = cache.get(rotor, 0.01, options);
  });
  std::thread t2([&] {
    start.arrive_and_wait();
    p2 = cache.get(rotor, 0.01, options);
  });
  t1.join();
  t2.join();
  ASSERT_NE(p1, nullptr);
  EXPECT_EQ(p1, p2);
  EXPECT_EQ(cache.builds(), 1u);
  EXPECT_EQ(cache.hits(), 1u);
  EXPECT_EQ(cache.get(rotor, 0.02, options) == p1, false);  // another collective
  EXPECT_EQ(cache.builds(), 2u);
}

TEST(OnceCache, DifferentKeysBuildConcurrently) {
  // Each build waits (up to 5 s) until the other has started: only
  // concurrent builds both see the other.
  analysis::OnceCache<int> cache;
  std::mutex m;
  std::condition_variable cv;
  int started = 0;
  std::atomic<int> saw_other{0};
  auto build = [&](int v) {
    std::unique_lock<std::mutex> lock(m);
    ++started;
    cv.notify_all();
    if (cv.wait_for(lock, std::chrono::seconds(5), [&] { return started == 2; })) ++saw_other;
    return std::make_shared<const int>(v);
  };
  std::thread a([&] { EXPECT_EQ(*cache.get("a", [&] { return build(1); }), 1); });
  std::thread b([&] { EXPECT_EQ(*cache.get("b", [&] { return build(2); }), 2); });
  a.join();
  b.join();
  EXPECT_EQ(saw_other.load(), 2);
  EXPECT_EQ(cache.builds(), 2u);
}

TEST(OnceCache, AFailedBuildIsNotKept) {
  analysis::OnceCache<int> cache;
  EXPECT_THROW(
      (void)cache.get("k", []() -> std::shared_ptr<const int> { throw std::runtime_error("no"); }),
      std::runtime_error);
  EXPECT_EQ(cache.size(), 0u);
  EXPECT_EQ(*cache.get("k", [] { return std::make_shared<const int>(3); }), 3);
  EXPECT_EQ(cache.builds(), 2u);
}

TEST(OnceCache, ForgetsTheLeastRecentlyUsedBeyondItsCapacity) {
  analysis::OnceCache<int> cache(2);
  int built = 0;
  auto make = [&] {
    ++built;
    return std::make_shared<const int>(built);
  };
  const auto a = cache.get("a", make);
  (void)cache.get("b", make);
  (void)cache.get("a", make);  // a is now the most recent
  (void)cache.get("c", make);  // forgets b
  EXPECT_EQ(cache.size(), 2u);
  EXPECT_EQ(built, 3);
  EXPECT_EQ(cache.get("a", make), a);  // still held
  EXPECT_EQ(built, 3);
  (void)cache.get("b", make);  // rebuilt
  EXPECT_EQ(built, 4);
  EXPECT_EQ(*a, 1);  // a forgotten value lives on with its holder
}

}  // namespace
}  // namespace bladesail
