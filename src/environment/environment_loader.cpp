#include "environment/environment_loader.hpp"

#include <cmath>

#include "core/csv_table.hpp"
#include "core/units.hpp"

namespace bladesail::environment {

using nlohmann::json;

namespace {

std::filesystem::path resolve(const std::filesystem::path& base, const std::string& p) {
  const std::filesystem::path path(p);
  return path.is_relative() ? base / path : path;
}

}  // namespace

namespace {

/// The spectrum checks on a parsed table; false (with issues) if it is unusable.
bool check_spectrum_table(const CsvTable& t, std::vector<InputIssue>& issues) {
  const std::string& label = t.label();
  const std::size_t issues_before = issues.size();
  for (const char* c : {"frequency_hz", "psd"}) {
    if (!t.has_column(c)) {
      issues.push_back(
          {label, "", std::string("missing column \"") + c + "\" of a spectrum table"});
    }
  }
  if (issues.size() != issues_before) return false;
  const auto& lines = t.row_lines();
  const auto& f = t.column("frequency_hz");
  const auto& s = t.column("psd");
  if (f.size() < 2) issues.push_back({label, "", "a spectrum needs at least 2 rows"});
  bool any_positive = false;
  for (std::size_t i = 0; i < f.size(); ++i) {
    const std::string at = "line " + std::to_string(i < lines.size() ? lines[i] : 0);
    if (std::isnan(f[i]) || std::isnan(s[i])) {
      issues.push_back({label, at, "empty cell"});
      continue;
    }
    if (!(f[i] > 0.0)) issues.push_back({label, at, "frequency_hz must be positive"});
    if (i > 0 && !(f[i] > f[i - 1])) {
      issues.push_back({label, at, "frequency_hz must increase strictly"});
    }
    if (s[i] < 0.0) issues.push_back({label, at, "psd must be non-negative"});
    any_positive = any_positive || s[i] > 0.0;
  }
  if (!any_positive) issues.push_back({label, "", "psd is zero everywhere"});
  return issues.size() == issues_before;
}

void spectrum_from_table(const CsvTable& t, std::vector<double>& f, std::vector<double>& psd) {
  std::vector<InputIssue> issues;
  if (!check_spectrum_table(t, issues)) throw InputError(std::move(issues));
  f = t.column("frequency_hz");
  psd = t.column("psd");
}

/// Reads and checks a spectrum table once; returns the file read.
SourceFile read_spectrum(const std::filesystem::path& file, std::vector<double>& f,
                         std::vector<double>& psd, const CsvReader& reader = {}) {
  const std::shared_ptr<const CsvTable> t = read_csv_through(reader, file);
  spectrum_from_table(*t, f, psd);
  return t->source();
}

}  // namespace

void check_spectrum_file(const std::filesystem::path& file, std::vector<InputIssue>& issues) {
  try {
    check_spectrum_table(CsvTable::read(file), issues);
  } catch (const InputError& e) {
    issues.insert(issues.end(), e.issues().begin(), e.issues().end());
  }
}

void read_spectrum_csv(const std::filesystem::path& file, std::vector<double>& f,
                       std::vector<double>& psd) {
  (void)read_spectrum(file, f, psd);
}

void parse_spectrum_csv(const std::string& text, const std::string& label, std::vector<double>& f,
                        std::vector<double>& psd) {
  spectrum_from_table(CsvTable::parse(text, label), f, psd);
}

Wind wind_from_json(const json& w) {
  return {w.at("speed_kt").get<double>() * units::kKnotToMps,
          w.at("direction_deg").get<double>() * units::kDegToRad};
}

Atmosphere atmosphere_from_json(const json& a) {
  Atmosphere out;
  out.density_kg_per_m3 = a.value("air_density_kg_per_m3", out.density_kg_per_m3);
  out.gravity_m_per_s2 = a.value("gravity_m_per_s2", out.gravity_m_per_s2);
  return out;
}

EnvironmentSpec environment_spec_from_case(const json& doc, const std::filesystem::path& base_dir,
                                           const std::string& file, const EnvironmentFiles& files) {
  EnvironmentSpec spec;
  spec.file = file;
  if (doc.contains("ship")) {
    const json& s = doc["ship"];
    spec.ship.landing_spot_x_m = s.value("landing_spot_x_m", 0.0);
    spec.ship.landing_spot_y_m = s.value("landing_spot_y_m", 0.0);
    spec.ship.hub_height_m = s.value("hub_height_m", 5.0);
    spec.ship.shaft_tilt_rad = s.value("shaft_tilt_deg", 0.0) * units::kDegToRad;
    if (s.contains("roll")) {
      const json& r = s["roll"];
      spec.roll.amplitude_rad = r.at("amplitude_deg").get<double>() * units::kDegToRad;
      spec.roll.period_s = r.at("period_s");
      spec.roll.phase_rad = r.value("phase_deg", 0.0) * units::kDegToRad;
      spec.roll.axis_height_m = r.value("axis_height_m", 0.0);
    }
  }
  const json& a = doc.at("airwake");
  const std::string type = a.at("type");
  if (type == "gridded") {
    const std::filesystem::path data = resolve(base_dir, a.at("file").get<std::string>());
    spec.data = files.airwake ? files.airwake(data)
                              : std::make_shared<const AirwakeDataSet>(read_airwake_file(data));
    add_source(spec.source_files, spec.data->source);
    spec.spot = a.value("spot", 1);
    spec.out_of_grid = a.value("out_of_grid", std::string("clamp")) == "error" ? OutOfGrid::kError
                                                                               : OutOfGrid::kClamp;
  } else {
    DeterministicAirwake d;
    d.kind = type == "horizontal" ? DeterministicAirwake::Kind::kHorizontal
             : type == "constant" ? DeterministicAirwake::Kind::kConstant
             : type == "step"     ? DeterministicAirwake::Kind::kStep
                                  : DeterministicAirwake::Kind::kLinear;
    d.gust_factor = a.value("gust_factor", 0.0);
    spec.deterministic = d;
  }
  if (doc.contains("turbulence")) {
    spec.turbulence = doc["turbulence"];
    if (spec.turbulence.value("model", "none") == "tabulated_spectrum") {
      add_source(spec.source_files,
                 read_spectrum(resolve(base_dir, spec.turbulence.at("spectrum").get<std::string>()),
                               spec.spectrum_frequency_hz, spec.spectrum_psd, files.table));
    }
  }
  return spec;
}

ShipEnvironment EnvironmentSpec::build(const Wind& wind, Turning turning, double radius) const {
  ShipEnvironment::Definition d;
  d.wind = wind;
  d.ship = ship;
  d.turning = turning;
  d.rotor_radius_m = radius;
  d.roll = roll;
  if (data) {
    GriddedAirwake g;
    g.grid = std::make_shared<const AirwakeGrid>(
        data->for_direction(spot, wind.direction_rad * units::kRadToDeg, "/airwake/spot"));
    g.out_of_grid = out_of_grid;
    g.label = data->label;
    d.airwake = g;
  } else {
    d.airwake = *deterministic;
  }
  const json& t = turbulence;
  const std::string model = t.value("model", "none");
  if (model != "none") {
    if (t.contains("intensity")) {
      const json& i = t["intensity"];
      d.intensity =
          Eigen::Vector3d(i.at("longitudinal_pct").get<double>(), i.at("lateral_pct").get<double>(),
                          i.at("vertical_pct").get<double>()) /
          100.0;
    } else if (!data || !data->has_intensities) {
      throw InputError(file, "/turbulence",
                       "no \"intensity\" given and the airwake has no intensity data (give "
                       "turbulence/intensity, or use a gridded airwake with intensity columns)");
    }
    const auto seed = t.value("seed", std::uint64_t{1});
    const int n = t.value("components", 128);
    if (model == "held_gaussian") {
      d.turbulence = Turbulence::held_gaussian(seed, t.at("update_frequency_hz").get<double>());
    } else if (model == "von_karman" && wind.speed_mps > 0.0) {
      d.turbulence = Turbulence::von_karman(seed, t.at("length_scale_m").get<double>(),
                                            wind.speed_mps, n, t.value("min_frequency_hz", 0.02),
                                            t.value("max_frequency_hz", 10.0));
    } else if (model == "tabulated_spectrum") {
      d.turbulence = Turbulence::tabulated(seed, spectrum_frequency_hz, spectrum_psd, n);
    }
  }
  try {
    return ShipEnvironment(std::move(d));
  } catch (const InputError& e) {
    // Name the case file for issues raised without one.
    std::vector<InputIssue> issues = e.issues();
    for (auto& i : issues) {
      if (i.file.empty()) i.file = file;
    }
    throw InputError(std::move(issues));
  }
}

ShipEnvironment environment_from_case(const json& doc, const std::filesystem::path& base_dir,
                                      Turning turning, double radius, const std::string& file) {
  return environment_spec_from_case(doc, base_dir, file)
      .build(wind_from_json(doc.at("wind")), turning, radius);
}

}  // namespace bladesail::environment
