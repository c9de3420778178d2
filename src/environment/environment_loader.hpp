// Builds the immutable ShipEnvironment of a case from its completed JSON
// (keys "wind", "airwake", "ship", "turbulence", "atmosphere"; see
// environment_schema.hpp and docs/file-formats.md).
//
// Two steps so that a sweep (SHOL: many winds, one airwake file) reads its
// data files once: environment_spec_from_case() reads everything that does not
// depend on the wind (data files included) into an EnvironmentSpec; its
// build() makes the ShipEnvironment for one wind, rotor radius and turning
// direction (the rotor module's rotor::Hub::turning maps to Turning one to one).
// Relative paths resolve against `base_dir`; `file` names the case in errors.
#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "core/csv_table.hpp"
#include "core/input_file.hpp"
#include "environment/airwake_grid.hpp"
#include "environment/ship_environment.hpp"

namespace bladesail::environment {

struct Atmosphere {
  double density_kg_per_m3 = 1.225;
  double gravity_m_per_s2 = 9.80665;
};

struct EnvironmentSpec {
  ShipGeometry ship;
  ShipRoll roll;
  /// Deterministic model, or the data set with the chosen spot.
  std::optional<DeterministicAirwake> deterministic;
  std::shared_ptr<const AirwakeDataSet> data;
  int spot = 1;
  OutOfGrid out_of_grid = OutOfGrid::kClamp;
  /// Turbulence: model and parameters as completed in the case.
  nlohmann::json turbulence = {{"model", "none"}};
  std::vector<double> spectrum_frequency_hz, spectrum_psd;  ///< tabulated_spectrum only.
  std::string file;                                         ///< The case file, for messages.
  std::vector<SourceFile>
      source_files;  ///< Data files read (airwake grid, spectrum), for provenance.

  /// The environment for one wind; throws InputError (with the case file and
  /// the JSON pointer) if the data cannot serve that wind or the disk.
  ShipEnvironment build(const Wind& wind, Turning turning, double rotor_radius_m) const;
};

/// "wind" block → Wind (SI).
Wind wind_from_json(const nlohmann::json& wind);
Atmosphere atmosphere_from_json(const nlohmann::json& atmosphere);

/// Where environment_spec_from_case() gets its data files, by resolved path:
/// empty members read the disk on each call; a study's input cache
/// (analysis/input_cache.hpp) serves each file once.
struct EnvironmentFiles {
  std::function<std::shared_ptr<const AirwakeDataSet>(const std::filesystem::path&)> airwake;
  CsvReader table;  ///< Tabulated turbulence spectra.
};

EnvironmentSpec environment_spec_from_case(const nlohmann::json& completed_case,
                                           const std::filesystem::path& base_dir,
                                           const std::string& file = "",
                                           const EnvironmentFiles& files = {});

/// Convenience for one case: spec + build with the case's own wind.
ShipEnvironment environment_from_case(const nlohmann::json& completed_case,
                                      const std::filesystem::path& base_dir, Turning turning,
                                      double rotor_radius_m, const std::string& file = "");

/// Reads a (frequency_hz, psd) spectrum table; InputError with file and line.
/// The file read, then parse_spectrum_csv().
void read_spectrum_csv(const std::filesystem::path& file, std::vector<double>& frequency_hz,
                       std::vector<double>& psd);
/// The same from CSV text; `label` names the source in messages.
void parse_spectrum_csv(const std::string& text, const std::string& label,
                        std::vector<double>& frequency_hz, std::vector<double>& psd);
/// The same checks, appending issues (for `bladesail validate`).
void check_spectrum_file(const std::filesystem::path& file, std::vector<InputIssue>& issues);

}  // namespace bladesail::environment
