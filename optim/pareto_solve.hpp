// The Pareto drivers of a study with two or three objectives
// (docs/theory/study.md §9), run by solve() after the baseline:
//
//  * ε-constraint: anchors first (each metric objective minimized alone,
//    side by side), each made lexicographic by tie-breaks (the other
//    objectives minimized in turn, the anchor's own kept at its minimum), so
//    that no anchor is weakly dominated; then a grid of ε levels of the
//    further objectives, `levels` per objective evenly spaced strictly
//    between their best and worst values over the anchors (a design-variable
//    objective: between its lower bound and its largest value over the anchors). Each level is the
//    subproblem "minimize the first objective, every further objective ≤ its
//    ε, the study's own constraints kept", solved by the study's `solver`.
//    Levels form rows (one per combination of the later objectives' levels,
//    one row for two objectives); each row is swept from both ends inward by
//    two chains: from the tightest level, warm-started at the anchor of the
//    swept objective, and from the loosest, warm-started at the first
//    objective's anchor; every later subproblem of a chain starts at its
//    predecessor's best design. All chains run side by side
//    (optim/lockstep.hpp), each round of their batches one evaluator batch.
//  * NSGA-II (pagmo2, optim/nsga2_driver.cpp): the baseline and
//    population − 1 seeded random designs, `generations` generations, each
//    generation one batch. An infeasible design's objectives are each
//    raised by 1000 × (1 + |its baseline value|) × its largest normalized
//    violation, so that it loses to feasible designs; it is never on the front.
//
// Either way the front is the feasible, non-dominated set of the candidates,
// with its knee and hypervolume (pareto_result.hpp), and the summary's best
// design is the knee.
#pragma once

#include <cstddef>
#include <vector>

#include "optim/driver.hpp"
#include "optim/study_run.hpp"

namespace bladesail::optim {

/// Runs the study's Pareto driver; `control` supplies should_stop and
/// stop_reason. Fills run.summary().pareto and sets its best to the knee.
DriverResult solve_pareto(StudyRun& run, const DriverProblem& control);

/// NSGA-II's part: evolves the population; returns the final population
/// (history indices) in `population` and the generations evolved.
DriverResult run_nsga2(StudyRun& run, const DriverProblem& control,
                       std::vector<std::size_t>& population, long& generations);

}  // namespace bladesail::optim
