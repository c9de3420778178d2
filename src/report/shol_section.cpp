// The section of a `bladesail shol` folder (shol.json): the polar envelope
// drawn from the folder's own script (with the envelopes of --compare when
// the folder was made with it), the limit per direction with its governing
// criterion and the unsafe transient that set it, the unsafe points and
// failed transients with their reasons; an incomplete or interrupted sweep
// is marked as such.
#include <filesystem>
#include <vector>

#include "core/json_file.hpp"
#include "report/section.hpp"

namespace bladesail::report {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

/// "az 0 deg, seed 1: max_down_tip_pct_R" for the unsafe runs of a point.
std::string unsafe_runs(const json& point) {
  std::string text;
  for (const json& run : point.value("runs", json::array())) {
    if (run.value("safe", true)) continue;
    text += (text.empty() ? "" : "; ") + std::string("az ") +
            json_number(run, "/initial_azimuth_deg") + " deg, seed " + json_text(run, "/seed") +
            ": " +
            (run.value("status", "") == "failed" ? "failed: " + json_text(run, "/failure")
                                                 : json_text(run, "/governing"));
  }
  return text;
}

/// The first unsafe point (lowest speed) in `direction`, or null.
json first_unsafe(const json& points, double direction) {
  json best;
  for (const json& p : points) {
    if (p.value("safe", true) || p.value("direction_deg", -1.0) != direction) continue;
    if (best.is_null() || p.value("speed_kt", 0.0) < best.value("speed_kt", 0.0)) best = p;
  }
  return best;
}

void envelope_table(Html& html, const json& s) {
  const json points = s.value("points", json::array());
  std::vector<Row> rows;
  for (const json& d : s.value("envelope", json::array())) {
    const json unsafe = first_unsafe(points, d.value("direction_deg", -1.0));
    const std::string governing = json_text(d, "/governing");
    rows.push_back({json_number(d, "/direction_deg"), json_number(d, "/limit_kt"),
                    json_number(d, "/first_unsafe_grid_kt"),
                    governing.empty() ? Cell("not finished", "fail") : Cell(governing),
                    unsafe.is_null()
                        ? Cell("none unsafe up to the maximum speed")
                        : Cell(json_number(unsafe, "/speed_kt") + " kt: " + unsafe_runs(unsafe))});
  }
  html.element("h3", "Limit per direction");
  table(html,
        {"direction (deg)", "limit (kt)", "first unsafe grid speed (kt)", "governing",
         "governing case"},
        rows, "envelope");
}

void unsafe_tables(Html& html, const json& s) {
  std::vector<Row> unsafe;
  for (const json& p : s.value("points", json::array())) {
    if (p.value("safe", true)) continue;
    unsafe.push_back({json_number(p, "/direction_deg"), json_number(p, "/speed_kt"),
                      json_text(p, "/governing"), json_number(p, "/utilization"), unsafe_runs(p)});
  }
  html.element("h3", "Unsafe points");
  if (unsafe.empty())
    note(html, "No unsafe point.");
  else
    table(html, {"direction (deg)", "speed (kt)", "governing", "utilization", "unsafe runs"},
          unsafe, "unsafe");
  std::vector<Row> failed;
  for (const json& f : s.value("failures", json::array())) {
    failed.push_back({json_number(f, "/direction_deg"), json_number(f, "/speed_kt"),
                      json_number(f, "/initial_azimuth_deg"), json_text(f, "/seed"),
                      Cell(json_text(f, "/reason"), "fail")});
  }
  html.element("h3", "Failed transients");
  if (failed.empty())
    note(html, "No transient failed.");
  else
    table(html, {"direction (deg)", "speed (kt)", "initial azimuth (deg)", "seed", "reason"},
          failed, "failures");
}

/// "max_down_tip_pct_R 18, max_flap_stop_impacts 2".
std::string criteria_text(const json& s) {
  std::string text;
  const json criteria = s.value("criteria", json::object());
  for (const auto& [name, limit] : criteria.items()) {
    text += (text.empty() ? "" : ", ") + name + " " +
            (limit.is_number() ? number_text(limit.get<double>(), 6) : limit.dump());
  }
  return text;
}

/// Whether the folder holds --compare overlays (shol_compare_K.csv).
bool has_overlays(const fs::path& folder) {
  std::error_code ec;
  return fs::exists(folder / "shol_compare_1.csv", ec);
}

}  // namespace

void shol_section(Html& html, SectionContext& ctx) {
  const json s = read_json_file(ctx.folder / "shol.json");
  heading(html, ctx, "SHOL", json_text(s, "/name"));
  const bool complete = s.value("complete", false);
  html.element("p",
               complete ? "Complete sweep."
                        : std::string("INCOMPLETE sweep") +
                              (s.value("interrupted", false) ? " (interrupted)" : "") +
                              ": the limits below are provisional.",
               {{"class", complete ? "pass" : "fail"}});
  key_value_table(html,
                  {{"Rotor", json_text(s, "/rotor")},
                   {"SHOL file", json_text(s, "/file")},
                   {"Criteria (limits)", criteria_text(s)},
                   {"Failure policy", json_text(s, "/failure_policy")},
                   {"Transients", json_text(s, "/statistics/transients") + " (" +
                                      json_text(s, "/statistics/failed_transients") + " failed)"}});
  folder_plot(html, ctx, "shol",
              has_overlays(ctx.folder) ? "SHOL envelope with the envelopes compared (--compare)."
                                       : "SHOL envelope.");
  envelope_table(html, s);
  unsafe_tables(html, s);
  file_links(html, ctx, {"shol.json", "shol.csv", "shol_envelope.csv", "shol_points.csv"});
}

}  // namespace bladesail::report
