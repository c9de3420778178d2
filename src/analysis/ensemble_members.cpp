#include "analysis/ensemble_members.hpp"

#include <cmath>
#include <initializer_list>

namespace bladesail::analysis {

namespace {

/// A double uniform on [0, 1) from the top 53 bits of a draw.
double unit_uniform(std::uint64_t& state) {
  return static_cast<double>(splitmix64(state) >> 11) * 0x1.0p-53;
}

/// A standard normal draw (Box–Muller; 1 − u keeps the logarithm finite).
double standard_normal(std::uint64_t& state) {
  const double u1 = 1.0 - unit_uniform(state), u2 = unit_uniform(state);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * 3.14159265358979323846 * u2);
}

}  // namespace

std::uint64_t splitmix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

std::uint64_t member_seed(const ConditionKey& condition, long member) {
  // Each part is mixed in through a splitmix64 step, so neighbouring
  // conditions and members get unrelated seeds.
  std::uint64_t state = condition.study_seed;
  for (const std::uint64_t part :
       {static_cast<std::uint64_t>(condition.direction_index),
        static_cast<std::uint64_t>(std::llround(condition.speed_kt * 1000.0)),
        static_cast<std::uint64_t>(member)}) {
    state = splitmix64(state) ^ part;
  }
  return splitmix64(state);
}

MemberDraw draw_member(const ConditionKey& condition, long member, const MemberSpread& spread) {
  std::uint64_t state = member_seed(condition, member);
  MemberDraw d;
  d.turbulence_seed = static_cast<std::int64_t>(splitmix64(state) >> 1);
  d.initial_azimuth_deg = 360.0 / spread.blades * unit_uniform(state);
  d.speed_error_kt = spread.speed_bias_kt + spread.speed_scatter_kt * standard_normal(state);
  d.direction_error_deg =
      spread.direction_bias_deg + spread.direction_scatter_deg * standard_normal(state);
  return d;
}

}  // namespace bladesail::analysis
