#include "operation/operation_loader.hpp"

#include <cmath>
#include <numbers>

#include "core/csv_table.hpp"
#include "core/units.hpp"

namespace bladesail::operation {

using nlohmann::json;

namespace {

Schedule schedule_from_json(const json& s, const std::string& key, double scale) {
  const bool by_speed = s.contains("rotor_speed_pct");
  const auto breaks = s[by_speed ? "rotor_speed_pct" : "time_s"].get<std::vector<double>>();
  auto values = s[key].get<std::vector<double>>();
  for (double& v : values) v *= scale;
  return Schedule(by_speed ? Schedule::Against::kRotorSpeedPct : Schedule::Against::kTime, breaks,
                  values);
}

}  // namespace

ControlSettings Controls::at(double t, double pct) const {
  ControlSettings c;
  c.collective_rad = collective_rad.value(t, pct);
  c.cyclic_cos_rad = cyclic_cos_rad.value(t, pct);
  c.cyclic_sin_rad = cyclic_sin_rad.value(t, pct);
  if (spoiler_fraction) c.spoiler_fraction = spoiler_fraction->value(t, pct);
  if (flap_damper_fraction) c.flap_damper_fraction = flap_damper_fraction->value(t, pct);
  if (stop_retraction_fraction) c.stops_retracted = stop_retraction_fraction->value(t, pct) >= 0.5;
  return c;
}

RotorSpeedSample Operation::rotor_speed(double t, double omega0) const {
  RotorSpeedSample s = profile.at(t, omega0);
  s.azimuth_rad += initial_azimuth_rad;
  return s;
}

ControlSettings Operation::controls_at(double t) const {
  return controls.at(t, 100.0 * profile.fraction(t));
}

namespace {

/// The profile checks on a parsed table; false (with issues) if it is unusable.
bool check_profile_table(const CsvTable& table, std::vector<InputIssue>& issues) {
  const std::string& label = table.label();
  const std::size_t issues_before = issues.size();
  for (const char* c : {"time_s", "rotor_speed_pct"}) {
    if (!table.has_column(c)) {
      issues.push_back({label, "", std::string("missing column \"") + c + "\" of a profile table"});
    }
  }
  if (issues.size() != issues_before) return false;
  const auto& lines = table.row_lines();
  auto at = [&](std::size_t row) {
    return "line " + std::to_string(row < lines.size() ? lines[row] : 0);
  };
  const auto& t = table.column("time_s");
  const auto& p = table.column("rotor_speed_pct");
  if (t.size() < 2) issues.push_back({label, "", "a profile needs at least 2 rows"});
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (std::isnan(t[i]) || std::isnan(p[i])) {
      issues.push_back({label, at(i), "empty cell in time_s or rotor_speed_pct"});
    } else if (i == 0 && t[0] != 0.0) {
      issues.push_back({label, at(i), "time_s must start at 0, got " + std::to_string(t[0])});
    } else if (i > 0 && !(t[i] > t[i - 1])) {
      issues.push_back({label, at(i), "time_s must increase strictly"});
    }
    if (!std::isnan(p[i]) && (p[i] < 0.0 || p[i] > 200.0)) {
      issues.push_back(
          {label, at(i), "rotor_speed_pct must lie in [0, 200], got " + std::to_string(p[i])});
    }
  }
  return issues.size() == issues_before;
}

template <class ReadTable>
void check_profile(ReadTable read, std::vector<InputIssue>& issues) {
  try {
    check_profile_table(read(), issues);
  } catch (const InputError& e) {
    issues.insert(issues.end(), e.issues().begin(), e.issues().end());
  }
}

RotorSpeedProfile profile_from_table(const CsvTable& table) {
  std::vector<InputIssue> issues;
  if (!check_profile_table(table, issues)) throw InputError(std::move(issues));
  return RotorSpeedProfile::tabulated(table.column("time_s"), table.column("rotor_speed_pct"));
}

}  // namespace

void check_profile_file(const std::filesystem::path& file, std::vector<InputIssue>& issues) {
  check_profile([&] { return CsvTable::read(file); }, issues);
}

void check_profile_text(const std::string& text, const std::string& label,
                        std::vector<InputIssue>& issues) {
  check_profile([&] { return CsvTable::parse(text, label); }, issues);
}

RotorSpeedProfile read_profile_csv(const std::filesystem::path& file) {
  return profile_from_table(CsvTable::read(file));
}

RotorSpeedProfile parse_profile_csv(const std::string& text, const std::string& label) {
  return profile_from_table(CsvTable::parse(text, label));
}

Controls controls_from_json(const json& c) {
  Controls out;
  const double d2r = units::kDegToRad;
  // Absent means 0 (the schema fills no default: see controls_schema()).
  out.collective_rad = Schedule(c.value("collective_deg", 0.0) * d2r);
  out.cyclic_cos_rad = Schedule(c.value("cyclic_cos_deg", 0.0) * d2r);
  out.cyclic_sin_rad = Schedule(c.value("cyclic_sin_deg", 0.0) * d2r);
  if (!c.contains("schedules")) return out;
  const json& s = c["schedules"];
  if (s.contains("collective_deg")) {
    out.collective_rad = schedule_from_json(s["collective_deg"], "collective_deg", d2r);
  }
  if (s.contains("cyclic_cos_deg")) {
    out.cyclic_cos_rad = schedule_from_json(s["cyclic_cos_deg"], "cyclic_cos_deg", d2r);
  }
  if (s.contains("cyclic_sin_deg")) {
    out.cyclic_sin_rad = schedule_from_json(s["cyclic_sin_deg"], "cyclic_sin_deg", d2r);
  }
  auto fraction = [&](const char* key, std::optional<Schedule>& dst) {
    if (s.contains(key)) dst = schedule_from_json(s[key], key, 1.0);
  };
  fraction("spoiler_fraction", out.spoiler_fraction);
  fraction("flap_damper_fraction", out.flap_damper_fraction);
  fraction("stop_retraction_fraction", out.stop_retraction_fraction);
  return out;
}

namespace {

/// A completed torque schedule, or `absent` when the key is not there.
Schedule torque_schedule(const json& o, const char* key, double absent) {
  return o.contains(key) ? schedule_from_json(o[key], key, 1.0) : Schedule(absent);
}

Drivetrain drivetrain_from_json(const json& o, const std::string& file) {
  Drivetrain d;
  d.inertia_kg_m2 = o["drivetrain_inertia_kg_m2"];
  d.engine_torque_N_m = torque_schedule(o, "engine_torque_N_m", 0.0);
  d.brake_torque_N_m = torque_schedule(o, "brake_torque_N_m", 0.0);
  d.governed_fraction = o["governed_speed_pct"].get<double>() / 100.0;
  d.initial_fraction = o["initial_speed_pct"].get<double>() / 100.0;
  d.time_step_s = o["time_step_s"];
  d.tolerance_pct = o["tolerance_pct"];
  d.max_iterations = o["max_iterations"];
  if (const std::string why = d.validate(); !why.empty()) {
    throw InputError(file, "/operation/torque_driven", why);
  }
  return d;
}

RotorSpeedProfile analytic_profile(const json& a, OperationType type) {
  const std::string form = a["form"];
  if (form == "linear") {
    const double d = a["duration_s"];
    return RotorSpeedProfile(type == OperationType::kEngage ? LinearProfile{0.0, 1.0, d}
                                                            : LinearProfile{1.0, 0.0, d});
  }
  if (form == "exponential") {
    return RotorSpeedProfile(ExponentialProfile{a["time_constant_s"], a["cut_s"]});
  }
  DecayBrakeProfile p;
  p.decay_time_s = a["decay_time_s"];
  p.brake_fraction = a["brake_pct"].get<double>() / 100.0;
  p.brake_duration_s = a["brake_duration_s"];
  return RotorSpeedProfile(p);
}

}  // namespace

Operation operation_from_case(const json& doc, const std::filesystem::path& base_dir, double omega0,
                              const std::string& file, const CsvReader& tables) {
  Operation op;
  const json& o = doc.at("operation");
  const std::string type = o.at("type");
  op.initial_azimuth_rad = doc.value("initial_azimuth_deg", 0.0) * units::kDegToRad;
  op.controls = controls_from_json(
      doc.contains("controls")
          ? doc["controls"]
          : json{{"collective_deg", 0.0}, {"cyclic_cos_deg", 0.0}, {"cyclic_sin_deg", 0.0}});
  if (type == "constant") {
    op.type = OperationType::kConstant;
    const double f = o["rotor_speed_pct"].get<double>() / 100.0;
    if (!(f * omega0 > 0.0)) {
      throw InputError(file, "/operation/rotor_speed_pct",
                       "a constant operation needs a positive rotor speed");
    }
    const double duration = o["revolutions"].get<double>() * 2.0 * std::numbers::pi / (f * omega0);
    op.profile = RotorSpeedProfile(ConstantProfile{f, duration});
    op.duration_s = duration;
    return op;
  }
  op.type = type == "engage" ? OperationType::kEngage : OperationType::kDisengage;
  if (o.contains("torque_driven")) {
    const json& td = o["torque_driven"];
    op.drivetrain = drivetrain_from_json(td, file);
    op.duration_s = td["duration_s"];
    if (!(omega0 > 0.0)) {
      throw InputError(file, "/operation/torque_driven",
                       "a torque-driven operation needs the rotor's full speed (positive)");
    }
    op.profile = drive_unloaded(*op.drivetrain, omega0, op.duration_s);
    return op;
  }
  if (o.contains("profile")) {
    std::filesystem::path p = o["profile"].get<std::string>();
    if (p.is_relative()) p = base_dir / p;
    // Read once: the profile and its provenance.
    const std::shared_ptr<const CsvTable> table = read_csv_through(tables, p);
    op.profile = profile_from_table(*table);
    op.source_files.push_back(table->source());
  } else {
    op.profile = analytic_profile(o["analytic"], op.type);
  }
  op.duration_s = op.profile.end_s() + o.value("extra_time_s", 0.0);
  return op;
}

}  // namespace bladesail::operation
