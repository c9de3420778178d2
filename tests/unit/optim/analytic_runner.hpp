// A closed-form stand-in for the transient behind the study engine's own
// interface (optim::CaseRunner): the test studies write two design variables
// into the base case's wind (u = speed_kt / 10, v = direction_deg / 10) and
// the runner computes "metrics" of known functions of (u, v, the case's
// initial azimuth), so the whole pointer → patch → evaluator → recorder →
// driver path is exercised against known optima in microseconds.
#pragma once

#include <atomic>
#include <functional>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "optim/evaluator.hpp"

namespace bladesail::optim::testing {

/// What a closed-form "transient" sees of its patched case.
struct AnalyticPoint {
  double u = 0.0, v = 0.0;
  double azimuth_deg = 0.0;
  double azimuth_step_deg = 0.0;  ///< The solver's (halved by a retry).
};

/// A metric as a function of the point; nullopt makes the run fail.
using AnalyticFunction = std::function<std::optional<double>(const AnalyticPoint&)>;

/// The runner: max_down_tip_pct_R = down(p), max_up_tip_pct_R = up(p) (0 if
/// empty). `runs`, when given, counts the runs (not the preparations).
CaseRunner analytic_runner(AnalyticFunction down, AnalyticFunction up = {},
                           std::atomic<long>* runs = nullptr);

/// A study document on the bundled H-46 engagement case with the two
/// variables u, v ∈ [0, 4] (baseline 2, 2), `cases` (a "cases" block, may be
/// null), objective max_down_tip_pct_R with `aggregate`, driver `driver`.
nlohmann::json analytic_study(const nlohmann::json& driver, const std::string& aggregate = "max",
                              const nlohmann::json& cases = nullptr);

}  // namespace bladesail::optim::testing
