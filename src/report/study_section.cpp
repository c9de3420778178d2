// The section of a `bladesail study` folder: how the study ended, the
// convergence and per-case plots drawn from the folder's own scripts, the
// objective, the optimum against the baseline per case, the design
// variables with their bounds (a best value at a bound marked), constraint
// activity and the evaluation counts. A study without a usable design shows
// its reason and no numbers. A Pareto study adds its front (plot, knee,
// table of designs) and the SHOL envelopes of its designs when present.
#include <filesystem>
#include <vector>

#include "core/json_file.hpp"
#include "report/csv_text.hpp"
#include "report/section.hpp"

namespace bladesail::report {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

/// The definition's entry for variable `name` (bounds, scale), or null.
json defined_variable(const json& definition, const std::string& name) {
  for (const json& v : definition.value("design_variables", json::array())) {
    if (v.value("name", "") == name) return v;
  }
  return nullptr;
}

/// Whether `value` lies at a bound: within 1e-9 of the variable's scale, as
/// the study's summary decides (optim/solve.cpp).
bool at_bound(double value, double lower, double upper, double scale) {
  return value <= lower + 1e-9 * scale || value >= upper - 1e-9 * scale;
}

void variables_table(Html& html, const json& optimum, const json& definition) {
  std::vector<Row> rows;
  const bool have_best = optimum.contains("design_variables");
  const json list =
      have_best ? optimum["design_variables"] : definition.value("design_variables", json::array());
  for (const json& v : list) {
    const std::string name = v.value("name", "");
    const json def = defined_variable(definition, name);
    const double lower = v.value("lower", 0.0), upper = v.value("upper", 0.0);
    const double scale = def.is_object() ? def.value("scale", upper - lower) : upper - lower;
    const bool bound = have_best && v.contains("value") && v["value"].is_number() &&
                       at_bound(v["value"].get<double>(), lower, upper, scale);
    rows.push_back({name, json_number(v, "/lower", 6), json_number(v, "/upper", 6),
                    have_best ? json_number(v, "/baseline", 6) : json_number(v, "/initial", 6),
                    have_best ? json_number(v, "/value", 6) : "-",
                    bound ? Cell("at bound", "bound") : Cell()});
  }
  html.element("h3", "Design variables");
  table(html, {"variable", "lower", "upper", "baseline", "best", ""}, rows, "variables");
}

std::string case_value(const json& c, const std::string& metric) {
  if (c.value("status", "") != "completed") {
    return c.value("status", "?") + (c.contains("failure") ? ": " + json_text(c, "/failure") : "");
  }
  return json_number(c, "/values/" + metric, 6);
}

void cases_table(Html& html, const json& optimum) {
  const std::string metric = json_text(optimum, "/objective/metric");
  std::vector<Row> rows;
  for (const json& c : optimum.value("cases", json::array())) {
    rows.push_back({json_text(c, "/id"), json_text(c, "/name"), json_number(c, "/weight"),
                    case_value(c.value("baseline", json::object()), metric),
                    case_value(c.value("best", json::object()), metric)});
  }
  html.element("h3", "Optimum against the baseline per case (" + metric + ")");
  table(html, {"case", "name", "weight", "baseline", "best design"}, rows, "cases");
}

void constraints_table(Html& html, const json& optimum) {
  const json list = optimum.value("constraints", json::array());
  if (list.empty()) return;
  std::vector<Row> rows;
  for (const json& c : list) {
    const std::string status = json_text(c, "/status");
    rows.push_back({json_text(c, "/aggregate") + " of " + json_text(c, "/metric"),
                    json_number(c, "/limit", 6), json_number(c, "/baseline", 6),
                    json_number(c, "/best", 6),
                    Cell(status, status == "violated" ? "fail" : status)});
  }
  html.element("h3", "Constraints");
  table(html, {"constraint (<= limit)", "limit", "baseline", "best design", "status"}, rows,
        "constraints");
}

void outcome_lines(Html& html, const json& optimum) {
  const bool success = optimum.value("success", false);
  html.element("p",
               (success ? "Ended: " : "FAILED: ") + json_text(optimum, "/termination") + " (" +
                   json_text(optimum, "/message") + ")",
               {{"class", success ? "pass" : "fail"}});
  if (optimum.contains("incomplete")) note(html, json_text(optimum, "/incomplete"));
  if (optimum.contains("reason")) {
    html.element("p", "No usable design: " + json_text(optimum, "/reason"),
                 {{"class", "fail reason"}});
  }
  const json e = optimum.value("evaluations", json::object());
  key_value_table(
      html, {{"Driver", json_text(optimum, "/driver")},
             {"Design points", json_text(e, "/design_points") + " (" +
                                   json_text(e, "/driver_requests") + " requested by the driver)"},
             {"Transients", json_text(e, "/transients_run") + " run, " +
                                json_text(e, "/transients_reused") + " reused, " +
                                json_text(e, "/transient_failures") + " failed"},
             {"Wall time (s)", json_number(e, "/wall_time_s")}});
  if (!optimum.contains("objective")) return;
  html.element("h3", "Objective");
  key_value_table(html,
                  {{"Objective", json_text(optimum, "/objective/aggregate") + " of " +
                                     json_text(optimum, "/objective/metric")},
                   {"Baseline", json_number(optimum, "/objective/baseline", 6)},
                   {"Best design", json_number(optimum, "/objective/best", 6) + " (design point " +
                                       json_text(optimum, "/best/design_point") + ")"}});
}

/// The design points of history.csv that did not complete, with their reasons.
void failed_points(Html& html, const fs::path& history) {
  std::error_code ec;
  if (!fs::is_regular_file(history, ec)) return;
  const TextTable t = read_csv_text(history);
  const std::size_t point = t.column("design_point"), status = t.column("status"),
                    failure = t.column("failure");
  if (status == t.columns.size()) return;
  std::vector<Row> rows;
  for (const std::vector<std::string>& r : t.rows) {
    if (r[status] == "ok") continue;
    rows.push_back({point < r.size() ? r[point] : "", Cell(r[status], "fail"),
                    failure < r.size() ? r[failure] : ""});
  }
  html.element("h3", "Design points that did not complete");
  if (rows.empty()) {
    note(html, "Every design point completed.");
  } else {
    table(html, {"design point", "status", "reason"}, rows, "failed-points");
  }
}

}  // namespace

void study_section(Html& html, SectionContext& ctx) {
  std::error_code ec;
  const fs::path definition_file = ctx.folder / "study_definition.json";
  const json definition = fs::is_regular_file(definition_file, ec)
                              ? read_json_file(definition_file).value("study", json::object())
                              : json::object();
  if (!fs::is_regular_file(ctx.folder / "optimum.json", ec)) {
    heading(html, ctx, "Study", json_text(definition, "/name"));
    note(html, "No results yet: optimum.json is missing (the study has not written its outputs).");
    variables_table(html, json::object(), definition);
    return;
  }
  const json optimum = read_json_file(ctx.folder / "optimum.json");
  heading(html, ctx, "Study", json_text(optimum, "/study"));
  outcome_lines(html, optimum);
  folder_plot(html, ctx, "convergence", "Convergence: objective of each design point.");
  folder_plot(html, ctx, "cases", "Baseline and best design per case.");
  if (optimum.contains("objective")) cases_table(html, optimum);
  variables_table(html, optimum, definition);
  constraints_table(html, optimum);
  failed_points(html, ctx.folder / "history.csv");
  if (fs::is_regular_file(ctx.folder / "pareto.json", ec)) pareto_part(html, ctx);
  file_links(html, ctx,
             {"optimum.json", "optimum_rotor.json", "optimum_case.json", "history.csv", "cases.csv",
              "summary.txt", "pareto.json", "pareto.csv", "study_definition.json"});
}

}  // namespace bladesail::report
