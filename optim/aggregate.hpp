// Aggregates of one case metric over a design point's cases: what a study's
// objective and metric constraints minimize or bound (docs/theory/study.md §3).
//
// Conventions: values g_i with weights w_i > 0 (the cases' weights) and
// groups (cases differing only in turbulence seed share a group). Every
// aggregate is "bad when large":
//  * max:  max_i g_i (weights ignored);
//  * mean: Σ w_i g_i / Σ w_i;
//  * ks:   g_max + ln(Σ w_i exp(ρ (g_i − g_max)) / Σ w_i) / ρ, the
//          Kreisselmeier–Steinhauser envelope with the weights normalized, so
//          that max − ln(W/w_min)/ρ ≤ ks ≤ max and ks → max as ρ → ∞ (written
//          around g_max so that no exponential overflows);
//  * cvar: the conditional value at risk at level α: the weighted mean of the
//          worst (1 − α) share of the total weight (the case straddling the
//          quantile counts with the part of its weight inside the tail), so
//          cvar(α=0) = mean and cvar → max as α → 1; "over seeds": CVaR within
//          each group, then the worst group;
//  * epigraph: not a scalar (each case is its own term); aggregate() refuses it.
#pragma once

#include <string>
#include <vector>

#include "optim/study.hpp"

namespace bladesail::optim {

/// One case's value of a metric.
struct CaseValue {
  double value = 0.0;
  double weight = 1.0;
  std::string group;  ///< StudyCase::group (cvar over seeds).
};

/// The aggregate `a` (its rho/alpha) of `values`; throws std::invalid_argument
/// for an empty list, a non-positive weight or Aggregate::kEpigraph.
double aggregate(const MetricAggregate& a, const std::vector<CaseValue>& values);

/// "max", "mean", "ks", "cvar", "epigraph".
const char* aggregate_name(Aggregate a);

}  // namespace bladesail::optim
