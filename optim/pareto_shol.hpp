// The SHOL envelopes a Pareto study draws for some of its designs when the
// study gives "pareto": {"shol": FILE} (docs/theory/study.md §9): which
// designs, and the SHOL definition of each.
//
// Designs: the baseline, the knee and each objective's best design of the
// front (the "knee" and "best <objective>" roles of pareto.csv), in that
// order; a design that holds several roles (or the same design vector twice)
// is swept once, under every role. Its folder is named by its pareto.csv
// label ("baseline", "P3"), its plot label by its roles ("baseline",
// "knee P3", "best max of max_up_tip_pct_R (P1)").
//
// A design's SHOL definition is the study's SHOL file completed with its
// defaults, every relative path in it made absolute (against the SHOL
// file's folder), its rotor replaced by the design's rotor file, and every
// design variable target on the case document set at the same JSON pointer
// of the SHOL document (a SHOL file holds the operation, controls, ship and
// atmosphere blocks of a case); the SHOL file's own sweep, criteria, solver
// and failure policy are kept.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "optim/solve.hpp"
#include "optim/study.hpp"

namespace bladesail::optim {

/// One design whose SHOL envelope a Pareto study computes.
struct SholDesign {
  std::string folder;            ///< Its pareto.csv label: DIR/pareto_shol/FOLDER.
  std::string label;             ///< Its roles, for the plot and the messages.
  std::size_t design_point = 0;  ///< Into StudySummary::history.
};

/// The designs above, for a study with a front (summary.pareto set, front
/// not empty); empty otherwise.
std::vector<SholDesign> pareto_shol_designs(const Study& study, const StudySummary& summary);

/// The study's SHOL file read and completed, every relative path made
/// absolute; throws InputError naming the SHOL file.
nlohmann::json shol_template(const Study& study);

/// `shol_template` as the SHOL definition of design `x`: "rotor" set to
/// `rotor_file`, the name to "SHOL NAME: LABEL", every case target written.
/// Throws InputError (naming the study file, /pareto/shol and the design
/// variable) if a case target is not a number of the SHOL document.
nlohmann::json design_shol(const Study& study, nlohmann::json shol_template,
                           const std::vector<double>& x, const std::string& rotor_file,
                           const std::string& label);

/// Load-time checks of "pareto"/"shol" (load_study): the file is a valid SHOL
/// definition (analysis::load_shol), every case target resolves to a number
/// of it, and the baseline's SHOL definition validates. Issues at the study
/// file's /pareto/shol.
void check_pareto_shol(const Study& study, std::vector<InputIssue>& issues);

}  // namespace bladesail::optim
