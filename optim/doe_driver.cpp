// Designs of experiments (run_doe, optim/driver.hpp; the point constructions
// are documented in optim/doe_driver.hpp): the whole design is generated
// first, refused if it exceeds the budget, then evaluated in order in
// batches of at most kDoeBatchSize points, the stop request checked before
// each batch. A failed point ends the run (kEvaluationFailed) after its batch;
// the ok points of that batch still count and compete for the best point.
#include "optim/doe_driver.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

#include "optim/driver_support.hpp"

namespace bladesail::optim {

double doe_unit(std::mt19937_64& g) { return static_cast<double>(g() >> 11) * 0x1.0p-53; }

std::uint64_t doe_bounded(std::mt19937_64& g, std::uint64_t bound) {
  if (bound == 0) throw std::invalid_argument("doe_bounded: bound must be >= 1");
  const std::uint64_t threshold = (0 - bound) % bound;  // 2^64 mod bound
  for (;;) {
    const std::uint64_t r = g();
    if (r >= threshold) return r % bound;
  }
}

std::vector<std::vector<double>> full_factorial_points(const std::vector<double>& lower,
                                                       const std::vector<double>& upper,
                                                       long levels) {
  if (levels < 2) throw std::invalid_argument("full factorial: levels must be >= 2");
  const std::size_t n = lower.size();
  std::vector<std::vector<double>> values(n);
  for (std::size_t j = 0; j < n; ++j) {
    for (long k = 0; k < levels; ++k) {
      values[j].push_back(k == levels - 1
                              ? upper[j]
                              : lower[j] + (upper[j] - lower[j]) * static_cast<double>(k) /
                                               static_cast<double>(levels - 1));
    }
  }
  // Odometer over the level indices, the last variable fastest.
  std::vector<std::vector<double>> points;
  std::vector<long> k(n, 0);
  for (;;) {
    std::vector<double> z(n);
    for (std::size_t j = 0; j < n; ++j) z[j] = values[j][static_cast<std::size_t>(k[j])];
    points.push_back(std::move(z));
    std::size_t j = n;
    while (j > 0 && ++k[j - 1] == levels) k[--j] = 0;
    if (j == 0) return points;
  }
}

std::vector<std::vector<double>> lhs_points(const std::vector<double>& lower,
                                            const std::vector<double>& upper, long samples,
                                            std::uint64_t seed) {
  if (samples < 1) throw std::invalid_argument("latin hypercube: samples must be >= 1");
  const std::size_t n = lower.size(), count = static_cast<std::size_t>(samples);
  std::mt19937_64 g(seed);
  std::vector<std::vector<double>> points(count, std::vector<double>(n));
  std::vector<std::size_t> strata(count);
  for (std::size_t j = 0; j < n; ++j) {
    std::iota(strata.begin(), strata.end(), std::size_t{0});
    for (std::size_t k = count - 1; k >= 1; --k) {
      std::swap(strata[k], strata[static_cast<std::size_t>(doe_bounded(g, k + 1))]);
    }
    for (std::size_t i = 0; i < count; ++i) {
      // u < 1, but stratum + u may round up to stratum + 1 for large N: keep
      // the point inside its stratum.
      const double s = static_cast<double>(strata[i]);
      const double position = std::min(s + doe_unit(g), std::nextafter(s + 1.0, s));
      points[i][j] = lower[j] + (upper[j] - lower[j]) * position / static_cast<double>(count);
    }
  }
  return points;
}

std::vector<std::vector<double>> oat_points(const std::vector<double>& lower,
                                            const std::vector<double>& upper,
                                            const std::vector<double>& baseline, double step) {
  if (!(step > 0.0)) throw std::invalid_argument("one at a time: step must be > 0");
  std::vector<std::vector<double>> points{baseline};
  for (std::size_t i = 0; i < baseline.size(); ++i) {
    for (double sign : {-1.0, 1.0}) {
      std::vector<double> z = baseline;
      z[i] = std::clamp(baseline[i] + sign * step, lower[i], upper[i]);
      points.push_back(std::move(z));
    }
  }
  return points;
}

long doe_size(const DriverProblem& problem, const DriverOptions& options) {
  const std::string& a = options.algorithm;
  const auto n = static_cast<long>(problem.lower.size());
  if (a == "doe_full_factorial") {
    const auto levels = detail::driver_option<long>(options, "levels");
    if (levels < 2) throw std::invalid_argument("doe_full_factorial: levels must be >= 2");
    long size = 1;
    for (long j = 0; j < n; ++j) {
      if (size > LONG_MAX / levels) return LONG_MAX;
      size *= levels;
    }
    return size;
  }
  if (a == "doe_lhs") return detail::driver_option<long>(options, "samples");
  if (a == "doe_oat") return 1 + 2 * n;
  throw std::invalid_argument("run_doe: unknown design of experiments \"" + a + "\"");
}

std::vector<std::vector<double>> doe_points(const DriverProblem& problem,
                                            const DriverOptions& options) {
  const long size = doe_size(problem, options);
  if (size > options.max_evaluations) {
    throw std::invalid_argument(
        options.algorithm + ": the design has " +
        (size == LONG_MAX ? std::string("too many") : std::to_string(size)) +
        " points, more than max_evaluations = " + std::to_string(options.max_evaluations));
  }
  const std::string& a = options.algorithm;
  if (a == "doe_full_factorial") {
    return full_factorial_points(problem.lower, problem.upper,
                                 detail::driver_option<long>(options, "levels"));
  }
  if (a == "doe_lhs") {
    return lhs_points(problem.lower, problem.upper, size, options.seed);
  }
  return oat_points(problem.lower, problem.upper, problem.initial,
                    detail::driver_option<double>(options, "step_over_scale"));
}

DriverResult run_doe(const DriverProblem& problem, const DriverOptions& options) {
  detail::check_driver_problem(problem, options, "run_doe");
  const std::vector<std::vector<double>> points = doe_points(problem, options);
  DriverResult result;
  BestPoint best;
  result.termination = DriverTermination::kCompleted;
  result.message =
      options.algorithm + ": all " + std::to_string(points.size()) + " design points evaluated";
  for (std::size_t begin = 0; begin < points.size(); begin += kDoeBatchSize) {
    if (detail::stop_requested(problem)) {
      result.termination = detail::stop_reason(problem);
      result.message = detail::stop_message(result.termination) + " after " +
                       std::to_string(begin) + " of " + std::to_string(points.size()) +
                       " design points";
      break;
    }
    const std::size_t end = std::min(points.size(), begin + kDoeBatchSize);
    const std::vector<std::vector<double>> batch(points.begin() + static_cast<long>(begin),
                                                 points.begin() + static_cast<long>(end));
    const std::vector<PointValue> values = detail::evaluate_checked(problem, batch);
    result.evaluations += static_cast<long>(batch.size());
    const PointValue* failed = nullptr;
    for (std::size_t i = 0; i < batch.size(); ++i) {
      if (!values[i].ok && !failed) failed = &values[i];
      best.offer(batch[i], values[i]);
    }
    if (failed) {
      result.termination = DriverTermination::kEvaluationFailed;
      result.message = failed->failure;
      break;
    }
  }
  result.best_z = best.z();
  result.best = best.value();
  return result;
}

}  // namespace bladesail::optim
