// The CaseRunner of a real study: a (patched rotor, patched case) pair
// becomes one engagement/disengagement transient through analysis::simulate().
//
// Relative paths in the rotor document resolve against the study's rotor
// file's folder, those in case documents against the base case file's folder
// (blocks the study file wrote are made absolute when the study is loaded).
// Every data file is read once per runner (analysis::InputCache), the blade
// model and mode sets built once per distinct structural content (the
// PreparationCache inside it), both shared read-only by every thread; a
// design variable that changes only the case (collective schedules aside:
// the start collective enters the model) reuses the rotor's preparation.
// The record key's dependencies are the content hashes of every data file the
// transient reads (airfoil tables, profiles, airwake data, spectra), so a
// changed data file never matches an old record. Each transient runs
// single-threaded (the evaluator runs transients in parallel); results do not
// depend on that.
#pragma once

#include "optim/evaluator.hpp"
#include "optim/study.hpp"

namespace bladesail::optim {

/// The runner of `study` (which must outlive it).
CaseRunner transient_runner(const Study& study);

}  // namespace bladesail::optim
