// Hand-rolled property testing for the GoogleTest suites: a property is a test
// body run on many generated cases, each from its own seeded generator so that
// a failure names the case and can be replayed alone.
//
//   for_all_cases([](Rng& rng) { ... EXPECT_...; });
//
// BLADESAIL_PROPERTY_CASES (default 100) sets the number of cases and
// BLADESAIL_PROPERTY_SEED (default fixed) the base seed: the default run is
// deterministic, a longer or different run is one environment variable away.
#pragma once

#include <cstdint>
#include <cstdlib>
#include <random>
#include <string>

#include <gtest/gtest.h>

namespace bladesail::testing {

using Rng = std::mt19937_64;

inline std::uint64_t env_or(const char* name, std::uint64_t fallback) {
  const char* v = std::getenv(name);
  return v != nullptr && *v != '\0' ? std::strtoull(v, nullptr, 10) : fallback;
}

inline int property_cases() { return static_cast<int>(env_or("BLADESAIL_PROPERTY_CASES", 100)); }

/// Runs `body(rng)` once per case; stops at the first case with a failure.
template <class Body>
void for_all_cases(Body body, int cases = property_cases()) {
  const std::uint64_t seed = env_or("BLADESAIL_PROPERTY_SEED", 20261217);
  for (int i = 0; i < cases; ++i) {
    Rng rng(seed + static_cast<std::uint64_t>(i));
    SCOPED_TRACE("property case " + std::to_string(i) + "; replay it alone with " +
                 "BLADESAIL_PROPERTY_SEED=" + std::to_string(seed + static_cast<std::uint64_t>(i)) +
                 " BLADESAIL_PROPERTY_CASES=1");
    body(rng);
    if (::testing::Test::HasFailure()) return;
  }
}

inline double uniform(Rng& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}
inline int uniform_int(Rng& rng, int lo, int hi) {
  return std::uniform_int_distribution<int>(lo, hi)(rng);
}
inline bool coin(Rng& rng, double p_true = 0.5) { return uniform(rng, 0.0, 1.0) < p_true; }

}  // namespace bladesail::testing
