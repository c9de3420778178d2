// What a Pareto study (two or three objectives) finds, beside the history of
// every design point it evaluated (StudySummary, optim/solve.hpp).
//
// Conventions: every index is into StudySummary::history; objectives are
// minimized and read from PointEvaluation::objectives. The front holds the
// feasible, mutually non-dominated designs among the candidates (ε-constraint:
// the best design of every subproblem; NSGA-II: the final population),
// sorted by the first objective. The knee and the hypervolume are those of
// optim/pareto_front.hpp on the front.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "optim/driver.hpp"

namespace bladesail::optim {

/// One single-objective subproblem of the ε-constraint method.
struct ParetoSubproblem {
  /// "anchor": minimize objective `objective` alone; "tie-break": minimize
  /// `objective` with the anchor's own objective (and those of its earlier
  /// tie-breaks) kept at the values reached, so that the anchor is not
  /// weakly dominated; "level": minimize the first objective with every
  /// further objective j ≤ epsilon[j − 1].
  std::string role;
  std::size_t objective = 0;          ///< The one minimized.
  std::optional<std::size_t> anchor;  ///< Anchor and tie-break: the anchor's objective.
  std::vector<double> epsilon;
  std::size_t chain = 0;  ///< Subproblems of a chain are warm-started one from the other.
  DriverTermination termination = DriverTermination::kCompleted;
  std::string message;
  std::optional<std::size_t> best;  ///< Its best feasible design (unset: none feasible).
  long evaluations = 0;             ///< Design points its driver asked for.
};

struct ParetoResult {
  std::string method;                   ///< "epsilon_constraint" or "pagmo_nsga2".
  std::vector<std::size_t> candidates;  ///< The designs the front was chosen from.
  std::vector<std::size_t> front;       ///< Sorted by the first objective.
  std::optional<std::size_t> knee;      ///< Position in `front`.
  double knee_distance = 0.0;           ///< In normalized objectives.
  std::vector<double> reference;        ///< The hypervolume's reference point.
  bool reference_given = false;         ///< From the study file (else the default rule).
  double hypervolume = 0.0;
  std::vector<ParetoSubproblem> subproblems;  ///< ε-constraint.
  long generations = 0;                       ///< NSGA-II: generations evolved.
};

}  // namespace bladesail::optim
