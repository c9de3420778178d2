// The ILLUSTRATIVE resupply-ship (AOR / replenishment-type) airwake bundled
// as data/airwakes/resupply_illustrative.csv: a documented analytic model of
// the flow features over the small flight deck of a ship with a tall, wide
// hangar block — NOT measured, NOT CFD. It exists so that gridded-airwake
// cases, SHOL sweeps and design studies have a harsher reproducible flow
// field than the illustrative frigate; do not use it to clear operations.
//
// Geometry (ship frame S: origin on the deck centreline at the hangar face,
// x forward, y port, z up, metres): flight deck x ∈ [−22, 0], half-width 10;
// hangar/superstructure forward of x = 0, half-width 9, height 11 above the
// deck (the frigate's: 6 m over a 24 m deck).
// Features (docs/theory/environment.md §2.2 gives the formulas):
//  * a deep velocity deficit in the hangar wake, traced downstream along the
//    wind from the hangar face, recovering over ~2.5 hangar heights;
//  * a strong downwash behind the hangar roof where the shear layer descends
//    onto the short deck, fading towards the deck surface;
//  * at oblique winds, a strong upwash at the windward deck edge (the flow
//    climbing the ship side) and downwash over the leeward part;
//  * turbulence intensities: 12 % background (10–15 % for large ships) plus
//    peaks in the hangar and deck-edge shear layers.
// Grids: two landing spots (1: x = −11, y = 0, the deck centre; 2: x = −8,
// y = 0, forward, closer to the hangar), 11 × 11 nodes at 2 m spacing centred
// on the spot, heights 2, 4, 6 and 8 m above the deck; WOD directions
// 0..345° every 15° (the frigate: every 30°), so that winds 15–30° off the
// bow, where the windward-edge upwash grows fastest, are resolved.
#pragma once

#include <Eigen/Core>

#include "environment/airwake_grid.hpp"

namespace bladesail::environment {

/// u, v, w over V (ship axes) and the three intensities at a ship-frame point
/// for a wind from `direction_deg`, unrounded.
NodeValues illustrative_resupply_flow(const Eigen::Vector3d& p_ship_m, double direction_deg);

/// Landing spot `spot` (1 or 2): (x, y) in the ship frame, m.
Eigen::Vector2d illustrative_resupply_spot(int spot);

/// The full bundled data set (values rounded to 4 decimals as in the file).
AirwakeDataSet illustrative_resupply_airwake();

}  // namespace bladesail::environment
