// The members of one condition (wind direction, wind speed) of a
// probabilistic SHOL (issue #17): each member is one engagement with its own
// turbulence seed, initial azimuth (uniform over one blade passage: the
// engagement starts at an arbitrary azimuth, and blade k at ψ is blade k+1
// at ψ + 360°/B) and anemometer error of the wind speed and direction
// (bias + scatter × a standard normal draw).
//
// Reproducibility: member m of a condition draws from its own stream, seeded
// by splitmix64 (Steele, Lea & Flood 2014) of the study seed, the
// direction's index, the speed (in thousandths of a knot) and m, so what a
// member draws depends only on those, never on the threads or ranks that run
// it or on their order. The normal draws are Box–Muller on that stream (not
// std::normal_distribution, whose algorithm the C++ standard leaves open).
#pragma once

#include <cstdint>

namespace bladesail::analysis {

/// One step of splitmix64: advances `state` and returns the next output.
std::uint64_t splitmix64(std::uint64_t& state);

struct ConditionKey {
  std::uint64_t study_seed = 1;
  int direction_index = 0;  ///< Position of the direction in the SHOL's list.
  double speed_kt = 0.0;    ///< Rounded to 0.001 kt for the key.
};

/// The seed of member `member` (0-based) of the condition.
std::uint64_t member_seed(const ConditionKey& condition, long member);

/// How members spread about the condition.
struct MemberSpread {
  int blades = 3;  ///< The azimuth is uniform on [0, 360°/blades).
  double speed_bias_kt = 0.0, speed_scatter_kt = 0.0;            ///< Anemometer speed error.
  double direction_bias_deg = 0.0, direction_scatter_deg = 0.0;  ///< Anemometer direction error.
};

struct MemberDraw {
  std::int64_t turbulence_seed = 1;  ///< Non-negative.
  double initial_azimuth_deg = 0.0;
  double speed_error_kt = 0.0, direction_error_deg = 0.0;  ///< Anemometer reading − true.
};

MemberDraw draw_member(const ConditionKey& condition, long member, const MemberSpread& spread);

}  // namespace bladesail::analysis
