#include "optim/regression_schema.hpp"

#include "optim/study_schema.hpp"

namespace bladesail::optim {

namespace {

using nlohmann::json;
using namespace schema;

Node tolerance_schema(const std::string& what, const std::string& range) {
  return object("Tolerance of " + what +
                    ": a value passes when it is finite and |now − stored| ≤ rel × " +
                    "|stored| + abs_over_range × " + range + ".",
                {
                    optional("rel",
                             number("Relative part: a fraction of the stored value's magnitude.")
                                 .nonnegative()
                                 .dimensionless(),
                             kDefaultRelTolerance),
                    optional("abs_over_range",
                             number("Absolute part, as a fraction of " + range + ".")
                                 .nonnegative()
                                 .dimensionless(),
                             kDefaultAbsOverRangeTolerance),
                });
}

Node tolerances_schema() {
  return object(
      "How far a re-run may move from the baseline.",
      {
          optional("variables",
                   tolerance_schema("every design variable",
                                    "the variable's bound range (upper − "
                                    "lower in the study)"),
                   json::object()),
          optional("objective", tolerance_schema("the objective", "the baseline's objective_range"),
                   json::object()),
          optional("per_variable",
                   map_of(tolerance_schema("one design variable (replaces `variables` for it)",
                                           "the variable's bound range"),
                          "Tolerances of single design variables, by name (keys rel and "
                          "abs_over_range as in `variables`)."),
                   json::object()),
      });
}

Node baseline_schema() {
  return object(
      "The optimum recorded by `bladesail regress --update` (written by the program): what "
      "later runs must reproduce.",
      {
          required("program_version", string("bladesail version that recorded it.")),
          required("algorithm", choice("The study's driver algorithm when it was recorded.",
                                       driver_algorithms())),
          required("seed",
                   integer("The study's seed when it was recorded.").at_least(0).dimensionless()),
          required("termination",
                   choice("How the recorded study ended (only a converged optimizer or a "
                          "completed design of experiments is recorded).",
                          {"converged", "completed"})),
          required("objective",
                   number("The objective at the recorded best design, in the objective "
                          "metric's unit.")
                       .dimensionless()),
          required("objective_range",
                   number("Scale of the objective's absolute tolerance: |objective at the "
                          "study's initial design − objective at the recorded best design|, "
                          "what the study gained when recorded.")
                       .nonnegative()
                       .dimensionless()),
          required("variables",
                   map_of(number("The design variable's value at the recorded best design, in "
                                 "its targets' unit.")
                              .dimensionless(),
                          "The best design, by design variable name (every variable of the "
                          "study).")),
          required("recorded_utc", string("When it was recorded (ISO 8601, UTC).")),
      });
}

Node make_regression_schema() {
  return object(
      "A regression study: a design study and the optimum it found when recorded, which every "
      "later run must reproduce within tolerances (`bladesail regress`).",
      {
          required("kind", choice("File kind.", {"regression"})),
          required("name", string("Name shown in the regression table.")),
          optional_absent("description", string("Free text: what the regression guards."),
                          "no description"),
          required("study", path("The study file (relative to this file).").refers_to("study")),
          optional("tolerances", tolerances_schema(), json::object()),
          optional_absent("baseline", baseline_schema(),
                          "not recorded yet: `bladesail regress` fails until `bladesail regress "
                          "--update` records it"),
      });
}

}  // namespace

const Node& regression_schema() {
  static const Node kSchema = make_regression_schema();
  return kSchema;
}

}  // namespace bladesail::optim
