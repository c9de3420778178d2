// The section of a `bladesail regress --out` folder: regress.json's table,
// one row per regression and quantity (stored, now, tolerance, PASS/FAIL),
// a failed regression's reason, and for an --update run what was recorded.
// The study folders of the regressions follow as sections of their own.
#include <vector>

#include "core/json_file.hpp"
#include "report/section.hpp"

namespace bladesail::report {

namespace {

using nlohmann::json;

Cell verdict(bool pass) { return pass ? Cell("PASS", "pass") : Cell("FAIL", "fail"); }

std::vector<Row> result_rows(const json& regressions) {
  std::vector<Row> rows;
  for (const json& r : regressions) {
    const std::string name = json_text(r, "/name");
    const json list = r.value("rows", json::array());
    for (const json& row : list) {
      rows.push_back({name, json_text(row, "/quantity"), json_number(row, "/stored", 8),
                      json_number(row, "/now", 8), json_number(row, "/tolerance", 3),
                      verdict(row.value("pass", false))});
    }
    if (list.empty() && r.contains("passed")) {
      rows.push_back({name, "", "", "", "", verdict(r.value("passed", false))});
    }
  }
  return rows;
}

std::vector<Row> update_rows(const json& regressions) {
  std::vector<Row> rows;
  for (const json& r : regressions) {
    if (!r.contains("updated")) continue;
    const std::string name = json_text(r, "/name");
    const bool updated = r.value("updated", false);
    for (const json& c : r.value("changes", json::array())) {
      rows.push_back({name, json_text(c, "/quantity"), json_number(c, "/old", 8),
                      json_number(c, "/new", 8), updated ? Cell("updated", "pass") : Cell()});
    }
    if (!updated) rows.push_back({name, "", "", "", Cell("NOT updated", "fail")});
  }
  return rows;
}

}  // namespace

void regress_section(Html& html, SectionContext& ctx) {
  const json r = read_json_file(ctx.folder / "regress.json");
  const json regressions = r.value("regressions", json::array());
  heading(html, ctx, "Regression", ctx.folder.filename().string());
  if (r.contains("passed")) {
    const bool passed = r.value("passed", false);
    html.element("p", passed ? "All regressions pass." : "Some regressions FAIL.",
                 {{"class", passed ? "pass" : "fail"}});
    table(html, {"regression", "quantity", "stored", "now", "tolerance", "result"},
          result_rows(regressions), "regress");
  } else {
    html.element("p", "Baselines recorded (--update):");
    table(html, {"regression", "quantity", "old", "new", "result"}, update_rows(regressions),
          "regress");
  }
  html.open("ul", {{"class", "reasons"}});
  for (const json& e : regressions) {
    if (e.value("passed", true) || json_text(e, "/reason").empty()) continue;
    html.element("li",
                 "FAIL " + json_text(e, "/name") + " (" + json_text(e, "/file") +
                     "): " + json_text(e, "/reason"),
                 {{"class", "fail"}});
  }
  html.close("ul");
  file_links(html, ctx, {"regress.json", "regress.csv"});
}

}  // namespace bladesail::report
