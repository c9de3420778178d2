#include "operation/operation_schema.hpp"

#include <cmath>

namespace bladesail::operation {

using namespace schema;
using nlohmann::json;

namespace {

/// A schedule of `key` whose values follow `value` (see schedule_schema()).
Node value_schedule(const std::string& key, const std::string& doc, Node value) {
  Node breakpoint_pct = number("Rotor speed breakpoint (%NR).").in_range(0.0, 200.0);
  Node breakpoint_s = number("Time breakpoint.").nonnegative();
  Node n = object(
      doc + " Piecewise linear; end values held outside the breakpoints.",
      {
          optional_absent("rotor_speed_pct",
                          array(breakpoint_pct, "Breakpoints in rotor speed, strictly increasing.")
                              .at_least_items(1),
                          "time_s breakpoints are used"),
          optional_absent(
              "time_s",
              array(breakpoint_s, "Breakpoints in time, strictly increasing.").at_least_items(1),
              "rotor_speed_pct breakpoints are used"),
          required(key, array(value, "Values at the breakpoints.").at_least_items(1)),
      });
  n.check(
      {"exactly one of rotor_speed_pct and time_s, increasing strictly, with as many "
       "values as breakpoints",
       [key](const json& v, const std::string& ptr, const Report& report) {
         const bool r = v.contains("rotor_speed_pct"), t = v.contains("time_s");
         if (r == t) {
           report.add(ptr, "give exactly one of \"rotor_speed_pct\" and \"time_s\"");
           return;
         }
         const std::string bk = r ? "rotor_speed_pct" : "time_s";
         const json& b = v[bk];
         for (std::size_t i = 1; i < b.size(); ++i) {
           if (!(b[i].get<double>() > b[i - 1].get<double>())) {
             report.add(ptr + "/" + bk + "/" + std::to_string(i),
                        "breakpoints must increase strictly");
           }
         }
         if (v[key].size() != b.size()) {
           report.add(ptr + "/" + key, "expected " + std::to_string(b.size()) +
                                           " values (one per breakpoint), got " +
                                           std::to_string(v[key].size()));
         }
       }});
  return n;
}

/// The rotor speed given exactly one way: a table, a formula or the drivetrain.
Check one_rotor_speed_source() {
  return {
      "exactly one of profile, analytic and torque_driven; extra_time_s only with a profile "
      "or analytic form",
      [](const json& v, const std::string& ptr, const Report& report) {
        const int given = static_cast<int>(v.contains("profile")) +
                          static_cast<int>(v.contains("analytic")) +
                          static_cast<int>(v.contains("torque_driven"));
        if (given > 1) {
          report.add(ptr, "give only one of \"profile\", \"analytic\" and \"torque_driven\"");
        } else if (given == 0) {
          report.add(ptr,
                     "missing \"profile\" (a table), \"analytic\" (a formula) or "
                     "\"torque_driven\" (engine and brake torques on the drivetrain)");
        } else if (v.contains("torque_driven") && v.contains("extra_time_s")) {
          report.add(ptr + "/extra_time_s",
                     "a torque-driven operation lasts torque_driven/duration_s; "
                     "\"extra_time_s\" applies to a profile or an analytic form only");
        }
      }};
}

Field profile_field() {
  return optional_absent(
      "profile",
      path("Rotor speed table: CSV with columns time_s (from 0, strictly increasing) and "
           "rotor_speed_pct; interpolated by a monotone cubic (PCHIP).")
          .refers_to("profile"),
      "the analytic form or the drivetrain is used");
}

Field extra_time_field() {
  // No filled-in default: a filled-in 0 would conflict with torque_driven (the
  // check above), so a completed torque-driven case would not complete again.
  return optional_absent(
      "extra_time_s",
      number("Time simulated after the profile has reached its final speed.").nonnegative(),
      "0 (the case ends when the profile does)");
}

Node linear_form() {
  return object("Linear ramp (e.g. the Penn State 100 s run-up of a gimballed rotor).",
                {required("duration_s", number("Time from start to end speed.").positive())});
}

Node engage_analytic() {
  return variant(
      "form", "Analytic run-up from rest to 100 %NR.",
      {
          {"exponential",
           object(
               "Newman's assumed engagement: Ω/Ω₀ = 1 − exp(−t/τ), set to 100 %NR at cut_s.",
               {
                   optional("time_constant_s", number("Time constant τ.").positive(), 7.5),
                   optional("cut_s",
                            number("Time at which the speed is set to 100 %NR.").positive(), 35.0),
               })},
          {"linear", linear_form()},
      });
}

Node disengage_analytic() {
  return variant(
      "form", "Analytic run-down from 100 %NR to rest.",
      {
          {"decay_brake",
           object("Free decay Ω/Ω₀ = 1/(1 + t/T_d) down to the brake speed, then constant "
                  "deceleration to rest (H-46-like defaults).",
                  {
                      optional("decay_time_s",
                               number("T_d: the speed halves after T_d of free decay.").positive(),
                               1.0 / 0.068),
                      optional("brake_pct",
                               number("Rotor speed (%NR) at which the brake is applied.")
                                   .above(0.0)
                                   .below(100.0),
                               55.0),
                      optional("brake_duration_s",
                               number("Time from brake application to rest.").positive(), 14.0),
                  })},
          {"linear", linear_form()},
      });
}

Node torque_schedule(const std::string& key, const std::string& doc) {
  return value_schedule(key, doc, number("Torque at the breakpoint.").nonnegative());
}

/// The drivetrain alternative; `engage` sets the default initial speed and
/// whether an engine torque is required.
Node torque_driven(bool engage) {
  Field engine =
      engage ? required("engine_torque_N_m",
                        torque_schedule("engine_torque_N_m",
                                        "Engine torque at the rotor shaft (all engines, referred "
                                        "through the gearbox), before the governor."))
             : optional_absent("engine_torque_N_m",
                               torque_schedule("engine_torque_N_m",
                                               "Engine torque at the rotor shaft, before the "
                                               "governor."),
                               "no engine torque (engine declutched)");
  Node n = object(
      "Rotor speed from the drivetrain: (I_d + I_blades) dΩ/dt = Q_engine − Q_blades − Q_brake, "
      "with a Coulomb brake that holds the rotor at rest and a governor that holds the governed "
      "speed (docs/theory/environment.md §5.1). The transient is coupled to it by a fixed-point "
      "iteration on Ω(t); the first guess is the unloaded solution (no blade inertia, no blade "
      "torque).",
      {
          required("drivetrain_inertia_kg_m2",
                   number("Polar inertia of engines, transmission, shafts and hub referred to "
                          "the rotor shaft, blades excluded.")
                       .positive()),
          std::move(engine),
          optional_absent("brake_torque_N_m",
                          torque_schedule("brake_torque_N_m",
                                          "Rotor brake torque (Coulomb friction magnitude)."),
                          "no brake"),
          optional("governed_speed_pct",
                   number("Rotor speed the engine governor holds.").above(0.0).at_most(200.0),
                   100.0),
          optional(
              "initial_speed_pct",
              number("Rotor speed at t = 0 (at most the governed speed).").in_range(0.0, 200.0),
              engage ? 0.0 : 100.0),
          required("duration_s", number("Length of the case.").positive()),
          optional("time_step_s", number("Fixed step of the drivetrain integration.").positive(),
                   0.01),
          optional("tolerance_pct",
                   number("Fixed point converged when the rotor speed changes by at most this "
                          "(max over time, %NR) between two iterations.")
                       .positive(),
                   0.05),
          optional(
              "max_iterations",
              integer("Maximum blade transients of the fixed-point iteration (smooth couplings "
                      "converge in about 10; blades hammering their lag stops take more).")
                  .in_range(1, 100),
              20),
      });
  n.check({"initial speed at most the governed speed; time step at most the duration",
           [engage](const json& v, const std::string& ptr, const Report& report) {
             const double gov = v.value("governed_speed_pct", 100.0);
             const double init = v.value("initial_speed_pct", engage ? 0.0 : 100.0);
             if (init > gov) {
               report.add(ptr + "/initial_speed_pct", "initial speed " + std::to_string(init) +
                                                          " %NR exceeds the governed speed " +
                                                          std::to_string(gov) + " %NR");
             }
             if (v.contains("time_step_s") &&
                 v["time_step_s"].get<double>() > v["duration_s"].get<double>()) {
               report.add(ptr + "/time_step_s", "time step longer than duration_s");
             }
           }});
  return n;
}

Node profile_alternative(const std::string& doc, Node analytic, bool engage) {
  Node n = object(
      doc, {profile_field(),
            optional_absent("analytic", std::move(analytic), "the table or the drivetrain is used"),
            optional_absent("torque_driven", torque_driven(engage),
                            "the table or the analytic form is used"),
            extra_time_field()});
  n.check(one_rotor_speed_source());
  return n;
}

}  // namespace

Node operation_schema() {
  return variant(
      "type", "How the rotor speed varies during the case.",
      {
          {"engage",
           profile_alternative("Run-up from rest (0 → 100 %NR).", engage_analytic(), true)},
          {"disengage",
           profile_alternative("Run-down to rest (100 → 0 %NR).", disengage_analytic(), false)},
          {"constant",
           object(
               "Constant rotor speed (periodic response).",
               {
                   required("rotor_speed_pct", number("Rotor speed in %NR.").in_range(0.0, 200.0)),
                   optional("revolutions",
                            number("Revolutions to integrate.").positive().dimensionless(), 20.0),
               })},
      });
}

const std::vector<std::pair<std::string, std::string>>& schedulable_quantities() {
  static const std::vector<std::pair<std::string, std::string>> kQuantities{
      {"collective_deg", "Collective pitch θ0 (replaces controls.collective_deg)."},
      {"cyclic_cos_deg", "Lateral cyclic θ1c (replaces controls.cyclic_cos_deg)."},
      {"cyclic_sin_deg", "Longitudinal cyclic θ1s (replaces controls.cyclic_sin_deg)."},
      {"spoiler_fraction", "Spoiler deployment, 0 (stowed) to 1 (fully deployed)."},
      {"flap_damper_fraction",
       "Multiplier of the rotor's flap damper coefficient, 0 (off) to 1 (full)."},
      {"stop_retraction_fraction",
       "Droop/flap stop retraction, 0 (engaged) to 1 (retracted); replaces the rotor's "
       "retraction speeds; the stops count as retracted at 0.5 and above."},
  };
  return kQuantities;
}

Node schedule_schema(const std::string& key, const std::string& doc, bool dimensionless) {
  Node value = number("Value at the breakpoint.");
  if (dimensionless) value.in_range(0.0, 1.0).dimensionless();
  return value_schedule(key, doc, std::move(value));
}

Node controls_schema() {
  std::vector<Field> schedules;
  for (const auto& [key, doc] : schedulable_quantities()) {
    const bool dimless = key.size() > 9 && key.substr(key.size() - 9) == "_fraction";
    schedules.push_back(optional_absent(key, schedule_schema(key, doc, dimless),
                                        "not scheduled (constant or the rotor's own setting)"));
  }
  Node n = object(
      "Blade pitch controls (at the pitch bearing; twist adds on top) and schedules.",
      {
          // No default filled in: a filled-in 0 would then conflict with a
          // schedule of the same quantity (the check below), so a completed
          // document would no longer complete again.
          optional_absent("collective_deg", number("Collective pitch.").in_range(-30, 30),
                          "0, or schedules/collective_deg when scheduled"),
          optional_absent(
              "cyclic_cos_deg",
              number("Lateral cyclic θ1c (pitch = θ0 + θ1c cos ψ + θ1s sin ψ).").in_range(-30, 30),
              "0, or schedules/cyclic_cos_deg when scheduled"),
          optional_absent("cyclic_sin_deg", number("Longitudinal cyclic θ1s.").in_range(-30, 30),
                          "0, or schedules/cyclic_sin_deg when scheduled"),
          optional_absent(
              "schedules",
              object("Control quantities varying with rotor speed or time.", std::move(schedules)),
              "every control is constant"),
      });
  n.check({"a quantity is either constant or scheduled, not both",
           [](const json& v, const std::string& ptr, const Report& report) {
             if (!v.contains("schedules")) return;
             for (const char* k : {"collective_deg", "cyclic_cos_deg", "cyclic_sin_deg"}) {
               if (v.contains(k) && v["schedules"].contains(k)) {
                 report.add(ptr + "/" + k, std::string("\"") + k +
                                               "\" is also scheduled in schedules/" + k +
                                               "; give one of them");
               }
             }
           }});
  n.check({"stop retraction is scheduled against rotor speed",
           [](const json& v, const std::string& ptr, const Report& report) {
             if (!v.contains("schedules")) return;
             const json& s = v["schedules"];
             if (s.contains("stop_retraction_fraction") &&
                 s["stop_retraction_fraction"].contains("time_s")) {
               report.add(ptr + "/schedules/stop_retraction_fraction/time_s",
                          "stop retraction can only be scheduled against rotor_speed_pct (the "
                          "stops' engagement is updated from the rotor speed)");
             }
           }});
  return n;
}

}  // namespace bladesail::operation
