#include "analysis/case_schema.hpp"

#include "control/gimbal_control_schema.hpp"
#include "dynamics/solver_schema.hpp"
#include "environment/environment_schema.hpp"
#include "operation/operation_schema.hpp"

namespace bladesail::analysis {

namespace {

using nlohmann::json;
using namespace schema;

Node aero_options_schema() {
  return object(
      "Aerodynamic model.",
      {
          optional("model",
                   choice("Section aerodynamics.", {"quasi_steady", "leishman_beddoes", "none"}),
                   "quasi_steady"),
      });
}

Node output_schema() {
  return object(
      "What is written.",
      {
          optional("history_rate_hz", number("Output rate of history.csv.").positive(), 50.0),
      });
}

Node initial_schema() {
  return variant(
      "type",
      "Initial condition of the blades. Default: static equilibrium at rest for an engagement, "
      "the periodic response at the starting speed for a disengagement or constant speed.",
      {
          {"static", object("Static equilibrium at the starting rotor speed (the blade on its "
                            "droop stop under gravity and the wind at rest).",
                            {})},
          {"periodic",
           object("The periodic response at the starting rotor speed: integrated at constant "
                  "speed until one revolution repeats the previous one.",
                  {optional("max_revolutions",
                            number("Revolutions allowed to settle.").positive().dimensionless(),
                            40.0)})},
          {"given",
           object("Undeformed blade at given hinge angles, at rest (a drop test).",
                  {optional("flap_hinge_deg", number("Flap hinge angle.").in_range(-30, 30), 0.0),
                   optional("lag_hinge_deg", number("Lag hinge angle.").in_range(-30, 30), 0.0)})},
      });
}

Node make_case_schema() {
  return environment::with_environment_checks(object(
      "One transient: a rotor, an operation, the ship environment and solver settings.",
      {
          required("kind", choice("File kind.", {"case"})),
          required("name", string("Name shown in results.")),
          optional_absent("description", string("Free text."), "no description"),
          required("rotor", path("Rotor file.").refers_to("rotor")),
          required("operation", operation::operation_schema()),
          optional("controls", operation::controls_schema(), json::object()),
          optional_absent("gimbal_control", control::gimbal_control_schema(),
                          "no feedback control (the pilot's controls)"),
          optional_absent("anemometer", control::anemometer_schema(),
                          "the wind is read exactly (used only by gimbal_control's feed-forward)"),
          required("wind", environment::wind_schema()),
          required("airwake", environment::airwake_schema()),
          optional("ship", environment::ship_schema(), json::object()),
          optional("turbulence", environment::turbulence_schema(), json{{"model", "none"}}),
          optional("atmosphere", environment::atmosphere_schema(), json::object()),
          optional("aero", aero_options_schema(), json::object()),
          optional(
              "initial_azimuth_deg",
              number("Azimuth of blade 1 at t = 0 (0 = over the tail).").at_least(0.0).below(360.0),
              0.0),
          optional_absent("initial", initial_schema(),
                          "static for an engagement, periodic otherwise"),
          optional("solver", dynamics::solver_schema(), json::object()),
          optional("output", output_schema(), json::object()),
          optional("tip_clearance_pct_R",
                   number("Downward tip deflection at which the blade would reach the airframe "
                          "(18 for the H-46 tunnel strike): the line drawn on the run's tip "
                          "plots. Not a criterion (a SHOL's criteria are its own).")
                       .positive(),
                   18.0),
      }));
}

Node criteria_schema() {
  return object(
      "Safety criteria: a case is safe when every criterion given holds.",
      {
          required("max_down_tip_pct_R",
                   number("Largest allowed downward tip deflection (e.g. 18 for the H-46 "
                          "tunnel strike).")
                       .positive()),
          optional_absent("max_up_tip_pct_R",
                          number("Largest allowed upward tip deflection.").positive(),
                          "upward deflection is not limited"),
          optional_absent("max_droop_stop_impacts",
                          integer("Largest allowed number of droop stop impacts (worst blade).")
                              .at_least(0)
                              .dimensionless(),
                          "droop stop impacts are not limited"),
          optional_absent("max_flap_stop_impacts",
                          integer("Largest allowed number of flap (up) stop impacts (worst "
                                  "blade).")
                              .at_least(0)
                              .dimensionless(),
                          "flap stop impacts are not limited"),
          optional_absent(
              "max_root_flap_moment_N_m",
              number("Largest allowed |root flap bending moment| (worst blade).").positive(),
              "the root flap moment is not limited"),
          optional_absent(
              "max_root_lag_moment_N_m",
              number("Largest allowed |root lag bending moment| (worst blade).").positive(),
              "the root lag moment is not limited"),
          optional_absent("max_hub_tilt_deg",
                          number("Teetering and gimballed rotors: largest allowed gimbal tilt "
                                 "(teeter angle).")
                              .positive(),
                          "the hub tilt is not limited"),
          optional_absent("max_restraint_impacts",
                          integer("Teetering and gimballed rotors: largest allowed number of "
                                  "gimbal restraint (teeter stop) impacts; 0 allows no contact.")
                              .at_least(0)
                              .dimensionless(),
                          "restraint impacts are not limited"),
      });
}

Node make_shol_schema() {
  Node directions = array(number("Direction, clockwise from the bow.").at_least(0.0).below(360.0),
                          "WOD directions to sweep.")
                        .at_least_items(1);
  json default_directions = json::array();
  for (int d = 0; d < 360; d += 15) default_directions.push_back(d);
  Node n = environment::with_environment_checks(object(
      "A ship/helicopter operating limit sweep over wind speed and direction.",
      {
          required("kind", choice("File kind.", {"shol"})),
          required("name", string("Name shown in results.")),
          optional_absent("description", string("Free text."), "no description"),
          required("rotor", path("Rotor file.").refers_to("rotor")),
          required("operation", operation::operation_schema()),
          optional("controls", operation::controls_schema(), json::object()),
          optional_absent("gimbal_control", control::gimbal_control_schema(),
                          "no feedback control (the pilot's controls)"),
          optional_absent("anemometer", control::anemometer_schema(),
                          "the wind is read exactly (used only by gimbal_control's feed-forward)"),
          required("airwake", environment::airwake_schema()),
          optional("ship", environment::ship_schema(), json::object()),
          optional("turbulence", environment::turbulence_schema(), json{{"model", "none"}}),
          optional("atmosphere", environment::atmosphere_schema(), json::object()),
          optional("aero", aero_options_schema(), json::object()),
          optional("directions_deg", directions, default_directions),
          optional("max_speed_kt",
                   number("Largest WOD speed swept (at most 150 kt, the wind range of a case).")
                       .positive()
                       .at_most(150.0),
                   60.0),
          optional("speed_step_kt", number("Grid spacing of the first pass.").positive(), 10.0),
          optional("speed_tolerance_kt", number("Bisection tolerance.").positive(), 1.0),
          required("criteria", criteria_schema()),
          optional("failure_policy",
                   choice("What failed transients (a diverging run, a wind the airwake data "
                          "cannot serve) do to the exit status: \"fail\" exits 1 after "
                          "writing the results, \"report\" exits 0. Either way they count as "
                          "unsafe, are drawn as failures and listed with their reasons.",
                          {"fail", "report"}),
                   "fail"),
          optional_absent("initial_azimuths_deg",
                          array(number("Initial azimuth.").at_least(0.0).below(360.0),
                                "Initial master-blade azimuths (0 = over the tail); every "
                                "speed runs each one and the worst is taken.")
                              .at_least_items(1),
                          "initial_azimuth_count azimuths evenly spaced over one blade spacing "
                          "(360/N deg)"),
          optional("initial_azimuth_count",
                   integer("Number of initial azimuths over one blade spacing when "
                           "initial_azimuths_deg is not given.")
                       .at_least(1)
                       .dimensionless(),
                   3),
          optional_absent("turbulence_seeds",
                          array(integer("Seed.").at_least(0).dimensionless(),
                                "Turbulence seeds; every speed runs each one and the worst is "
                                "taken (ignored without turbulence).")
                              .at_least_items(1),
                          "the turbulence block's seed"),
          optional_absent("initial", initial_schema(),
                          "static for an engagement, periodic otherwise"),
          optional("solver", dynamics::solver_schema(), json::object()),
      }));
  n.check({"either initial_azimuths_deg or initial_azimuth_count",
           [](const json& v, const std::string& ptr, const Report& report) {
             if (v.contains("initial_azimuths_deg") && v.contains("initial_azimuth_count") &&
                 v["initial_azimuth_count"] != 3) {
               report.add(ptr + "/initial_azimuth_count",
                          "give either initial_azimuths_deg or initial_azimuth_count, not both");
             }
           }});
  return n;
}

}  // namespace

const Node& case_schema() {
  static const Node kSchema = make_case_schema();
  return kSchema;
}

const Node& shol_schema() {
  static const Node kSchema = make_shol_schema();
  return kSchema;
}

}  // namespace bladesail::analysis
