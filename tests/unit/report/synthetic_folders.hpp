// Small synthetic output folders of each kind, holding just the files (and
// the keys) `bladesail report` reads, so the report's tests run in
// milliseconds: a completed and a failed run, a SHOL sweep, a study (with
// or without a Pareto front) and a regression table. `name` goes into every
// text a user could choose (case, SHOL, study, variable names, reasons).
#pragma once

#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

namespace bladesail::report::testing {

namespace fs = std::filesystem;
using nlohmann::json;

inline void write_json(const fs::path& file, const json& j) {
  fs::create_directories(file.parent_path());
  std::ofstream(file) << j.dump(1);
}

inline void write_text(const fs::path& file, const std::string& text) {
  fs::create_directories(file.parent_path());
  std::ofstream(file) << text;
}

inline json located(double value, double t, double pct, double az) {
  return {{"value", value}, {"time_s", t}, {"rotor_speed_pct", pct}, {"azimuth_deg", az}};
}

inline json provenance(const std::string& name) {
  return {{"completed",
           {{"rotor",
             {{"name", name + " rotor"},
              {"hub",
               {{"type", "articulated"},
                {"blades", 3},
                {"radius_m", 7.77},
                {"rotor_speed_rad_per_s", 27.65}}}}},
            {"case",
             {{"name", name},
              {"wind", {{"speed_kt", 40}, {"direction_deg", 300}}},
              {"airwake", {{"type", "linear"}}},
              {"operation", {{"type", "engage"}, {"profile", name + ".csv"}}},
              {"solver", {{"space", "modal"}, {"scheme", "newmark"}}},
              {"aero", {{"model", "quasi_steady"}}}}}}}};
}

/// A completed run: one blade, max down tip 11.5 %R at t = 4.1 s.
inline void make_run(const fs::path& dir, const std::string& name) {
  json blade{
      {"max_down_tip_pct_R", located(11.5, 4.1, 13.2, 344.4)},
      {"flap_hinge_deg",
       {{"max", located(4.89, 10.9, 52.5, 327.5)}, {"min", located(-1.87, 10.7, 51.4, 150.6)}}},
      {"stop_impacts", {{"droop", 10}, {"flap", 7}}}};
  write_json(dir / "metrics.json",
             {{"status", "completed"},
              {"case", name},
              {"rotor", name + " rotor"},
              {"max_down_tip_pct_R", 11.5},
              {"max_up_tip_pct_R", 12.5},
              {"blades", json::array({blade})},
              {"rotor_aero_torque_N_m", {{"max", located(3963.5, 25.7, 99.8, 102.6)}}},
              {"solver", {{"steps", 100}}},
              {"warnings", json::array({name})},
              {"provenance", provenance(name)}});
  write_text(dir / "history.csv", "time_s,rotor_speed_pct\n0,0\n1,10\n");
}

/// A failed run: status, reason, no numbers.
inline void make_failed_run(const fs::path& dir, const std::string& name) {
  write_json(dir / "metrics.json",
             {{"status", "failed"},
              {"case", name},
              {"blades", nullptr},
              {"max_down_tip_pct_R", nullptr},
              {"failure", {{"reason", "Newton diverged: " + name}, {"time_s", 2.5}}},
              {"provenance", provenance(name)}});
}

/// A SHOL sweep of two directions, one unsafe point, one failed transient.
inline void make_shol(const fs::path& dir, const std::string& name, bool complete = true) {
  json runs = json::array({{{"initial_azimuth_deg", 0},
                            {"seed", 1},
                            {"safe", false},
                            {"governing", "max_down_tip_pct_R"},
                            {"status", "completed"}}});
  write_json(dir / "shol.json", {{"name", name},
                                 {"rotor", name + " rotor"},
                                 {"complete", complete},
                                 {"interrupted", !complete},
                                 {"criteria", {{"max_down_tip_pct_R", 20}}},
                                 {"statistics", {{"transients", 6}, {"failed_transients", 1}}},
                                 {"envelope", json::array({{{"direction_deg", 0},
                                                            {"limit_kt", 35.5},
                                                            {"first_unsafe_grid_kt", 40},
                                                            {"governing", "max_down_tip_pct_R"}},
                                                           {{"direction_deg", 90},
                                                            {"limit_kt", 50},
                                                            {"first_unsafe_grid_kt", nullptr},
                                                            {"governing", "max speed"}}})},
                                 {"points", json::array({{{"direction_deg", 0},
                                                          {"speed_kt", 40},
                                                          {"safe", false},
                                                          {"governing", "max_down_tip_pct_R"},
                                                          {"utilization", 1.2},
                                                          {"runs", runs}}})},
                                 {"failures", json::array({{{"direction_deg", 90},
                                                            {"speed_kt", 50},
                                                            {"initial_azimuth_deg", 0},
                                                            {"seed", 1},
                                                            {"reason", "diverged: " + name}}})}});
  write_text(dir / "shol_envelope.csv", "direction_deg,limit_kt\n0,35.5\n90,50\n");
}

/// A study with two design variables (the first at its lower bound), one
/// constraint and two cases; with `pareto`, a front of two designs.
inline void make_study(const fs::path& dir, const std::string& name, bool pareto = false) {
  write_json(
      dir / "study_definition.json",
      {{"study",
        {{"name", name},
         {"design_variables", json::array({{{"name", name + " a"}, {"lower", 0.6}, {"upper", 0.88}},
                                           {{"name", "b"}, {"lower", 20}, {"upper", 100}}})}}}});
  auto values = [](double v) {
    return json{{"status", "completed"}, {"values", {{"max_down_tip_pct_R", v}}}};
  };
  write_json(
      dir / "optimum.json",
      {{"study", name},
       {"success", true},
       {"termination", "converged"},
       {"message", name},
       {"driver", "nlopt_cobyla"},
       {"evaluations", {{"design_points", 12}, {"transients_run", 48}, {"transient_failures", 0}}},
       {"best", {{"design_point", 9}}},
       {"objective",
        {{"metric", "max_down_tip_pct_R"},
         {"aggregate", "max"},
         {"baseline", 21.3},
         {"best", 18.2}}},
       {"design_variables",
        json::array(
            {{{"name", name + " a"},
              {"lower", 0.6},
              {"upper", 0.88},
              {"baseline", 0.85},
              {"value", 0.6}},
             {{"name", "b"}, {"lower", 20}, {"upper", 100}, {"baseline", 50}, {"value", 42.2}}})},
       {"constraints", json::array({{{"metric", "torque"},
                                     {"aggregate", "max"},
                                     {"limit", 5645},
                                     {"baseline", 5132},
                                     {"best", 5128},
                                     {"status", "inactive"}}})},
       {"cases", json::array({{{"id", "c1"},
                               {"name", name},
                               {"weight", 1},
                               {"baseline", values(21.3)},
                               {"best", values(18.2)}},
                              {{"id", "c2"},
                               {"name", "two"},
                               {"weight", 2},
                               {"baseline", {{"status", "failed"}, {"failure", name}}},
                               {"best", values(15.0)}}})}});
  // csv_field() quoting: a reason holding a comma, a quote and a new line.
  std::string reason = name + ", \"x\"\nline 2";
  std::string quoted = "\"";
  for (const char c : reason) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  write_text(dir / "history.csv",
             "design_point,status,feasible,objective,failure\n0,ok,1,21.3,\n1,failed,0,," + quoted +
                 "\"\n2,ok,1,18.2,\n");
  if (!pareto) return;
  auto design = [&](const std::string& label, double f1, double f2) {
    return json{{"label", label},
                {"role", label == "baseline" ? "baseline" : "front"},
                {"design_point", 1},
                {"on_front", label != "baseline"},
                {"feasible", true},
                {"objectives", {f1, f2}},
                {"variables", {{name + " a", 0.7}, {"b", 30}}}};
  };
  write_json(dir / "pareto.json",
             {{"method", "pagmo_nsga2"},
              {"objectives", {"f1", "f2"}},
              {"front", json::array({design("P1", 18.2, 5114), design("P2", 21.1, 5101)})},
              {"baseline", design("baseline", 21.3, 5132)},
              {"knee", {{"label", "P1"}, {"design_point", 1}, {"distance", 0.5}}}});
}

/// A regression table: two regressions, the second failing.
inline void make_regress(const fs::path& dir, const std::string& name) {
  auto row = [](const char* q, double stored, double now, bool pass) {
    return json{
        {"quantity", q}, {"stored", stored}, {"now", now}, {"tolerance", 0.1}, {"pass", pass}};
  };
  write_json(
      dir / "regress.json",
      {{"passed", false},
       {"regressions", json::array({{{"name", "one"},
                                     {"file", "one.json"},
                                     {"passed", true},
                                     {"reason", ""},
                                     {"rows", json::array({row("objective", 21.03, 21.03, true),
                                                           row("x", 5.97, 5.97, true)})}},
                                    {{"name", name},
                                     {"file", "two.json"},
                                     {"passed", false},
                                     {"reason", "objective moved: " + name},
                                     {"rows", json::array({row("objective", 10, 12, false)})}}})}});
}

}  // namespace bladesail::report::testing
