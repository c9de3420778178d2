// Helpers shared by the driver bodies (optim/nlopt_driver.cpp,
// optim/ipopt_driver.cpp, optim/doe_driver.cpp): the sanity checks of a DriverProblem, reading an
// algorithm option from the completed driver block, the stop request, and a
// batch evaluation that checks the evaluator's side of the contract.
//
// Conventions: a problem or an option block the study runner should never
// have produced is a programming error of the caller and throws
// std::invalid_argument (the study file itself is checked at load, with
// InputError); an evaluator that breaks its contract (wrong number of
// results) throws std::logic_error.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "optim/driver.hpp"

namespace bladesail::optim::detail {

/// Checks sizes (lower, upper, initial of one size n ≥ 1), lower < upper,
/// lower ≤ initial ≤ upper, an evaluator, and max_evaluations ≥ 1.
inline void check_driver_problem(const DriverProblem& p, const DriverOptions& o,
                                 const std::string& who) {
  const std::size_t n = p.lower.size();
  if (n == 0 || p.upper.size() != n || p.initial.size() != n) {
    throw std::invalid_argument(who + ": lower, upper and initial must have one size n >= 1 (got " +
                                std::to_string(p.lower.size()) + ", " +
                                std::to_string(p.upper.size()) + ", " +
                                std::to_string(p.initial.size()) + ")");
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!(p.lower[i] < p.upper[i]) || !(p.lower[i] <= p.initial[i]) ||
        !(p.initial[i] <= p.upper[i])) {
      throw std::invalid_argument(who + ": variable " + std::to_string(i) +
                                  " needs lower < upper and initial within them");
    }
  }
  if (!p.evaluate) throw std::invalid_argument(who + ": the problem has no evaluator");
  if (o.max_evaluations < 1) throw std::invalid_argument(who + ": max_evaluations must be >= 1");
}

/// options.options[key] as T; std::invalid_argument naming the key when it is
/// missing or of another type (the block is the completed one: every key of
/// the algorithm's schema is present).
template <class T>
T driver_option(const DriverOptions& o, const std::string& key) {
  const auto it = o.options.find(key);
  if (it == o.options.end()) {
    throw std::invalid_argument("driver " + o.algorithm + ": option \"" + key + "\" is missing");
  }
  try {
    return it->template get<T>();
  } catch (const nlohmann::json::exception&) {
    throw std::invalid_argument("driver " + o.algorithm + ": option \"" + key +
                                "\" has the wrong type (" + it->dump() + ")");
  }
}

/// True when the problem asks to stop now.
inline bool stop_requested(const DriverProblem& p) { return p.should_stop && p.should_stop(); }

/// Why the problem asked to stop (kInterrupted when it does not say).
inline DriverTermination stop_reason(const DriverProblem& p) {
  return p.stop_reason ? p.stop_reason() : DriverTermination::kInterrupted;
}

/// The words of a stop request for DriverResult::message.
inline std::string stop_message(DriverTermination why) {
  return why == DriverTermination::kMaxWallTime ? "the wall-time budget (max_wall_time_s) elapsed"
                                                : "stop requested (interrupted)";
}

/// problem.evaluate(z), checking that it returned one value per point.
inline std::vector<PointValue> evaluate_checked(const DriverProblem& p,
                                                const std::vector<std::vector<double>>& z) {
  std::vector<PointValue> v = p.evaluate(z);
  if (v.size() != z.size()) {
    throw std::logic_error("driver: the evaluator returned " + std::to_string(v.size()) +
                           " values for " + std::to_string(z.size()) + " design points");
  }
  return v;
}

}  // namespace bladesail::optim::detail
