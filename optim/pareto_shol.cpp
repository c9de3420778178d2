#include "optim/pareto_shol.hpp"

#include <algorithm>

#include "analysis/case_schema.hpp"
#include "analysis/shol.hpp"
#include "core/json_file.hpp"
#include "core/json_patch.hpp"
#include "core/schema.hpp"
#include "optim/pareto_outputs.hpp"

namespace bladesail::optim {

namespace {

using nlohmann::json;
namespace fs = std::filesystem;

/// The plot label of a front design from its pareto.csv role: "knee P3",
/// "best X (P1)", "knee P3, best X".
std::string front_design_label(const ParetoDesign& d) {
  std::string label;
  bool knee = false;
  std::size_t start = 0;
  while (start <= d.role.size()) {
    const std::size_t end = std::min(d.role.find("; ", start), d.role.size());
    const std::string part = d.role.substr(start, end - start);
    if (part == "knee") {
      knee = true;
      label += (label.empty() ? "" : ", ") + part + " " + d.label;
    } else if (!part.empty()) {
      label += (label.empty() ? "" : ", ") + part;
    }
    start = end + 2;
  }
  return knee ? label : label + " (" + d.label + ")";
}

/// Whether `role` ("knee", "best ") begins one of the "; "-joined roles of `d`.
bool has_role(const ParetoDesign& d, const std::string& role) {
  return d.role.rfind(role, 0) == 0 || d.role.find("; " + role) != std::string::npos;
}

std::string study_file(const Study& s) { return s.file.string(); }

}  // namespace

std::vector<SholDesign> pareto_shol_designs(const Study& study, const StudySummary& s) {
  if (!s.pareto || s.pareto->front.empty()) return {};
  const std::vector<ParetoDesign> rows = pareto_designs(study, s);
  std::vector<const ParetoDesign*> chosen{&rows.back()};  // the baseline
  for (const ParetoDesign& d : rows) {
    if (d.on_front && has_role(d, "knee")) chosen.push_back(&d);
  }
  for (const ParetoDesign& d : rows) {
    if (d.on_front && !has_role(d, "knee") && has_role(d, "best ")) chosen.push_back(&d);
  }
  std::vector<SholDesign> out;
  for (const ParetoDesign* d : chosen) {
    const std::string label = d->label == "baseline" ? "baseline" : front_design_label(*d);
    // One sweep per design vector: a design in several roles gets every label.
    auto same = std::find_if(out.begin(), out.end(), [&](const SholDesign& o) {
      return s.history[o.design_point].x == s.history[d->index].x;
    });
    if (same != out.end()) {
      same->label += ", " + label;
    } else {
      out.push_back({d->label, label, d->index});
    }
  }
  return out;
}

json shol_template(const Study& study) {
  const fs::path& file = *study.pareto_shol;
  const json doc = schema::complete(read_json_input(file).value, analysis::shol_schema(),
                                    schema::context_for_file(file));
  return with_absolute_paths(doc, analysis::shol_schema(), file.parent_path());
}

json design_shol(const Study& study, json doc, const std::vector<double>& x,
                 const std::string& rotor_file, const std::string& label) {
  doc["rotor"] = rotor_file;
  doc["name"] = doc["name"].get<std::string>() + ": " + label;
  for (std::size_t i = 0; i < study.variables.size(); ++i) {
    const DesignVariable& v = study.variables[i];
    for (const Target& t : v.targets) {
      if (t.document != Document::kCase) continue;
      try {
        patch_number(doc, t.pointer, t.factor * x.at(i));
      } catch (const InputError& e) {
        throw InputError(study_file(study), "/pareto/shol",
                         "design variable \"" + v.name + "\" sets the case's " + t.pointer +
                             ", which the SHOL file " + study.pareto_shol->string() +
                             " must then hold as a number: " + e.issues().front().message);
      }
    }
  }
  return doc;
}

void check_pareto_shol(const Study& study, std::vector<InputIssue>& issues) {
  const std::string shol = study.pareto_shol->string();
  auto fail = [&](const std::string& why, const InputError& e) {
    std::string detail;
    for (const InputIssue& issue : e.issues()) detail += (detail.empty() ? "" : "; ") + issue.str();
    issues.push_back({study_file(study), "/pareto/shol", shol + " " + why + ": " + detail});
  };
  try {
    (void)analysis::load_shol(*study.pareto_shol);
  } catch (const InputError& e) {
    return fail("is not a valid SHOL definition (kind \"shol\")", e);
  }
  json doc;
  try {
    doc = design_shol(study, shol_template(study), study.initial(), study.rotor_file.string(),
                      "baseline");
  } catch (const InputError& e) {
    issues.insert(issues.end(), e.issues().begin(), e.issues().end());
    return;
  }
  // The baseline's SHOL definition as load_shol() will check it after the study.
  std::vector<InputIssue> found;
  schema::validate(doc, analysis::shol_schema(), schema::context_for_file(*study.pareto_shol),
                   found);
  if (!found.empty()) {
    fail("with the baseline's case design variables set is not a valid SHOL definition",
         InputError(found));
  }
}

}  // namespace bladesail::optim
