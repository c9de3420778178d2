// Designs of experiments in scaled variables z (optim/driver.hpp): the pure
// functions that generate the design points of doe_full_factorial, doe_lhs
// and doe_oat, shared by run_doe, the tests and the study outputs.
//
// Conventions (docs/theory/study.md, "Drivers"):
//  * Points are in z, inside the box [lower, upper] of the problem; the
//    order of the points is part of the design (a resumed study replays it).
//  * Full factorial: `levels` values per variable, lower + (upper − lower) k /
//    (levels − 1), k = 0 … levels − 1 (both bounds exact); levels^n points,
//    the last variable fastest (like nested loops, variable 0 outermost).
//  * Latin hypercube of N = `samples` points: each variable's range is cut
//    into N equal strata and every stratum holds exactly one point. Random
//    numbers come from std::mt19937_64 seeded with the study seed (its output
//    sequence is fixed by the C++ standard) through the portable draws below,
//    in this order: for variable j = 0 … n−1, a Fisher–Yates shuffle of the
//    strata (k = N−1 down to 1: swap π[k] with π[bounded(k + 1)]), then one
//    unit() per sample i = 0 … N−1; z_ij = lower_j + (upper_j − lower_j)
//    (π_j[i] + u_ij) / N. The same seed gives the same design on every
//    platform and compiler.
//  * One at a time: the baseline (problem.initial), then for each variable
//    i in order the baseline with z_i − s and with z_i + s, each clipped to
//    the box, s = step_over_scale (in z a variable's scale is 1); always
//    1 + 2n points, even when clipping repeats the baseline.
//  * A design larger than max_evaluations is refused (std::invalid_argument).
#pragma once

#include <cstddef>
#include <cstdint>
#include <random>
#include <vector>

#include "optim/driver.hpp"

namespace bladesail::optim {

/// Largest batch run_doe passes to evaluate (should_stop is checked between).
inline constexpr std::size_t kDoeBatchSize = 256;

/// A double uniform in [0, 1) from the top 53 bits of one draw:
/// (g() >> 11) × 2⁻⁵³ (portable, unlike std::uniform_real_distribution).
double doe_unit(std::mt19937_64& g);

/// An integer uniform in [0, bound) without modulo bias: draws r = g() until
/// r ≥ 2⁶⁴ mod bound, returns r mod bound. bound ≥ 1.
std::uint64_t doe_bounded(std::mt19937_64& g, std::uint64_t bound);

/// Full factorial design over the box (conventions above); levels ≥ 2.
std::vector<std::vector<double>> full_factorial_points(const std::vector<double>& lower,
                                                       const std::vector<double>& upper,
                                                       long levels);

/// Latin hypercube sample of `samples` ≥ 1 points seeded with `seed`.
std::vector<std::vector<double>> lhs_points(const std::vector<double>& lower,
                                            const std::vector<double>& upper, long samples,
                                            std::uint64_t seed);

/// One-at-a-time design around `baseline` with step `step` (> 0) in z.
std::vector<std::vector<double>> oat_points(const std::vector<double>& lower,
                                            const std::vector<double>& upper,
                                            const std::vector<double>& baseline, double step);

/// The number of points of the design options.algorithm describes, saturated
/// at LONG_MAX (a full factorial grows fast). Throws std::invalid_argument for
/// an algorithm that is not a design of experiments or a missing option.
long doe_size(const DriverProblem& problem, const DriverOptions& options);

/// The design points of options.algorithm (doe_full_factorial, doe_lhs,
/// doe_oat) with its options (levels, samples, step_over_scale) and seed.
/// Throws std::invalid_argument when the design has more points than
/// options.max_evaluations.
std::vector<std::vector<double>> doe_points(const DriverProblem& problem,
                                            const DriverOptions& options);

}  // namespace bladesail::optim
