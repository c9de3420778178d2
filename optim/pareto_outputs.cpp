#include "optim/pareto_outputs.hpp"

#include <algorithm>
#include <iomanip>
#include <sstream>

#include "core/output_file.hpp"
#include "core/quoting.hpp"
#include "core/version.hpp"
#include "optim/aggregate.hpp"
#include "optim/study_run.hpp"

namespace bladesail::optim {

namespace {

using nlohmann::json;
namespace fs = std::filesystem;

using Row = ParetoDesign;

/// The roles of front position k: "knee", "best <objective>" for each
/// objective it is the front's lowest of (the first such design), joined by "; ".
std::string front_role(const Study& study, const StudySummary& s, std::size_t k) {
  const ParetoResult& r = *s.pareto;
  const std::vector<std::string> labels = objective_labels(study);
  std::string role = r.knee && *r.knee == k ? "knee" : "";
  for (std::size_t j = 0; j < labels.size(); ++j) {
    std::size_t lowest = 0;
    for (std::size_t q = 1; q < r.front.size(); ++q) {
      if (s.history[r.front[q]].objectives[j] < s.history[r.front[lowest]].objectives[j]) {
        lowest = q;
      }
    }
    if (lowest == k) role += (role.empty() ? "best " : "; best ") + labels[j];
  }
  return role;
}

/// "P1" for front position 0 (built by append: GCC 12 warns falsely on "P" + string).
std::string front_label(std::size_t k) {
  std::string label = "P";
  label += std::to_string(k + 1);
  return label;
}

}  // namespace

std::vector<ParetoDesign> pareto_designs(const Study& study, const StudySummary& s) {
  const ParetoResult& r = *s.pareto;
  std::vector<Row> out;
  for (std::size_t k = 0; k < r.front.size(); ++k) {
    out.push_back({front_label(k), front_role(study, s, k), r.front[k], true});
  }
  const bool base_on_front = std::find(r.front.begin(), r.front.end(), 0) != r.front.end();
  out.push_back({"baseline", "baseline", 0, base_on_front});
  return out;
}

namespace {

std::vector<std::string> constraint_names(const Study& study) {
  std::vector<std::string> names;
  for (const MetricConstraint& c : study.metric_constraints) {
    names.push_back(std::string(aggregate_name(c.of.aggregate)) + "_" + c.of.metric);
  }
  return names;
}

json row_json(const Study& study, const StudySummary& s, const Row& row) {
  const PointEvaluation& p = s.history[row.index];
  json j{{"label", row.label},
         {"role", row.role},
         {"design_point", row.index},
         {"on_front", row.on_front}};
  if (!p.ok) {
    // A failed baseline: its status and reason, no numbers.
    j["failure"] = p.failure;
    return j;
  }
  j["feasible"] = s.values[row.index].feasible();
  for (std::size_t i = 0; i < study.variables.size(); ++i) {
    j["variables"][study.variables[i].name] = p.x[i];
  }
  j["objectives"] = p.objectives;
  const std::vector<std::string> names = constraint_names(study);
  for (std::size_t c = 0; c < names.size(); ++c)
    j["constraints"][names[c]] = p.constraint_values[c];
  return j;
}

json subproblem_json(const std::vector<std::string>& labels, const StudySummary& s,
                     const ParetoSubproblem& p) {
  json j{{"role", p.role},
         {"minimizes", labels[p.objective]},
         {"anchor_of", p.anchor ? json(labels[*p.anchor]) : json(nullptr)},
         {"chain", p.chain},
         {"termination", termination_name(p.termination)},
         {"message", p.message},
         {"evaluations", p.evaluations}};
  if (p.role == "level") {
    for (std::size_t q = 0; q < p.epsilon.size(); ++q) j["epsilon"][labels[q + 1]] = p.epsilon[q];
  }
  j["best_design_point"] = p.best ? json(*p.best) : json(nullptr);
  if (p.best) j["best_objectives"] = s.history[*p.best].objectives;
  return j;
}

void write_csv(const Study& study, const StudySummary& s, const fs::path& file) {
  AtomicFile f(file);
  std::ostream& out = f.stream();
  out << "label,role,design_point,feasible,on_front";
  for (const DesignVariable& v : study.variables) out << "," << csv_field(v.name);
  for (const std::string& o : objective_labels(study)) out << "," << csv_field(o);
  for (const std::string& c : constraint_names(study)) out << "," << csv_field(c);
  out << "\n";
  for (const Row& row : pareto_designs(study, s)) {
    const PointEvaluation& p = s.history[row.index];
    out << row.label << "," << csv_field(row.role) << "," << row.index << ","
        << (s.values[row.index].feasible() ? 1 : 0) << "," << (row.on_front ? 1 : 0);
    // A failed baseline keeps its row with the numbers left empty.
    for (double x : p.x) out << "," << shortest_number(x);
    for (std::size_t j = 0; j < study.secondary_objectives.size() + 1; ++j) {
      out << "," << (p.ok ? shortest_number(p.objectives[j]) : "");
    }
    for (std::size_t c = 0; c < study.metric_constraints.size(); ++c) {
      out << "," << (p.ok ? shortest_number(p.constraint_values[c]) : "");
    }
    out << "\n";
  }
  f.commit();
}

}  // namespace

json pareto_json(const Study& study, const StudySummary& s) {
  const ParetoResult& r = *s.pareto;
  const std::vector<std::string> labels = objective_labels(study);
  json j{{"kind", "pareto_front"},
         {"study", study.name},
         {"bladesail_version", program_version()},
         {"method", r.method},
         {"termination", termination_name(s.termination)},
         {"message", s.message},
         {"objectives", labels}};
  json designs = json::array();
  std::optional<json> baseline;
  for (const Row& row : pareto_designs(study, s)) {
    if (row.label == "baseline") {
      baseline = row_json(study, s, row);
    } else {
      designs.push_back(row_json(study, s, row));
    }
  }
  j["front"] = designs;
  j["baseline"] = *baseline;
  if (r.front.empty()) {
    j["reason"] = "no feasible design among the " + std::to_string(r.candidates.size()) +
                  " candidates: no front";
  } else {
    j["knee"] = {{"label", front_label(*r.knee)},
                 {"design_point", r.front[*r.knee]},
                 {"distance", r.knee_distance}};
    j["hypervolume"] = {{"value", r.hypervolume},
                        {"reference", r.reference},
                        {"reference_from", r.reference_given ? "study" : "default rule"}};
  }
  j["candidates"] = r.candidates.size();
  if (r.method == "pagmo_nsga2") j["generations"] = r.generations;
  json subs = json::array();
  for (const ParetoSubproblem& p : r.subproblems) subs.push_back(subproblem_json(labels, s, p));
  if (!r.subproblems.empty()) j["subproblems"] = subs;
  j["files"] = {{"table", "pareto.csv"}, {"plot", "pareto.svg"}};
  return j;
}

void write_pareto_outputs(const Study& study, const StudySummary& s, const fs::path& dir) {
  write_csv(study, s, dir / "pareto.csv");
  write_file_atomic(dir / "pareto.gp", pareto_gnuplot_script(study.name, objective_labels(study),
                                                             6 + study.variables.size()));
  write_file_atomic(dir / "pareto.json", pareto_json(study, s).dump(1) + "\n");
}

std::string pareto_report(const Study& study, const StudySummary& s) {
  const ParetoResult& r = *s.pareto;
  const std::vector<std::string> labels = objective_labels(study);
  std::ostringstream o;
  o << "\nPareto front (" << r.method << "): " << r.front.size() << " designs from "
    << r.candidates.size() << " candidates";
  if (r.method == "pagmo_nsga2") o << ", " << r.generations << " generations";
  o << "\n";
  if (r.front.empty()) {
    o << "  No feasible candidate: no front.\n";
    return o.str();
  }
  o << std::left << "  " << std::setw(10) << "design";
  for (const std::string& l : labels) o << std::setw(std::max<std::size_t>(14, l.size() + 2)) << l;
  for (const DesignVariable& v : study.variables)
    o << std::setw(std::max<std::size_t>(12, v.name.size() + 2)) << v.name;
  o << "role\n";
  for (const Row& row : pareto_designs(study, s)) {
    const PointEvaluation& p = s.history[row.index];
    o << "  " << std::setw(10) << row.label;
    for (std::size_t j = 0; j < labels.size(); ++j) {
      o << std::setw(std::max<std::size_t>(14, labels[j].size() + 2))
        << (p.ok ? report_number(p.objectives[j]) : "failed");
    }
    for (std::size_t i = 0; i < study.variables.size(); ++i) {
      o << std::setw(std::max<std::size_t>(12, study.variables[i].name.size() + 2))
        << report_number(p.x[i], 6);
    }
    o << row.role << "\n";
  }
  o << "Knee: P" << *r.knee + 1 << " (distance " << report_number(r.knee_distance, 3)
    << " from the line between the extremes, objectives normalized by the front's range)\n"
    << "Hypervolume " << report_number(r.hypervolume, 6) << " to the reference (";
  for (std::size_t j = 0; j < r.reference.size(); ++j)
    o << (j ? ", " : "") << report_number(r.reference[j]);
  o << ") " << (r.reference_given ? "given in the study" : "by the default rule") << "\n";
  if (!r.subproblems.empty()) {
    o << "\nSubproblems (" << r.subproblems.size() << "):\n";
    for (const ParetoSubproblem& p : r.subproblems) {
      o << "  " << std::setw(10) << p.role << "chain " << std::setw(3) << p.chain << "min "
        << labels[p.objective];
      for (std::size_t q = 0; p.role == "level" && q < p.epsilon.size(); ++q) {
        o << ", " << labels[q + 1] << " <= " << report_number(p.epsilon[q]);
      }
      o << ": " << termination_name(p.termination) << ", " << p.evaluations << " evaluations"
        << (p.best ? ", best design point " + std::to_string(*p.best) : ", no feasible design")
        << "\n";
    }
  }
  return o.str();
}

std::string pareto_gnuplot_script(const std::string& title,
                                  const std::vector<std::string>& objectives,
                                  std::size_t first_objective_column) {
  std::ostringstream g;
  g << "# The Pareto front of the study: run `gnuplot pareto.gp` in this folder.\n"
    << "set datafile separator comma\n"
    << "front(c) = strcol(1) eq \"baseline\" ? NaN : column(c)\n"
    << "knee(c) = strstrt(strcol(2), \"knee\") > 0 ? column(c) : NaN\n"
    << "base(c) = strcol(1) eq \"baseline\" ? column(c) : NaN\n"
    << "set grid\nset key outside bottom center horizontal\n";
  auto pair = [&](std::size_t a, std::size_t b, bool labels) {
    const std::size_t ca = first_objective_column + a, cb = first_objective_column + b;
    g << "set xlabel " << gnuplot_quote(objectives[a]) << " noenhanced\n"
      << "set ylabel " << gnuplot_quote(objectives[b]) << " noenhanced\n"
      << "plot 'pareto.csv' skip 1 using (front(" << ca << ")):(front(" << cb << ")) with "
      << (objectives.size() == 2 ? "linespoints" : "points")
      << " pt 7 ps 0.8 lw 1.5 title 'front', \\\n";
    if (labels) {
      g << "     '' skip 1 using (front(" << ca << ")):(front(" << cb
        << ")):1 with labels offset 0.8,0.8 font ',9' notitle, \\\n";
    }
    g << "     '' skip 1 using (knee(" << ca << ")):(knee(" << cb
      << ")) with points pt 6 ps 2.2 lw 2 title 'knee', \\\n"
      << "     '' skip 1 using (base(" << ca << ")):(base(" << cb
      << ")) with points pt 5 ps 1.2 title 'baseline'\n";
  };
  if (objectives.size() == 2) {
    g << "set terminal svg size 900,620 dynamic enhanced font 'Helvetica,12'\n"
      << "set output 'pareto.svg'\n"
      << "set title " << gnuplot_quote(title) << " noenhanced\n";
    pair(0, 1, true);
  } else {
    // Three objectives: the scatter-plot matrix, row r and column c showing
    // objective r against objective c, each objective's name on the diagonal.
    g << "set terminal svg size 1200,1200 dynamic enhanced font 'Helvetica,10'\n"
      << "set output 'pareto.svg'\n"
      << "set key off\n"
      << "set multiplot layout 3,3 title "
      << gnuplot_quote(title + " (circle: knee, square: baseline)") << " noenhanced\n";
    for (std::size_t r = 0; r < 3; ++r) {
      for (std::size_t c = 0; c < 3; ++c) {
        if (r != c) {
          pair(c, r, false);
          continue;
        }
        g << "unset xlabel\nunset ylabel\nunset border\nunset tics\nunset grid\n"
          << "set label 1 " << gnuplot_quote(objectives[r])
          << " at graph 0.5, graph 0.5 center noenhanced font ',12'\n"
          << "plot [0:1][0:1] NaN notitle\n"
          << "unset label 1\nset border\nset tics\nset grid\n";
      }
    }
    g << "unset multiplot\n";
  }
  return g.str();
}

}  // namespace bladesail::optim
