#include "dynamics/solver_schema.hpp"

namespace bladesail::dynamics {

using namespace schema;

Node solver_schema() {
  return object(
      "Time integration settings.",
      {
          optional("space", choice("Integration space.", {"modal", "modal_swapping", "full"}),
                   "modal"),
          optional("scheme", choice("Time integration scheme.", {"rk4", "newmark", "bossak"}),
                   "newmark"),
          optional("azimuth_step_deg",
                   number("Time step as an azimuth increment at the current rotor speed.")
                       .above(0.0)
                       .at_most(30.0),
                   5.0),
          optional("max_time_step_s",
                   number("Largest time step (governs at low rotor speed).").positive(), 0.005),
          optional("step_error_tolerance",
                   number("Newmark and Bossak: largest local error per step in the tip "
                          "deflection over R and the hinge angles (rad); steps grow and shrink "
                          "to hold it, below the azimuth step and max_time_step_s. 0 turns the "
                          "error control off (fixed steps).")
                       .at_least(0.0)
                       .at_most(0.01)
                       .dimensionless(),
                   0.0),
          optional("modes",
                   integer("Natural modes retained in modal space (the hinged set also carries "
                           "the static correction of each hinge moment).")
                       .in_range(1, 60),
                   8),
          optional("aero_stations",
                   integer("Modal spaces: aerodynamic quadrature points over the span "
                           "(two-point Gauss on equal panels whose edges include the spoiler "
                           "band's ends; odd counts round up); the full FE space uses its "
                           "elements' Gauss points.")
                       .in_range(4, 200),
                   10),
          optional("modal_reference_speed_pct",
                   number("Rotor speed at which the mode sets are computed (modal spaces).")
                       .in_range(0.0, 150.0),
                   100.0),
          optional("bossak_alpha",
                   number("Bossak parameter α_B.").in_range(-1.0 / 3.0, 0.0).dimensionless(), -0.1),
      });
}

}  // namespace bladesail::dynamics
