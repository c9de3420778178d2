#include "optim/study_outputs.hpp"

#include <charconv>
#include <cmath>
#include <sstream>

#include "core/output_file.hpp"
#include "core/quoting.hpp"
#include "core/version.hpp"
#include "optim/aggregate.hpp"
#include "optim/pareto_outputs.hpp"

namespace bladesail::optim {

namespace {

using nlohmann::json;
namespace fs = std::filesystem;

/// A case's outcome: status, the values the study reads, reason when not completed.
json case_json(const Study& study, const CaseOutcome& c) {
  json j{{"status", case_status_name(c.status)}, {"attempts", c.attempts}};
  if (!c.values.empty()) {
    const std::vector<std::string> names = study_metric_names(study);
    for (std::size_t m = 0; m < names.size(); ++m) j["values"][names[m]] = c.values[m];
  }
  if (!c.failure.empty()) j["failure"] = c.failure;
  return j;
}

/// The index of the governing case at a design point: the largest objective metric.
std::optional<std::size_t> governing_case(const PointEvaluation& p) {
  std::optional<std::size_t> g;
  for (std::size_t k = 0; k < p.cases.size(); ++k) {
    if (!p.cases[k].values.empty() && (!g || p.cases[k].values[0] > p.cases[*g].values[0])) {
      g = k;
    }
  }
  return g;
}

json design_json(const Study& study, const PointEvaluation& best, const PointEvaluation& base) {
  json vars = json::array();
  for (std::size_t i = 0; i < study.variables.size(); ++i) {
    const DesignVariable& v = study.variables[i];
    json targets = json::array();
    for (const Target& t : v.targets) {
      targets.push_back({{"document", document_name(t.document)},
                         {"pointer", t.pointer},
                         {"value", t.factor * best.x[i]}});
    }
    vars.push_back({{"name", v.name},
                    {"value", best.x[i]},
                    {"baseline", base.x[i]},
                    {"lower", v.lower},
                    {"upper", v.upper},
                    {"targets", targets}});
  }
  return vars;
}

json constraints_json(const Study& study, const StudySummary& s, const PointEvaluation& best) {
  json out = json::array();
  for (std::size_t j = 0; j < study.metric_constraints.size(); ++j) {
    const MetricConstraint& c = study.metric_constraints[j];
    out.push_back(
        {{"metric", c.of.metric},
         {"aggregate", aggregate_name(c.of.aggregate)},
         {"limit", s.constraint_limits[j]},
         {"best", best.constraint_values[j]},
         {"baseline", s.baseline().constraint_values[j]},
         {"status", constraint_status(best.constraint_values[j], s.constraint_limits[j])}});
  }
  return out;
}

}  // namespace

json optimum_json(const Study& study, const StudySummary& s) {
  json j{{"kind", "study_result"},
         {"study", study.name},
         {"bladesail_version", program_version()},
         {"driver", study.driver.algorithm},
         {"termination", termination_name(s.termination)},
         {"message", s.message},
         {"success", s.success()}};
  j["evaluations"] = {{"design_points", s.history.size()},
                      {"driver_requests", s.driver_evaluations},
                      {"transients_run", s.statistics.case_runs},
                      {"transients_reused", s.statistics.reused_runs},
                      {"transient_failures", s.statistics.failed_runs},
                      {"transient_time_s", s.statistics.run_time_s},
                      {"wall_time_s", s.wall_time_s}};
  if (!s.best) {
    // No usable design: the reason, and no numbers.
    j["best"] = nullptr;
    j["reason"] = s.history.empty() || s.history.front().ok ? s.message : s.history.front().failure;
    return j;
  }
  const PointEvaluation& best = s.history[*s.best];
  const PointEvaluation& base = s.baseline();
  j["best"] = {{"design_point", *s.best}, {"feasible", s.values[*s.best].feasible()}};
  j["objective"] = {{"metric", study.objective.metric},
                    {"aggregate", aggregate_name(study.objective.aggregate)},
                    {"best", best.objective},
                    {"baseline", base.objective}};
  j["design_variables"] = design_json(study, best, base);
  j["constraints"] = constraints_json(study, s, best);
  json cases = json::array();
  for (std::size_t k = 0; k < study.cases.size(); ++k) {
    cases.push_back({{"id", study.cases[k].id},
                     {"name", study.cases[k].name},
                     {"weight", study.cases[k].weight},
                     {"best", case_json(study, best.cases[k])},
                     {"baseline", case_json(study, base.cases[k])}});
  }
  j["cases"] = cases;
  if (const auto g = governing_case(best)) {
    j["governing_case"] = {{"id", study.cases[*g].id}, {"metrics", best.cases[*g].metrics}};
  }
  j["files"] = {{"rotor", "optimum_rotor.json"}, {"case", "optimum_case.json"}};
  return j;
}

namespace {

void write_history(const Study& study, const StudySummary& s, const fs::path& file) {
  AtomicFile f(file);
  std::ostream& out = f.stream();
  out << "design_point,status,feasible,objective,best_so_far";
  for (const DesignVariable& v : study.variables) out << "," << csv_field(v.name);
  for (const MetricConstraint& c : study.metric_constraints) {
    out << "," << csv_field(std::string(aggregate_name(c.of.aggregate)) + "_" + c.of.metric);
  }
  out << ",max_violation,failed_cases,transient_time_s,failure\n";
  std::optional<double> best;
  for (std::size_t i = 0; i < s.history.size(); ++i) {
    const PointEvaluation& p = s.history[i];
    const PointValue& v = s.values[i];
    if (v.feasible() && (!best || v.objective() < *best)) best = v.objective();
    const std::string status =
        p.ok ? "ok" : (p.interrupted ? "interrupted" : (p.invalid_design ? "invalid" : "failed"));
    out << i << "," << status << "," << (v.feasible() ? 1 : 0) << ","
        << (p.ok ? shortest_number(p.objective) : "") << ","
        << (best ? shortest_number(*best) : "");
    for (double x : p.x) out << "," << shortest_number(x);
    for (std::size_t j = 0; j < study.metric_constraints.size(); ++j) {
      out << "," << (p.ok ? shortest_number(p.constraint_values[j]) : "");
    }
    int failed = 0;
    for (const CaseOutcome& c : p.cases) failed += c.failed_attempts > 0 ? 1 : 0;
    out << "," << (p.ok ? shortest_number(v.max_violation()) : "") << "," << failed << ","
        << shortest_number(p.wall_time_s) << "," << csv_field(p.failure) << "\n";
  }
  f.commit();
}

void write_cases(const Study& study, const StudySummary& s, const fs::path& file) {
  AtomicFile f(file);
  std::ostream& out = f.stream();
  out << "case,name,weight,baseline,best\n";
  const PointEvaluation* best = s.best ? &s.history[*s.best] : nullptr;
  auto value = [](const PointEvaluation& p, std::size_t k) {
    return p.cases[k].values.empty() ? std::string("") : shortest_number(p.cases[k].values[0]);
  };
  for (std::size_t k = 0; k < study.cases.size(); ++k) {
    out << csv_field(study.cases[k].id) << "," << csv_field(study.cases[k].name) << ","
        << shortest_number(study.cases[k].weight) << ","
        << (s.history.empty() ? "" : value(s.baseline(), k)) << "," << (best ? value(*best, k) : "")
        << "\n";
  }
  f.commit();
}

/// The best design's rotor and governing case as files that `bladesail run`
/// takes from DIR (data paths absolute, the case's rotor the file beside it).
void write_ready_to_run(const Study& study, const StudySummary& s, const fs::path& dir) {
  const PointEvaluation& best = s.history[*s.best];
  const DesignPoint point = patch(study, best.x);
  write_file_atomic(
      dir / "optimum_rotor.json",
      with_absolute_paths(point.rotor, Document::kRotor, study.rotor_file.parent_path()).dump(2) +
          "\n");
  const std::size_t g = governing_case(best).value_or(0);
  json c = with_absolute_paths(point.cases[g], Document::kCase, study.case_file.parent_path());
  c["rotor"] = "optimum_rotor.json";
  c["name"] = study.name + ": best design, governing case " + study.cases[g].id;
  write_file_atomic(dir / "optimum_case.json", c.dump(2) + "\n");
}

}  // namespace

void write_study_outputs(const Study& study, const StudySummary& s, const fs::path& dir,
                         const std::string& incomplete_note) {
  write_history(study, s, dir / "history.csv");
  write_cases(study, s, dir / "cases.csv");
  if (s.best) write_ready_to_run(study, s, dir);
  const std::string title = incomplete_note.empty() ? study.name : study.name + " (incomplete)";
  write_file_atomic(dir / "convergence.gp",
                    convergence_gnuplot_script(title, objective_label(study)));
  write_file_atomic(dir / "cases.gp", cases_gnuplot_script(title, study.objective.metric));
  std::string report = s.full_report(study);
  if (s.pareto) {
    write_pareto_outputs(study, s, dir);
    report += pareto_report(study, s);
  }
  write_file_atomic(dir / "summary.txt",
                    (incomplete_note.empty() ? "" : incomplete_note + "\n\n") + report);
  json doc = optimum_json(study, s);
  // A Pareto study's optimum is its knee design; the front is in pareto.json.
  if (s.pareto) doc["pareto"] = "pareto.json";
  doc["record"] = "study.sqlite";
  if (!incomplete_note.empty()) doc["incomplete"] = incomplete_note;
  // optimum.json last: it says how the study ended.
  write_file_atomic(dir / "optimum.json", doc.dump(1) + "\n");
}

std::string convergence_gnuplot_script(const std::string& title, const std::string& objective) {
  std::ostringstream g;
  g << "# Convergence of the study: run `gnuplot convergence.gp` in this folder.\n"
    << "set terminal svg size 900,520 dynamic enhanced font 'Helvetica,12'\n"
    << "set output 'convergence.svg'\n"
    << "set datafile separator comma\n"
    << "set key autotitle columnhead\n"
    << "set title " << gnuplot_quote(title) << " noenhanced\n"
    << "set xlabel 'design point'\nset ylabel " << gnuplot_quote(objective) << " noenhanced\n"
    << "set grid\nset key top right\n"
    << "plot 'history.csv' using 1:($3 == 1 ? $4 : NaN) with points pt 7 ps 0.6 "
       "title 'feasible design points', \\\n"
    << "     '' using 1:(strcol(2) eq \"ok\" && $3 == 0 ? $4 : NaN) with points pt 6 ps 0.6 "
       "title 'infeasible', \\\n"
    << "     '' using 1:5 with steps lw 2 title 'best so far'\n";
  return g.str();
}

std::string cases_gnuplot_script(const std::string& title, const std::string& metric) {
  std::ostringstream g;
  g << "# Baseline vs best design per case: run `gnuplot cases.gp` in this folder.\n"
    << "set terminal svg size 1000,560 dynamic enhanced font 'Helvetica,11'\n"
    << "set output 'cases.svg'\n"
    << "set datafile separator comma\n"
    << "set title " << gnuplot_quote(title) << " noenhanced\n"
    << "set ylabel " << gnuplot_quote(metric) << " noenhanced\n"
    << "set key autotitle columnhead\nset yrange [0:*]\n"
    << "set style data histograms\nset style histogram clustered gap 1\n"
    << "set style fill solid 0.7 border -1\nset boxwidth 0.9\nset grid ytics\n"
    << "set xtics rotate by -60 noenhanced font ',8'\nset key top right\n"
    << "plot 'cases.csv' using 4:xtic(1) title 'baseline', '' using 5 title 'best design'\n";
  return g.str();
}

}  // namespace bladesail::optim
