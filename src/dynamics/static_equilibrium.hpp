// Static equilibrium F(t, q, 0) = 0 of an EventModel at rest (the blade on its
// droop stop under gravity and the wind), by pseudo-transient continuation:
// Newton steps on (M/τ² + K) with the pseudo time step τ growing geometrically
// up to 1 s, so a hinge that has no stiffness at rest (a free lag hinge at
// Ω = 0) moves under its load until a stop holds it, instead of making the
// tangent singular. On the stiff directions the iteration becomes Newton's
// method on K, and it stops when
// the Newton correction is below the tolerance, or has stagnated at a level
// (below 1e-7 relative) that only rounding explains. A direction nothing
// holds never converges: the result says so.
#pragma once

#include <string>

#include "dynamics/event_driver.hpp"

namespace bladesail::dynamics {

struct StaticResult {
  bool ok = false;
  bool singular = false;  ///< Failed because nothing holds the blade (no stiffness).
  int iterations = 0;
  std::string failure;
};

/// Overwrites s.q with the equilibrium (s.v = 0); s.q on entry is the start.
StaticResult static_equilibrium(EventModel& model, MotionState& s, int max_iterations = 200,
                                double tolerance = 1e-10);

}  // namespace bladesail::dynamics
