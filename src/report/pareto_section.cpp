// The Pareto part of a study section (pareto.json, pareto.csv): the front
// drawn from the folder's pareto.gp (knee and baseline marked by the
// script), the knee and hypervolume, the table of designs (label, role,
// objectives, design variables), and the SHOL envelopes of the designs
// (pareto_shol.gp) when the study computed them.
#include <vector>

#include "core/json_file.hpp"
#include "report/section.hpp"

namespace bladesail::report {

namespace {

using nlohmann::json;

Row design_row(const json& d, std::size_t objectives, const std::vector<std::string>& variables) {
  Row row{json_text(d, "/label"), json_text(d, "/role"), json_text(d, "/design_point"),
          d.value("on_front", false) ? "yes" : "no"};
  if (d.contains("failure")) {
    row.push_back(Cell("failed: " + json_text(d, "/failure"), "fail"));
    return row;
  }
  row.push_back(d.value("feasible", false) ? Cell("yes") : Cell("no", "fail"));
  for (std::size_t j = 0; j < objectives; ++j)
    row.push_back(json_number(d, "/objectives/" + std::to_string(j), 6));
  for (const std::string& v : variables) {
    const json vars = d.value("variables", json::object());
    row.push_back(vars.contains(v) && vars[v].is_number() ? number_text(vars[v].get<double>(), 6)
                                                          : "-");
  }
  return row;
}

void designs_table(Html& html, const json& p) {
  std::vector<std::string> header{"design", "role", "design point", "on front", "feasible"};
  const json objectives = p.value("objectives", json::array());
  for (const json& o : objectives)
    header.push_back(o.is_string() ? o.get<std::string>() : o.dump());
  std::vector<std::string> variables;
  const json baseline = p.value("baseline", json::object());
  const json baseline_variables = baseline.value("variables", json::object());
  for (const auto& [name, value] : baseline_variables.items()) {
    variables.push_back(name);
    header.push_back(name);
  }
  std::vector<Row> rows;
  for (const json& d : p.value("front", json::array()))
    rows.push_back(design_row(d, objectives.size(), variables));
  if (!baseline.empty()) rows.push_back(design_row(baseline, objectives.size(), variables));
  html.element("h4", "Designs");
  table(html, header, rows, "pareto");
}

}  // namespace

void pareto_part(Html& html, SectionContext& ctx) {
  const json p = read_json_file(ctx.folder / "pareto.json");
  html.element("h3", "Pareto front (" + json_text(p, "/method") + ")");
  if (p.contains("reason")) html.element("p", json_text(p, "/reason"), {{"class", "fail reason"}});
  folder_plot(html, ctx, "pareto", "Pareto front (circle: knee, square: baseline).");
  if (p.contains("knee")) {
    key_value_table(html,
                    {{"Knee", json_text(p, "/knee/label") + " (design point " +
                                  json_text(p, "/knee/design_point") + ", distance " +
                                  json_number(p, "/knee/distance", 3) + ")"},
                     {"Hypervolume", json_number(p, "/hypervolume/value", 6) + " (reference " +
                                         json_text(p, "/hypervolume/reference_from") + ")"},
                     {"Candidates", json_text(p, "/candidates")}});
  }
  designs_table(html, p);
  folder_plot(html, ctx, "pareto_shol",
              "SHOL envelopes of the baseline, knee and extreme designs.");
}

}  // namespace bladesail::report
