// The section of a `bladesail run` folder: status (a failed run shows its
// reason and no numbers), the case's inputs as completed (provenance), the
// time-history plots (report/run_plots.hpp) and every metric of
// metrics.json with where it occurs.
#include <numbers>
#include <ostream>
#include <utility>
#include <vector>

#include "core/error.hpp"
#include "core/json_file.hpp"
#include "report/run_plots.hpp"
#include "report/section.hpp"

namespace bladesail::report {

namespace {

using nlohmann::json;
using KeyValues = std::vector<std::pair<std::string, std::string>>;

/// The rotor and case inputs worth a line, from provenance.completed.
KeyValues inputs_summary(const json& completed) {
  const json rotor = completed.value("rotor", json::object());
  const json c = completed.value("case", json::object());
  KeyValues rows{{"Rotor", json_text(rotor, "/name")},
                 {"Hub type", json_text(rotor, "/hub/type")},
                 {"Blades", json_text(rotor, "/hub/blades")},
                 {"Radius (m)", json_number(rotor, "/hub/radius_m")}};
  const std::string omega = json_number(rotor, "/hub/rotor_speed_rad_per_s");
  if (omega != "-") {
    const double rpm =
        rotor["hub"]["rotor_speed_rad_per_s"].get<double>() * 30.0 / std::numbers::pi;
    rows.emplace_back("Rotor speed, 100 %NR", omega + " rad/s (" + number_text(rpm) + " rpm)");
  }
  rows.emplace_back("Wind", json_number(c, "/wind/speed_kt") + " kt from " +
                                json_number(c, "/wind/direction_deg") + " deg");
  rows.emplace_back("Airwake", json_text(c, "/airwake/type"));
  rows.emplace_back("Turbulence", json_text(c, "/turbulence/model"));
  rows.emplace_back("Ship motion", c.contains(json::json_pointer("/ship/roll"))
                                       ? "roll " + json_number(c, "/ship/roll/amplitude_deg") +
                                             " deg, period " +
                                             json_number(c, "/ship/roll/period_s") + " s"
                                       : "none");
  std::string op = json_text(c, "/operation/type");
  if (c.contains(json::json_pointer("/operation/profile")))
    op += ", profile " + json_text(c, "/operation/profile");
  rows.emplace_back("Speed profile", op);
  rows.emplace_back("Solver", json_text(c, "/solver/space") + " space, " +
                                  json_text(c, "/solver/scheme") + " scheme");
  rows.emplace_back("Aerodynamics", json_text(c, "/aero/model"));
  return rows;
}

std::string location(const json& m, const char* key) {
  return m.contains(key) && m[key].is_number() ? number_text(m[key].get<double>()) : "";
}

/// Rows of `j` under `label`: a {value, time_s, ...} object is one located
/// metric; other objects are walked; numbers, texts and lists are one row.
void collect_metrics(const json& j, const std::string& label, std::vector<Row>& rows) {
  if (j.is_object() && j.contains("value") && j.contains("time_s")) {
    rows.push_back({label, json_number(j, "/value", 6), location(j, "time_s"),
                    location(j, "rotor_speed_pct"), location(j, "azimuth_deg")});
  } else if (j.is_object()) {
    for (const auto& [k, v] : j.items())
      collect_metrics(v, label.empty() ? k : label + " / " + k, rows);
  } else if (j.is_number()) {
    rows.push_back({label, number_text(j.get<double>(), 6)});
  } else if (j.is_array()) {
    std::string list;
    for (const json& v : j)
      list +=
          (list.empty() ? "" : ", ") + (v.is_number() ? number_text(v.get<double>()) : v.dump());
    rows.push_back({label, list});
  } else if (!j.is_null()) {
    rows.push_back({label, j.is_string() ? j.get<std::string>() : j.dump()});
  }
}

void metrics_table(Html& html, const std::string& title, const json& j, const std::string& id) {
  std::vector<Row> rows;
  collect_metrics(j, "", rows);
  if (rows.empty()) return;
  html.element("h4", title);
  table(html, {"metric", "value", "time (s)", "rotor speed (%NR)", "azimuth (deg)"}, rows,
        "metrics " + id);
}

void metrics_tables(Html& html, const json& m) {
  html.element("h3", "Metrics and where they occur");
  json rotor = json::object();
  for (const char* k : {"max_down_tip_pct_R", "max_up_tip_pct_R", "rotor_aero_torque_N_m",
                        "rotor_speed_coupling"}) {
    if (m.contains(k)) rotor[k] = m[k];
  }
  metrics_table(html, "Rotor", rotor, "rotor");
  if (m.contains("blades") && m["blades"].is_array()) {
    for (std::size_t b = 0; b < m["blades"].size(); ++b)
      metrics_table(html, "Blade " + std::to_string(b + 1), m["blades"][b], "blade");
  }
  if (m.contains("hub")) metrics_table(html, "Hub", m["hub"], "hub");
  if (m.contains("control")) metrics_table(html, "Control", m["control"], "control");
}

void run_plots(Html& html, SectionContext& ctx) {
  std::vector<Plot> plots;
  try {
    plots = write_run_plots(ctx.folder, ctx.files_dir, "report", ctx.state.err);
  } catch (const InputError& e) {
    note(html, std::string("No time-history plots: ") + e.what());
    return;
  }
  if (plots.empty()) return;
  html.element("h3", "Time histories");
  for (const Plot& p : plots) figure(html, ctx, p.stem + ".svg", p.stem + ".gp", p.title, p.drawn);
}

}  // namespace

void run_section(Html& html, SectionContext& ctx) {
  const json m = read_json_file(ctx.folder / "metrics.json");
  const std::string status = m.value("status", "unknown");
  heading(html, ctx, "Run", m.value("case", std::string("(unnamed case)")));
  html.element("p", "Status: " + status, {{"class", status == "completed" ? "pass" : "fail"}});
  if (status != "completed") {
    html.element("p",
                 "Reason: " + json_text(m, "/failure/reason") +
                     " (at t = " + json_number(m, "/failure/time_s") + " s)",
                 {{"class", "fail reason"}});
  }
  if (m.contains(json::json_pointer("/provenance/completed"))) {
    html.element("h3", "Inputs");
    key_value_table(html, inputs_summary(m["provenance"]["completed"]));
  }
  if (status == "completed") {
    run_plots(html, ctx);
    metrics_tables(html, m);
  }
  if (m.contains("warnings") && m["warnings"].is_array() && !m["warnings"].empty()) {
    html.element("h3", "Warnings");
    html.open("ul");
    for (const json& w : m["warnings"])
      html.element("li", w.is_string() ? w.get<std::string>() : w.dump());
    html.close("ul");
  }
  if (m.contains("solver")) {
    html.element("h3", "Solver");
    std::vector<Row> rows;
    collect_metrics(m["solver"], "", rows);
    table(html, {"statistic", "value"}, rows);
  }
  file_links(html, ctx, {"metrics.json", "history.csv"});
}

}  // namespace bladesail::report
