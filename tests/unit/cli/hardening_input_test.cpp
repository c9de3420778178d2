// Issue 12, input side, through the command line: inputs that aborted the
// program or were read without end are input errors (exit 2) with the file
// and position; results record their provenance; inputs that make the work
// unbounded or meaningless are refused before any computation.
#include <sys/stat.h>
#include <xxhash.h>

#include <chrono>
#include <cinttypes>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <functional>
#include <regex>
#include <set>
#include <sstream>

#include <gtest/gtest.h>

#include "support/scratch_dir.hpp"

#include "aero/airfoil.hpp"
#include "analysis/shol.hpp"
#include "cli/app.hpp"
#include "core/csv_table.hpp"
#include "core/json_file.hpp"
#include "environment/environment_loader.hpp"
#include "operation/operation_loader.hpp"
#include "rotor/rotor.hpp"

namespace bladesail::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const fs::path kRoot = BLADESAIL_SOURCE_DIR;

struct RunResult {
  int code;
  std::string out, err;
};

RunResult run_cli(const std::vector<std::string>& args) {
  std::ostringstream out, err;
  const int code = run(args, out, err);
  return {code, out.str(), err.str()};
}

std::string file_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// XXH3-128 of the file, computed here with xxHash itself.
std::string reference_hash(const fs::path& p) {
  const std::string bytes = file_bytes(p);
  const XXH128_hash_t h = XXH3_128bits(bytes.data(), bytes.size());
  char text[40];
  std::snprintf(text, sizeof text, "%016" PRIx64 "%016" PRIx64,
                static_cast<std::uint64_t>(h.high64), static_cast<std::uint64_t>(h.low64));
  return text;
}

std::string abs(const fs::path& p) { return fs::absolute(p).lexically_normal().string(); }

class HardeningInputTest : public bladesail::testing::ScratchDirTest {
 protected:
  fs::path write_text(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }
  fs::path write(const std::string& name, const json& doc) const {
    return write_text(name, doc.dump(2));
  }
  /// A short H-46 run-down from 100 to 99 %NR over 0.2 s along a profile
  /// table beside the case (a fraction of a second to compute).
  json short_case() const {
    write_text("profile.csv", "time_s,rotor_speed_pct\n0,100\n0.2,99\n");
    return {{"kind", "case"},
            {"name", "short run-down"},
            {"rotor", (kRoot / "data/rotors/h46.json").string()},
            {"operation", {{"type", "disengage"}, {"profile", "profile.csv"}}},
            {"wind", {{"speed_kt", 10}, {"direction_deg", 0}}},
            {"airwake", {{"type", "horizontal"}}},
            {"initial", {{"type", "given"}}},
            {"solver", {{"modes", 4}}}};
  }
  json example(const std::string& name) const {
    json doc = read_json_file(kRoot / "studies/examples" / name);
    doc["rotor"] = (kRoot / "data/rotors/h46.json").string();
    if (doc["operation"].contains("profile")) {
      doc["operation"]["profile"] = (kRoot / "data/profiles/h46_engage.csv").string();
    }
    return doc;
  }
  /// `bladesail validate` of `doc` must fail with this pointer and text.
  void expect_refused(const json& doc, const std::string& pointer, const std::string& text) {
    const fs::path file = write("refused.json", doc);
    const RunResult r = run_cli({"validate", file.string()});
    EXPECT_EQ(r.code, kExitBadInput) << r.err;
    const std::string where = file.string() + ": " + (pointer.empty() ? "" : pointer + ": ");
    EXPECT_NE(r.err.find(where), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(text), std::string::npos) << r.err;
  }
};

TEST_F(HardeningInputTest, NumberOutOfDoubleRangeExitsTwoWithLineAndColumn) {
  json doc = short_case();
  const std::string text = doc.dump(2);
  const std::string bad =
      std::regex_replace(text, std::regex("\"speed_kt\": 10"), "\"speed_kt\": 1e400");
  ASSERT_NE(bad, text);
  const fs::path file = write_text("overflow.json", bad);
  for (const char* command : {"validate", "run"}) {
    std::vector<std::string> args{command, file.string()};
    if (std::string(command) == "run") args.insert(args.end(), {"--out", (dir_ / "o").string()});
    const RunResult r = run_cli(args);  // Before: nlohmann's out_of_range aborted the program.
    EXPECT_EQ(r.code, kExitBadInput) << r.err;
    EXPECT_NE(r.err.find("/wind/speed_kt"), std::string::npos) << r.err;
    EXPECT_TRUE(std::regex_search(r.err, std::regex("line [0-9]+, column [0-9]+"))) << r.err;
    EXPECT_NE(r.err.find("1e400"), std::string::npos) << r.err;
  }
  EXPECT_FALSE(fs::exists(dir_ / "o" / "metrics.json"));
}

TEST_F(HardeningInputTest, DuplicateKeysAreRejectedWithBothLocations) {
  const fs::path file = write_text(
      "dup.json", "{\n  \"kind\": \"case\",\n  \"name\": \"a\",\n  \"name\": \"b\"\n}\n");
  const RunResult r = run_cli({"validate", file.string()});
  EXPECT_EQ(r.code, kExitBadInput);
  EXPECT_NE(r.err.find("duplicate key \"name\""), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("first at line 3, column 3, again at line 4, column 3"), std::string::npos)
      << r.err;
}

TEST_F(HardeningInputTest, AFifoAsProfileIsRefusedAndNothingRuns) {
  json doc = short_case();
  ASSERT_EQ(mkfifo((dir_ / "pipe.csv").c_str(), 0600), 0);
  doc["operation"]["profile"] = "pipe.csv";
  const fs::path file = write("fifo_case.json", doc);
  const RunResult r = run_cli({"run", file.string(), "--out", (dir_ / "o").string()});
  EXPECT_EQ(r.code, kExitBadInput) << r.err;
  EXPECT_NE(r.err.find("/operation/profile"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("FIFO"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "o" / "metrics.json"));
}

TEST_F(HardeningInputTest, EveryReaderRefusesAFifoWithoutBlocking) {
  // Before: each reader opened an std::ifstream, which blocks on a FIFO
  // without a writer (the test would hang until its timeout).
  for (const char* name : {"p.json", "p.csv", "p.dat"}) {
    ASSERT_EQ(mkfifo((dir_ / name).c_str(), 0600), 0);
  }
  const fs::path json_fifo = dir_ / "p.json", csv_fifo = dir_ / "p.csv", dat_fifo = dir_ / "p.dat";
  std::vector<double> f, psd;
  const std::vector<std::pair<const char*, std::function<void()>>> readers{
      {"read_json_file", [&] { (void)read_json_file(json_fifo); }},
      {"load_rotor", [&] { (void)rotor::load_rotor(json_fifo); }},
      {"load_airfoil", [&] { (void)aero::load_airfoil(json_fifo); }},
      {"load_case", [&] { (void)analysis::load_case(json_fifo); }},
      {"load_shol", [&] { (void)analysis::load_shol(json_fifo); }},
      {"CsvTable::read", [&] { (void)CsvTable::read(csv_fifo); }},
      {"AirfoilTable::read_csv", [&] { (void)aero::AirfoilTable::read_csv(csv_fifo); }},
      {"read_profile_csv", [&] { (void)operation::read_profile_csv(csv_fifo); }},
      {"read_spectrum_csv", [&] { environment::read_spectrum_csv(csv_fifo, f, psd); }},
      {"read_airwake_file (CSV)", [&] { (void)environment::read_airwake_file(csv_fifo); }},
      {"read_airwake_file (Tecplot)", [&] { (void)environment::read_airwake_file(dat_fifo); }},
  };
  for (const auto& [name, read] : readers) {
    try {
      read();
      ADD_FAILURE() << name << " read a FIFO";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("FIFO"), std::string::npos) << name << ": " << e.what();
    }
  }
}

TEST_F(HardeningInputTest, MetricsJsonRecordsProvenance) {
  const fs::path file = write("short.json", short_case());
  const RunResult r = run_cli({"run", file.string(), "--out", (dir_ / "out").string()});
  ASSERT_EQ(r.code, kExitOk) << r.err;
  const json m = read_json_file(dir_ / "out" / "metrics.json");
  ASSERT_TRUE(m.contains("provenance")) << m.dump(1);
  const json& p = m["provenance"];
  EXPECT_EQ(p["program"], "bladesail");
  EXPECT_EQ("bladesail " + p["version"].get<std::string>() + "\n", run_cli({"--version"}).out);
  // ISO 8601 UTC, seconds, and close to now.
  const std::string date = p["date_utc"];
  ASSERT_TRUE(std::regex_match(date, std::regex(R"(\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ)"))) << date;
  std::tm tm{};
  ASSERT_NE(strptime(date.c_str(), "%Y-%m-%dT%H:%M:%SZ", &tm), nullptr);
  EXPECT_LT(std::abs(std::difftime(timegm(&tm), std::time(nullptr))), 600.0) << date;
  // Every file read, once, case first, each with its own hash.
  const std::vector<fs::path> expected{file,
                                       kRoot / "data/rotors/h46.json",
                                       kRoot / "data/airfoils/naca0012.json",
                                       kRoot / "data/airfoils/naca0012.csv",
                                       kRoot / "data/airfoils/naca0012_spoiler.csv",
                                       dir_ / "profile.csv"};
  ASSERT_EQ(p["inputs"].size(), expected.size()) << p["inputs"].dump(1);
  EXPECT_EQ(p["inputs"][0]["path"], abs(file));
  std::set<std::string> paths;
  for (const json& in : p["inputs"]) paths.insert(in["path"].get<std::string>());
  for (const fs::path& e : expected) {
    EXPECT_EQ(paths.count(abs(e)), 1u) << e;
    for (const json& in : p["inputs"]) {
      if (in["path"] == abs(e)) {
        EXPECT_EQ(in["xxh3_128"], reference_hash(e)) << e;
      }
    }
  }
  // The completed documents: defaults the case file left out are filled in.
  EXPECT_EQ(p["completed"]["case"]["solver"]["scheme"], "newmark");
  EXPECT_EQ(p["completed"]["case"]["solver"]["modes"], 4);
  EXPECT_EQ(p["completed"]["case"]["output"]["history_rate_hz"], 50.0);
  EXPECT_EQ(p["completed"]["rotor"]["hub"]["radius_m"], 7.77);
  EXPECT_TRUE(p["completed"]["airfoil"]["leishman_beddoes"].contains("mach_compressible"));
  EXPECT_TRUE(m["warnings"].empty());
}

TEST_F(HardeningInputTest, SholJsonRecordsTheAirwakeGridAndItsHash) {
  const fs::path file = kRoot / "studies/examples/shol_h46_frigate_spot1.json";
  const analysis::SholProblem p = analysis::load_shol(file);
  const json j = analysis::shol_json(p, analysis::SholResult{});
  const json& inputs = j["provenance"]["inputs"];
  ASSERT_GE(inputs.size(), 6u) << inputs.dump(1);
  EXPECT_EQ(inputs[0]["path"], abs(file));
  EXPECT_EQ(inputs[0]["xxh3_128"], reference_hash(file));
  const fs::path grid = kRoot / "data/airwakes/frigate_illustrative.csv";
  const fs::path profile = kRoot / "data/profiles/h46_engage.csv";
  int found = 0;
  for (const json& in : inputs) {
    for (const fs::path& f : {grid, profile}) {
      if (in["path"] == abs(f)) {
        EXPECT_EQ(in["xxh3_128"], reference_hash(f));
        ++found;
      }
    }
  }
  EXPECT_EQ(found, 2) << inputs.dump(1);
  EXPECT_EQ(j["provenance"]["completed"]["shol"]["speed_step_kt"], 10.0);
}

// ------------------------------------------------------------ bounded work

TEST_F(HardeningInputTest, TooManyStepsAreRefusedAtSolver) {
  json doc = example("h46_engage_linear.json");
  doc["solver"] = {{"max_time_step_s", 1e-6}, {"azimuth_step_deg", 0.001}};
  expect_refused(doc, "/solver", "more than the limit of 1e+07");
  // `run` refuses it before computing anything.
  const fs::path file = write("steps.json", doc);
  const RunResult r = run_cli({"run", file.string(), "--out", (dir_ / "o").string()});
  EXPECT_EQ(r.code, kExitBadInput);
  EXPECT_NE(r.err.find("raise solver/azimuth_step_deg"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "o"));
}

TEST_F(HardeningInputTest, HistoryRateAboveTheStepRateIsRefused) {
  json doc = example("h46_engage_linear.json");
  doc["output"] = {{"history_rate_hz", 5000}};
  expect_refused(doc, "/output/history_rate_hz", "above the highest step rate");
  doc["output"] = {{"history_rate_hz", 300}};  // 5 deg at 27.65 rad/s: 317 steps/s
  EXPECT_EQ(run_cli({"validate", write("ok.json", doc).string()}).code, kExitOk);
}

TEST_F(HardeningInputTest, AnEngagementMustReachFullSpeed) {
  json doc = example("h46_engage_linear.json");
  write_text("part.csv", "time_s,rotor_speed_pct\n0,0\n10,60\n");
  doc["operation"]["profile"] = (dir_ / "part.csv").string();
  expect_refused(doc, "/operation", "never reaches 100 %NR (highest 60 %NR)");
  json torque = example("h46_engage_torque.json");
  torque["operation"]["torque_driven"]["governed_speed_pct"] = 90;
  expect_refused(torque, "/operation/torque_driven/governed_speed_pct", "must be 100 %NR");
  // Part speed at constant speed and a partial run-down are legitimate.
  json constant = example("h46_engage_linear.json");
  constant["operation"] = {{"type", "constant"}, {"rotor_speed_pct", 60}, {"revolutions", 2}};
  EXPECT_EQ(run_cli({"validate", write("c.json", constant).string()}).code, kExitOk);
  json down = short_case();
  EXPECT_EQ(run_cli({"validate", write("d.json", down).string()}).code, kExitOk);
}

TEST_F(HardeningInputTest, SupersonicTipIsRefusedAndBeyondTheTablesWarned) {
  json doc = example("h46_engage_linear.json");
  json rotor = read_json_file(kRoot / "data/rotors/h46.json");
  rotor["blade"]["airfoil"] = (kRoot / "data/airfoils/naca0012.json").string();
  rotor["hub"]["rotor_speed_rad_per_s"] = 50.0;  // 389 m/s at the tip
  doc["rotor"] = write("fast_rotor.json", rotor).string();
  expect_refused(doc, "/operation", "tip reaches Mach 1.");
  // An airfoil descriptor that says its tables hold to M = 0.3: the H-46 tip
  // (215 m/s + 40 kt, M = 0.69) runs with a warning in metrics.json.
  json airfoil = read_json_file(kRoot / "data/airfoils/naca0012.json");
  airfoil["table"] = (kRoot / "data/airfoils/naca0012.csv").string();
  airfoil["spoiler_table"] = (kRoot / "data/airfoils/naca0012_spoiler.csv").string();
  airfoil["max_mach"] = 0.3;
  rotor = read_json_file(kRoot / "data/rotors/h46.json");
  rotor["blade"]["airfoil"] = write("low_mach.json", airfoil).string();
  json c = short_case();
  c["rotor"] = write("rotor_low_mach.json", rotor).string();
  const fs::path file = write("warned.json", c);
  EXPECT_EQ(run_cli({"validate", file.string()}).code, kExitOk);
  const RunResult r = run_cli({"run", file.string(), "--out", (dir_ / "out").string()});
  ASSERT_EQ(r.code, kExitOk) << r.err;
  EXPECT_NE(r.err.find("warning: the advancing blade tip reaches Mach 0.6"), std::string::npos)
      << r.err;
  const json m = read_json_file(dir_ / "out" / "metrics.json");
  ASSERT_EQ(m["warnings"].size(), 1u);
  EXPECT_NE(m["warnings"][0].get<std::string>().find("max_mach 0.3"), std::string::npos);
}

TEST_F(HardeningInputTest, MeaninglessSholSweepsAreRefused) {
  json doc = example("shol_h46_linear.json");
  doc["directions_deg"] = {0, 90, 0};
  expect_refused(doc, "/directions_deg/2", "given twice (items 0 and 2)");
  doc = example("shol_h46_linear.json");
  doc["speed_step_kt"] = 0.5;
  expect_refused(doc, "/speed_step_kt", "finer than the bisection tolerance");
  doc["speed_tolerance_kt"] = 0.01;
  doc["speed_step_kt"] = 0.01;
  expect_refused(doc, "/speed_step_kt", "more than the limit of 1000");
  doc = example("shol_h46_linear.json");
  doc["max_speed_kt"] = 200;  // beyond the wind range a case accepts
  expect_refused(doc, "/max_speed_kt", "150");
  doc = example("shol_h46_linear.json");
  doc["initial_azimuths_deg"] = json::array();
  for (int i = 0; i < 300; ++i) doc["initial_azimuths_deg"].push_back(i);
  doc.erase("initial_azimuth_count");
  doc["turbulence"] = {
      {"model", "held_gaussian"},
      {"update_frequency_hz", 1},
      {"intensity", {{"longitudinal_pct", 5}, {"lateral_pct", 5}, {"vertical_pct", 5}}}};
  doc["turbulence_seeds"] = json::array();
  for (int i = 0; i < 200; ++i) doc["turbulence_seeds"].push_back(i);
  expect_refused(doc, "", "transients");
}

TEST_F(HardeningInputTest, EveryBundledCaseAndSholLoads) {
  for (const auto& entry : fs::directory_iterator(kRoot / "studies/examples")) {
    const json doc = read_json_file(entry.path());
    try {
      if (doc["kind"] == "case") {
        const analysis::LoadedCase lc = analysis::load_case(entry.path());
        EXPECT_TRUE(lc.warnings.empty()) << entry.path();
      }
      if (doc["kind"] == "shol") (void)analysis::load_shol(entry.path());
    } catch (const std::exception& e) {
      ADD_FAILURE() << entry.path() << ": " << e.what();
    }
  }
}

}  // namespace
}  // namespace bladesail::cli
