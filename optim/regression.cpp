#include "optim/regression.hpp"

#include <cmath>
#include <sstream>

#include "core/error.hpp"
#include "core/input_file.hpp"
#include "core/json_file.hpp"
#include "core/output_file.hpp"
#include "core/quoting.hpp"
#include "core/schema.hpp"
#include "core/version.hpp"

namespace bladesail::optim {

namespace fs = std::filesystem;
using nlohmann::json;
using nlohmann::ordered_json;

// ------------------------------------------------------------ the tolerance rule

double allowed_difference(const Tolerance& t, double stored, double range) {
  if (!std::isfinite(stored) || !std::isfinite(range)) return std::nan("");
  return t.rel * std::fabs(stored) + t.abs_over_range * std::fabs(range);
}

bool within_tolerance(double now, double stored, const Tolerance& t, double range) {
  const double allowed = allowed_difference(t, stored, range);
  // Every comparison with NaN is false, so a NaN anywhere fails here.
  return std::isfinite(now) && std::fabs(now - stored) <= allowed;
}

const Tolerance& RegressionTolerances::of_variable(const std::string& name) const {
  const auto it = per_variable.find(name);
  return it == per_variable.end() ? variables : it->second;
}

// ------------------------------------------------------------ reading

namespace {

Tolerance read_tolerance(const json& j) {
  return {j["rel"].get<double>(), j["abs_over_range"].get<double>()};
}

RegressionTolerances read_tolerances(const json& j) {
  RegressionTolerances t;
  t.variables = read_tolerance(j["variables"]);
  t.objective = read_tolerance(j["objective"]);
  for (const auto& [name, v] : j["per_variable"].items()) t.per_variable[name] = read_tolerance(v);
  return t;
}

RegressionBaseline read_baseline(const json& j) {
  RegressionBaseline b;
  b.program_version = j["program_version"].get<std::string>();
  b.algorithm = j["algorithm"].get<std::string>();
  b.seed = j["seed"].get<std::uint64_t>();
  b.termination = j["termination"].get<std::string>();
  b.objective = j["objective"].get<double>();
  b.objective_range = j["objective_range"].get<double>();
  for (const auto& [name, v] : j["variables"].items()) b.variables[name] = v.get<double>();
  b.recorded_utc = j["recorded_utc"].get<std::string>();
  return b;
}

bool is_variable(const Study& study, const std::string& name) {
  for (const DesignVariable& v : study.variables) {
    if (v.name == name) return true;
  }
  return false;
}

std::string variable_list(const Study& study) {
  std::string list;
  for (const DesignVariable& v : study.variables)
    list += (list.empty() ? "\"" : ", \"") + v.name + "\"";
  return list;
}

/// Names in the tolerances and the baseline that are not the study's variables,
/// and study variables the baseline lacks.
void check_names(const Regression& r, bool check_baseline, std::vector<InputIssue>& issues) {
  const std::string file = r.file.string();
  for (const auto& [name, t] : r.tolerances.per_variable) {
    if (!is_variable(r.study, name)) {
      issues.push_back({file, schema::child_pointer("/tolerances/per_variable", name),
                        "no design variable of the study is named \"" + name +
                            "\" (design variables: " + variable_list(r.study) + ")"});
    }
  }
  if (!check_baseline || !r.baseline) return;
  for (const auto& [name, value] : r.baseline->variables) {
    if (!is_variable(r.study, name)) {
      issues.push_back({file, schema::child_pointer("/baseline/variables", name),
                        "no design variable of the study is named \"" + name +
                            "\" (the study changed? record the baseline again with `bladesail "
                            "regress --update`)"});
    }
  }
  for (const DesignVariable& v : r.study.variables) {
    if (r.baseline->variables.count(v.name) == 0) {
      issues.push_back({file, "/baseline/variables",
                        "missing the value of design variable \"" + v.name +
                            "\" (the study changed? record the baseline again with `bladesail "
                            "regress --update`)"});
    }
  }
}

}  // namespace

Regression load_regression(const fs::path& file, bool check_baseline) {
  const InputFile in = read_input_file(file);
  const json d = schema::complete(parse_json_text(in.bytes, file.string()), regression_schema(),
                                  schema::context_for_file(file));
  Regression r;
  r.file = file;
  r.name = d["name"].get<std::string>();
  // Parsed again to keep the key order for --update (the text parsed once already).
  r.document = ordered_json::parse(in.bytes);
  r.study = load_study((file.parent_path() / d["study"].get<std::string>()).lexically_normal());
  r.tolerances = read_tolerances(d["tolerances"]);
  if (d.contains("baseline")) r.baseline = read_baseline(d["baseline"]);
  std::vector<InputIssue> issues;
  if (r.study.multi_objective()) {
    // A front has no single optimum to pin: refused rather than compared by its knee alone.
    issues.push_back({file.string(), "/study",
                      "expected a study with one objective; \"" + d["study"].get<std::string>() +
                          "\" has \"objectives\" (a Pareto study), which regress does not "
                          "compare yet"});
    throw InputError(std::move(issues));
  }
  check_names(r, check_baseline, issues);
  if (!issues.empty()) throw InputError(std::move(issues));
  return r;
}

// ------------------------------------------------------------ comparing

std::string not_comparable_reason(const Regression& r) {
  if (!r.baseline) {
    return "no baseline recorded yet: record one with `bladesail regress --update " +
           r.file.string() + "`";
  }
  const RegressionBaseline& b = *r.baseline;
  if (b.algorithm != r.study.driver.algorithm || b.seed != r.study.driver.seed) {
    return "the baseline is from another setting: recorded with algorithm " + b.algorithm +
           " and seed " + std::to_string(b.seed) + ", the study now has " +
           r.study.driver.algorithm + " and seed " + std::to_string(r.study.driver.seed) +
           " (record it again with --update if the change is intended)";
  }
  return "";
}

std::string not_converged_reason(const StudySummary& s) {
  const std::string words = s.message.empty() ? "" : ": " + s.message;
  switch (s.termination) {
    case DriverTermination::kConverged:
    case DriverTermination::kCompleted:
      break;
    case DriverTermination::kMaxEvaluations:
      return "the study did not converge: termination max_evaluations (its budget was spent "
             "after " +
             std::to_string(s.history.size()) +
             " design points, before its stop criterion was met; raise max_evaluations or "
             "loosen ftol_rel/xtol_rel in the study)";
    case DriverTermination::kMaxWallTime:
      return "the study did not converge: termination max_wall_time (max_wall_time_s elapsed)";
    default:
      return std::string("the study failed: termination ") + termination_name(s.termination) +
             words;
  }
  if (!s.best || !s.values[*s.best].ok) return "no design point was evaluated successfully";
  if (!s.values[*s.best].feasible()) {
    return "the best design is infeasible (a constraint is violated at every design point)";
  }
  return "";
}

namespace {

std::vector<RegressionRow> rows_of(const Regression& r, const RegressionBaseline& b,
                                   const PointEvaluation& best) {
  std::vector<RegressionRow> rows;
  for (std::size_t i = 0; i < r.study.variables.size(); ++i) {
    const DesignVariable& v = r.study.variables[i];
    const auto stored = b.variables.find(v.name);
    if (stored == b.variables.end()) continue;  // load_regression() refused it
    const Tolerance& t = r.tolerances.of_variable(v.name);
    const double range = v.upper - v.lower;
    rows.push_back({v.name, stored->second, best.x[i], allowed_difference(t, stored->second, range),
                    within_tolerance(best.x[i], stored->second, t, range)});
  }
  const Tolerance& t = r.tolerances.objective;
  rows.push_back({"objective", b.objective, best.objective,
                  allowed_difference(t, b.objective, b.objective_range),
                  within_tolerance(best.objective, b.objective, t, b.objective_range)});
  return rows;
}

}  // namespace

RegressionResult compare(const Regression& r, const StudySummary& s) {
  RegressionResult out;
  out.name = r.name;
  out.file = r.file;
  out.termination = termination_name(s.termination);
  out.reason = not_comparable_reason(r);
  if (!r.baseline) return out;
  if (s.best && s.values[*s.best].ok) out.rows = rows_of(r, *r.baseline, s.history[*s.best]);
  if (out.reason.empty()) out.reason = not_converged_reason(s);
  if (out.reason.empty()) {
    std::string failing;
    for (const RegressionRow& row : out.rows) {
      if (!row.pass) failing += (failing.empty() ? "" : ", ") + row.quantity;
    }
    if (!failing.empty()) out.reason = "out of tolerance: " + failing;
  }
  out.passed = out.reason.empty();
  return out;
}

RegressionRun run_regression(const Regression& r, const StudyOptions& options) {
  RegressionRun run;
  if (const std::string why = not_comparable_reason(r); !why.empty()) {
    run.result.name = r.name;
    run.result.file = r.file;
    run.result.reason = why;
    return run;
  }
  run.summary = solve(r.study, options);
  run.result = compare(r, *run.summary);
  return run;
}

// ------------------------------------------------------------ updating

RegressionBaseline new_baseline(const Study& study, const StudySummary& s,
                                const std::string& recorded_utc) {
  RegressionBaseline b;
  b.program_version = program_version();
  b.algorithm = study.driver.algorithm;
  b.seed = study.driver.seed;
  b.termination = termination_name(s.termination);
  const PointEvaluation& best = s.history.at(s.best.value());
  b.objective = best.objective;
  const double spread = std::fabs(s.baseline().objective - best.objective);
  b.objective_range = s.baseline().ok && std::isfinite(spread) ? spread : 0.0;
  for (std::size_t i = 0; i < study.variables.size(); ++i) {
    b.variables[study.variables[i].name] = best.x[i];
  }
  b.recorded_utc = recorded_utc;
  return b;
}

ordered_json baseline_json(const Study& study, const RegressionBaseline& b) {
  ordered_json variables = ordered_json::object();
  for (const DesignVariable& v : study.variables) variables[v.name] = b.variables.at(v.name);
  return {{"program_version", b.program_version},
          {"algorithm", b.algorithm},
          {"seed", b.seed},
          {"termination", b.termination},
          {"objective", b.objective},
          {"objective_range", b.objective_range},
          {"variables", variables},
          {"recorded_utc", b.recorded_utc}};
}

std::vector<BaselineChange> baseline_changes(const Regression& r, const RegressionBaseline& b) {
  std::vector<BaselineChange> out;
  for (const DesignVariable& v : r.study.variables) {
    BaselineChange c{v.name, std::nullopt, b.variables.at(v.name)};
    if (r.baseline && r.baseline->variables.count(v.name) > 0) {
      c.old = r.baseline->variables.at(v.name);
    }
    out.push_back(c);
  }
  BaselineChange c{"objective", std::nullopt, b.objective};
  if (r.baseline) c.old = r.baseline->objective;
  out.push_back(c);
  return out;
}

ordered_json updated_document(const Regression& r, const RegressionBaseline& b) {
  ordered_json doc = r.document;
  doc["baseline"] = baseline_json(r.study, b);
  return doc;
}

void write_regression(const Regression& r, const RegressionBaseline& b) {
  write_file_atomic(r.file, updated_document(r, b).dump(2) + "\n");
}

// ------------------------------------------------------------ reporting

namespace {

json number_or_null(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }

}  // namespace

json result_json(const RegressionResult& r) {
  json rows = json::array();
  for (const RegressionRow& row : r.rows) {
    rows.push_back({{"quantity", row.quantity},
                    {"stored", number_or_null(row.stored)},
                    {"now", number_or_null(row.now)},
                    {"tolerance", number_or_null(row.tolerance)},
                    {"pass", row.pass}});
  }
  return {{"name", r.name},
          {"file", r.file.string()},
          {"passed", r.passed},
          {"reason", r.reason},
          {"termination", r.termination.empty() ? json(nullptr) : json(r.termination)},
          {"rows", rows}};
}

std::string results_csv(const std::vector<RegressionResult>& results) {
  std::ostringstream out;
  out << "regression,file,quantity,stored,now,tolerance,pass,regression_passed,reason\n";
  for (const RegressionResult& r : results) {
    const std::string head = csv_field(r.name) + "," + csv_field(r.file.string()) + ",";
    const std::string tail =
        std::string(r.passed ? "true" : "false") + "," + csv_field(r.reason) + "\n";
    if (r.rows.empty()) out << head << ",,,,false," << tail;
    for (const RegressionRow& row : r.rows) {
      out << head << csv_field(row.quantity) << "," << shortest_number(row.stored) << ","
          << shortest_number(row.now) << "," << shortest_number(row.tolerance) << ","
          << (row.pass ? "true" : "false") << "," << tail;
    }
  }
  return out.str();
}

}  // namespace bladesail::optim
