// Tiny inputs for command-line tests that must run in a fraction of a second:
// a 1-blade, 4-element H-46 rotor turning 2 revolutions at 20 %NR from the
// undeformed blade, as a case or as a one-direction SHOL on a 0/10/20 kt grid.
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/app.hpp"
#include "support/scratch_dir.hpp"

namespace bladesail::cli::testing {

inline const std::filesystem::path kSourceRoot = BLADESAIL_SOURCE_DIR;

struct CliResult {
  int code;
  std::string out, err;
};

inline CliResult run_cli(const std::vector<std::string>& args) {
  std::ostringstream out, err;
  const int code = run(args, out, err);
  return {code, out.str(), err.str()};
}

using bladesail::testing::read_text;

/// Writes DIR/rotor.json (the tiny rotor) and returns its path.
inline std::filesystem::path write_tiny_rotor(const std::filesystem::path& dir) {
  nlohmann::json rotor;
  std::ifstream(kSourceRoot / "data/rotors/h46.json") >> rotor;
  rotor["hub"]["blades"] = 1;
  rotor["blade"]["elements"] = 4;
  rotor["blade"]["airfoil"] = (kSourceRoot / "data/airfoils/naca0012.json").string();
  std::ofstream(dir / "rotor.json") << rotor.dump(1);
  return dir / "rotor.json";
}

/// The settings a tiny case and a tiny SHOL share.
inline nlohmann::json tiny_common(const std::filesystem::path& rotor) {
  return {
      {"rotor", rotor.string()},
      {"operation", {{"type", "constant"}, {"rotor_speed_pct", 20}, {"revolutions", 2}}},
      {"controls", {{"collective_deg", 2.0}}},
      {"airwake", {{"type", "horizontal"}}},
      {"aero", {{"model", "quasi_steady"}}},
      {"initial", {{"type", "given"}}},
      {"solver", {{"azimuth_step_deg", 10}}},
  };
}

/// DIR/FILE: a tiny case with `edits` merged in (RFC 7386).
inline std::filesystem::path write_tiny_case(
    const std::filesystem::path& dir, const std::string& file,
    const nlohmann::json& edits = nlohmann::json::object()) {
  nlohmann::json c = tiny_common(write_tiny_rotor(dir));
  c["kind"] = "case";
  c["name"] = "tiny case";
  c["wind"] = {{"speed_kt", 20}, {"direction_deg", 0}};
  c.merge_patch(edits);
  std::ofstream(dir / file) << c.dump(1);
  return dir / file;
}

/// DIR/FILE: a tiny SHOL named `name` with `edits` merged in.
inline std::filesystem::path write_tiny_shol(
    const std::filesystem::path& dir, const std::string& file, const std::string& name,
    const nlohmann::json& edits = nlohmann::json::object()) {
  nlohmann::json s = tiny_common(write_tiny_rotor(dir));
  s["kind"] = "shol";
  s["name"] = name;
  s["directions_deg"] = {0.0};
  s["max_speed_kt"] = 20;
  s["speed_step_kt"] = 10;
  s["speed_tolerance_kt"] = 10;
  s["initial_azimuths_deg"] = {0.0};
  s["criteria"] = {{"max_down_tip_pct_R", 4.0}};
  s.merge_patch(edits);
  std::ofstream(dir / file) << s.dump(1);
  return dir / file;
}

}  // namespace bladesail::cli::testing
