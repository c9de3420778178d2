// Building the environment from completed case JSON: gridded data at the
// case's direction and spot, turbulence from the data's intensities, errors
// with file and pointer.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include <gtest/gtest.h>

#include "core/units.hpp"
#include "environment/environment_loader.hpp"
#include "environment/environment_schema.hpp"
#include "environment/frigate_airwake.hpp"

namespace bladesail::environment {
namespace {

using nlohmann::json;
const std::filesystem::path kRoot(BLADESAIL_SOURCE_DIR);

json frigate_case(double direction_deg) {
  return {{"wind", {{"speed_kt", 40.0}, {"direction_deg", direction_deg}}},
          {"airwake",
           {{"type", "gridded"},
            {"file", "data/airwakes/frigate_illustrative.csv"},
            {"spot", 2},
            {"out_of_grid", "error"}}},
          {"ship",
           {{"landing_spot_x_m", -14.0},
            {"landing_spot_y_m", 0.0},
            {"hub_height_m", 5.0},
            {"shaft_tilt_deg", 0.0}}},
          {"turbulence", {{"model", "none"}}}};
}

TEST(EnvironmentLoader, GriddedFrigateAtADataDirectionReproducesTheGenerator) {
  const ShipEnvironment env =
      environment_from_case(frigate_case(30.0), kRoot, Turning::kCounterclockwise, 7.77);
  const double V = 40.0 * units::kKnotToMps;
  // The hub (x = −14, y = 0, z = 5) is a node of spot 2's grid.
  const NodeValues n = illustrative_frigate_flow({-14.0, 0.0, 5.0}, 30.0);
  const Eigen::Vector3d v = env.air_velocity(Eigen::Vector3d::Zero(), 0.0);
  // H (counter-clockwise): x_H = −x_S, y_H = −y_S.
  EXPECT_NEAR(v.x(), -V * n[0], 1e-12);
  EXPECT_NEAR(v.y(), -V * n[1], 1e-12);
  EXPECT_NEAR(v.z(), V * n[2], 1e-12);
}

TEST(EnvironmentLoader, DirectionBetweenDataDirectionsIsInterpolated) {
  const ShipEnvironment a =
      environment_from_case(frigate_case(30.0), kRoot, Turning::kClockwise, 7.77);
  const ShipEnvironment b =
      environment_from_case(frigate_case(60.0), kRoot, Turning::kClockwise, 7.77);
  const ShipEnvironment m =
      environment_from_case(frigate_case(40.0), kRoot, Turning::kClockwise, 7.77);
  const Eigen::Vector3d p = disk_point(5.5, 1.1);
  const Eigen::Vector3d expect = (2.0 * a.air_velocity(p, 0.0) + b.air_velocity(p, 0.0)) / 3.0;
  EXPECT_LT((m.air_velocity(p, 0.0) - expect).norm(), 1e-12);
}

TEST(EnvironmentLoader, OutOfGridErrorIsRaisedWhenTheDiskLeavesTheGrid) {
  json c = frigate_case(0.0);
  c["ship"]["landing_spot_x_m"] = -10.0;  // 4 m forward of spot 2's grid centre
  try {
    (void)environment_from_case(c, kRoot, Turning::kCounterclockwise, 7.77);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(e.issues().at(0).file.find("frigate_illustrative.csv"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("outside the airwake grid"), std::string::npos);
  }
  c["airwake"]["out_of_grid"] = "clamp";
  EXPECT_NO_THROW((void)environment_from_case(c, kRoot, Turning::kCounterclockwise, 7.77));
}

TEST(EnvironmentLoader, TurbulenceFromTheDataIntensities) {
  json c = frigate_case(0.0);
  c["turbulence"] = {{"model", "held_gaussian"}, {"seed", 3}, {"update_frequency_hz", 1.0}};
  const ShipEnvironment env = environment_from_case(c, kRoot, Turning::kCounterclockwise, 7.77);
  const double V = 40.0 * units::kKnotToMps;
  const auto snap = env.snapshot(2.5);
  const NodeValues n = illustrative_frigate_flow({-14.0, 0.0, 5.0}, 0.0);
  const Eigen::Vector3d g = snap.turbulence_signals;
  // Headwind: longitudinal = aft = +x_H; lateral = starboard = +y_H (CCW).
  const Eigen::Vector3d v = env.air_velocity(snap, Eigen::Vector3d::Zero());
  EXPECT_NEAR(v.x(), -V * n[0] + V * n[3] * g[0], 1e-12);
  EXPECT_NEAR(v.y(), V * n[4] * g[1], 1e-12);
  EXPECT_NEAR(v.z(), V * n[2] + V * n[5] * g[2], 1e-12);
}

TEST(EnvironmentLoader, ErrorsNameTheFileAndPointer) {
  json c = frigate_case(0.0);
  c["airwake"]["spot"] = 7;
  try {
    (void)environment_from_case(c, kRoot, Turning::kCounterclockwise, 7.77, "case.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.issues().at(0).pointer, "/airwake/spot");
    EXPECT_NE(std::string(e.what()).find("no data for landing spot 7 (spots: 1, 2, 3)"),
              std::string::npos);
  }
  json d = {
      {"wind", {{"speed_kt", 30.0}, {"direction_deg", 0.0}}},
      {"airwake", {{"type", "linear"}, {"gust_factor", 0.2}}},
      {"turbulence", {{"model", "held_gaussian"}, {"seed", 1}, {"update_frequency_hz", 1.0}}}};
  try {
    (void)environment_from_case(d, kRoot, Turning::kCounterclockwise, 7.77, "case.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.issues().at(0).file, "case.json");
    EXPECT_EQ(e.issues().at(0).pointer, "/turbulence");
  }
}

TEST(EnvironmentLoader, ReadsWhatTheSchemasComplete) {
  // Minimal blocks, completed by the schema fragments as the case schema does.
  const schema::Context ctx = schema::context_for_file(kRoot / "case.json");
  json doc;
  doc["wind"] = schema::complete({{"speed_kt", 30}, {"direction_deg", 90}}, wind_schema(), ctx);
  doc["airwake"] =
      schema::complete({{"type", "constant"}, {"gust_factor", 0.1}}, airwake_schema(), ctx);
  doc["ship"] =
      schema::complete({{"roll", {{"amplitude_deg", 5}, {"period_s", 10}}}}, ship_schema(), ctx);
  doc["turbulence"] = schema::complete(
      {{"model", "von_karman"},
       {"length_scale_m", 20},
       {"intensity", {{"longitudinal_pct", 8}, {"lateral_pct", 6}, {"vertical_pct", 5}}}},
      turbulence_schema(), ctx);
  EXPECT_EQ(doc["turbulence"]["components"], 128);
  EXPECT_EQ(doc["turbulence"]["seed"], 1);
  const ShipEnvironment env = environment_from_case(doc, kRoot, Turning::kCounterclockwise, 7.0);
  EXPECT_NEAR(env.definition().wind.speed_mps, 30 * units::kKnotToMps, 1e-12);
  EXPECT_NEAR(env.definition().roll.amplitude_rad, 5 * units::kDegToRad, 1e-15);
  EXPECT_EQ(env.definition().ship.hub_height_m, 5.0);
  EXPECT_EQ(env.definition().turbulence.model(), Turbulence::Model::kSpectral);
  EXPECT_EQ(env.definition().turbulence.frequencies(0).size(), 128u);
  ASSERT_TRUE(env.definition().intensity.has_value());
  EXPECT_NEAR(env.definition().intensity->y(), 0.06, 1e-15);
}

TEST(EnvironmentSchema, DefaultsAndRanges) {
  std::vector<InputIssue> issues;
  schema::validate(json{{"roll", {{"amplitude_deg", 50}, {"period_s", 8}}}}, ship_schema(),
                   schema::Context{}, issues, "/ship");
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].pointer, "/ship/roll/amplitude_deg");
  const json filled = schema::with_defaults(json::object(), ship_schema());
  EXPECT_EQ(filled["hub_height_m"], 5.0);
  EXPECT_EQ(filled["shaft_tilt_deg"], 0.0);
}

// `bladesail validate` shares one issue list across every file it checks; the
// spectrum's row checks used to be skipped whenever an earlier file had an issue.
TEST(SpectrumFile, RowChecksRunWhateverEarlierFilesReported) {
  const std::filesystem::path p =
      std::filesystem::temp_directory_path() / "bladesail_env_spectrum_rows.csv";
  std::ofstream(p) << "frequency_hz,psd\n1,1\n0.5,-2\n";
  std::vector<InputIssue> issues{{"case.json", "/wind", "an earlier file's issue"}};
  check_spectrum_file(p, issues);
  ASSERT_EQ(issues.size(), 3u);
  EXPECT_EQ(issues[1].message, "frequency_hz must increase strictly");
  EXPECT_EQ(issues[2].message, "psd must be non-negative");
  std::vector<double> f, psd;
  parse_spectrum_csv("frequency_hz,psd\n0.1,2\n1,0.5\n", "s.csv", f, psd);
  EXPECT_EQ(f, (std::vector<double>{0.1, 1.0}));
  EXPECT_EQ(psd, (std::vector<double>{2.0, 0.5}));
}

}  // namespace
}  // namespace bladesail::environment
