// The regression file format (kind "regression"): a design study whose
// optimum is a stored baseline that later versions of the program must
// reproduce within tolerances (docs/regression.md).
//
//   {"kind": "regression", "name": ..., "description"?: ...,
//    "study": "studies/NAME.study.json",          (relative to this file)
//    "tolerances": {"variables": {"rel": r, "abs_over_range": a},
//                   "objective": {"rel": r, "abs_over_range": a},
//                   "per_variable": {"NAME": {"rel": r, "abs_over_range": a}}},
//    "baseline": {"program_version", "algorithm", "seed", "termination",
//                 "objective", "objective_range", "variables": {NAME: value},
//                 "recorded_utc"}}
//
// The baseline block is absent until `bladesail regress --update` records it.
// This schema checks the file on its own; that its names match the study's
// design variables is checked by load_regression() (optim/regression.hpp).
#pragma once

#include "core/schema.hpp"

namespace bladesail::optim {

const schema::Node& regression_schema();

/// The default tolerances (docs/regression.md): design variables
/// 0.1 % of the stored value + 1 % of the bound range; the objective
/// 0.1 % of the stored value + 1 % of objective_range.
inline constexpr double kDefaultRelTolerance = 1e-3;
inline constexpr double kDefaultAbsOverRangeTolerance = 1e-2;

}  // namespace bladesail::optim
