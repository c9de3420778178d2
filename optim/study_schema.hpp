// The study file format (kind "study"): a design study over the settings of a
// base rotor and a base case — design variables addressed by JSON pointers,
// linear ordering constraints between them, the case matrix they are judged
// on, the objective and metric constraints (a metric of every case and an
// aggregate over the cases), the driver and the failure policy.
//
// This schema checks everything a study file says on its own (types, ranges,
// names that refer to each other, driver options that fit the driver); what
// needs the base documents (pointers that resolve, bounds within the targets'
// ranges, expanded cases that validate) is checked by load_study()
// (optim/study.hpp). Paths are relative to the study file.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "core/schema.hpp"

namespace bladesail::optim {

const schema::Node& study_schema();

/// The driver algorithms of the "driver" block's "algorithm" key.
const std::vector<std::string>& driver_algorithms();

/// Largest number of cases a study's matrix and extra cases may expand to.
inline constexpr std::size_t kMaxStudyCases = 10000;

}  // namespace bladesail::optim
