// The files a Pareto study (two or three objectives) writes beside the
// study's own (optim/study_outputs.hpp; docs/theory/study.md §9):
//   pareto.csv   one row per design of the front, sorted by the first
//                objective and labelled P1, P2, …, then the baseline: label,
//                role ("knee", "best <objective>" for an extreme, "baseline"),
//                design point, feasibility, whether on the front, the design
//                variables, the objectives, the metric constraints' aggregates;
//   pareto.json  the same designs with the method, the objectives, the knee,
//                the hypervolume and its reference point, and the ε-constraint
//                subproblems with how each ended;
//   pareto.gp    the gnuplot script drawing pareto.svg from pareto.csv: the
//                front with its designs labelled, the knee and the baseline
//                marked (two objectives); a scatter-plot matrix of every pair
//                of objectives (three).
// Text from the study file reaches the CSV through csv_field() and the script
// through gnuplot_quote(). Every file is replaced atomically.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "optim/solve.hpp"
#include "optim/study.hpp"

namespace bladesail::optim {

/// A design the Pareto files list: a front design (labelled P1, P2, … by the
/// first objective) or the baseline.
struct ParetoDesign {
  std::string label;      ///< "P1", …, or "baseline".
  std::string role;       ///< "knee", "best <objective>" (joined by "; "), "baseline" or "".
  std::size_t index = 0;  ///< Into StudySummary::history.
  bool on_front = false;
};

/// The rows of pareto.csv, in its order: the front, then the baseline (the
/// study must have a front: summary.pareto set).
std::vector<ParetoDesign> pareto_designs(const Study& study, const StudySummary& summary);

/// The pareto.json document (the study must have a front: summary.pareto set).
nlohmann::json pareto_json(const Study& study, const StudySummary& summary);

/// Writes pareto.csv, pareto.json and pareto.gp into `dir`.
void write_pareto_outputs(const Study& study, const StudySummary& summary,
                          const std::filesystem::path& dir);

/// The Pareto section of summary.txt: the front's designs, the knee, the
/// hypervolume, the subproblems.
std::string pareto_report(const Study& study, const StudySummary& summary);

/// The script drawing pareto.svg (objective labels as the axes).
std::string pareto_gnuplot_script(const std::string& title,
                                  const std::vector<std::string>& objectives,
                                  std::size_t first_objective_column);

}  // namespace bladesail::optim
