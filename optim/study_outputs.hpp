// The files a study writes in its output folder DIR (docs/theory/study.md §5):
//   optimum.json        the best design (variables, patched pointers and their
//                       values, objective, constraints, every case at the best
//                       design and at the baseline), how the study ended, the
//                       evaluation counts; a study that produced no usable
//                       design says why and holds no numbers for it;
//   optimum_rotor.json, optimum_case.json
//                       ready-to-run rotor and case files of the best design
//                       (the case: the governing one, the worst at the best
//                       design; data paths absolute);
//   history.csv         one row per design point, in evaluation order;
//   cases.csv           per case: the objective metric at the baseline and
//                       the best design (the bars plot's data);
//   summary.txt         StudySummary::full_report();
//   convergence.gp, cases.gp
//                       gnuplot scripts drawing convergence.svg and cases.svg
//                       from the CSV files (run in DIR; titles and labels are
//                       data quoted by gnuplot_quote, never script text).
// Every file is replaced atomically (core/output_file.hpp); OutputError on
// failure. Text from the study file reaches CSV through csv_field().
#pragma once

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "optim/solve.hpp"
#include "optim/study.hpp"

namespace bladesail::optim {

/// The optimum.json document.
nlohmann::json optimum_json(const Study& study, const StudySummary& summary);

/// Writes every file above but the plots' SVGs (draw them with gnuplot).
/// `incomplete_note` (non-empty for an interrupted study) is written as the
/// first line of summary.txt and into optimum.json ("incomplete").
void write_study_outputs(const Study& study, const StudySummary& summary,
                         const std::filesystem::path& dir, const std::string& incomplete_note = "");

/// The script drawing convergence.svg from history.csv: objective of every
/// feasible design point and the best so far vs design point index
/// (`objective` labels the axis).
std::string convergence_gnuplot_script(const std::string& title, const std::string& objective);
/// The script drawing cases.svg from cases.csv: baseline vs best per case.
std::string cases_gnuplot_script(const std::string& title, const std::string& metric);

}  // namespace bladesail::optim
