// Schedules, the piecewise cubic, the operation loader and its errors.
#include <filesystem>
#include <fstream>
#include <numbers>

#include <gtest/gtest.h>

#include "core/schema.hpp"
#include "operation/drivetrain.hpp"
#include "operation/operation_loader.hpp"
#include "operation/operation_schema.hpp"
#include "operation/piecewise_cubic.hpp"
#include "operation/schedule.hpp"

namespace bladesail::operation {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;
const std::string kProfile = std::string(BLADESAIL_SOURCE_DIR) + "/data/profiles/h46_engage.csv";

TEST(PiecewiseCubic, LinearDataStayLinear) {
  const PiecewiseCubic c = PiecewiseCubic::pchip({0.0, 1.0, 3.0, 4.0}, {1.0, 3.0, 7.0, 9.0});
  for (double x = 0.0; x <= 4.0; x += 0.1) {
    EXPECT_NEAR(c.value(x), 1.0 + 2.0 * x, 1e-14);
    EXPECT_NEAR(c.derivative(x), 2.0, 1e-13);
    EXPECT_NEAR(c.integral(x), x + x * x, 1e-13);
  }
  EXPECT_EQ(c.value(-1.0), 1.0);  // held outside
  EXPECT_EQ(c.value(5.0), 9.0);
  EXPECT_NEAR(c.integral(5.0), 20.0 + 9.0, 1e-13);
}

TEST(Schedule, PiecewiseLinearAgainstSpeedOrTime) {
  const Schedule s(Schedule::Against::kRotorSpeedPct, {0.0, 20.0, 60.0}, {2.0, 6.0, 2.0});
  EXPECT_DOUBLE_EQ(s.value(99.0, 10.0), 4.0);
  EXPECT_DOUBLE_EQ(s.value(0.0, 40.0), 4.0);
  EXPECT_DOUBLE_EQ(s.value(0.0, 90.0), 2.0);  // held beyond the last breakpoint
  const Schedule t(Schedule::Against::kTime, {5.0, 7.0}, {0.0, 1.0});
  EXPECT_DOUBLE_EQ(t.value(6.5, 0.0), 0.75);
  EXPECT_DOUBLE_EQ(t.value(1.0, 50.0), 0.0);
  EXPECT_DOUBLE_EQ(Schedule(3.0).value(1e6, 1e6), 3.0);
  EXPECT_DOUBLE_EQ(s.scaled(0.5).value(0.0, 20.0), 3.0);
}

fs::path write(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / ("bladesail_op_" + name);
  std::ofstream(p) << text;
  return p;
}

TEST(OperationLoader, BuildsProfilesControlsAndSchedules) {
  const json doc = {
      {"operation",
       {{"type", "engage"},
        {"analytic", {{"form", "exponential"}, {"time_constant_s", 7.5}, {"cut_s", 35.0}}},
        {"extra_time_s", 2.0}}},
      {"controls",
       {{"collective_deg", 0.0},
        {"cyclic_cos_deg", 1.0},
        {"cyclic_sin_deg", 0.0},
        {"schedules",
         {{"collective_deg", {{"rotor_speed_pct", {0, 50}}, {"collective_deg", {2, 8}}}},
          {"stop_retraction_fraction",
           {{"time_s", {0, 10, 11}}, {"stop_retraction_fraction", {0, 0, 1}}}}}}}},
      {"initial_azimuth_deg", 90.0}};
  const Operation op = operation_from_case(doc, ".", 27.0);
  EXPECT_EQ(op.type, OperationType::kEngage);
  EXPECT_DOUBLE_EQ(op.duration_s, 37.0);
  EXPECT_DOUBLE_EQ(op.rotor_speed(0.0, 27.0).azimuth_rad, std::numbers::pi / 2);
  const double t50 = 7.5 * std::log(2.0);  // 50 %NR
  const ControlSettings c = op.controls_at(t50);
  EXPECT_NEAR(c.collective_rad, 8.0 * std::numbers::pi / 180.0, 1e-12);
  EXPECT_NEAR(c.cyclic_cos_rad, std::numbers::pi / 180.0, 1e-15);
  EXPECT_EQ(c.spoiler_fraction, 0.0);
  EXPECT_EQ(c.flap_damper_fraction, 1.0);
  ASSERT_TRUE(c.stops_retracted.has_value());
  EXPECT_FALSE(*c.stops_retracted);
  EXPECT_TRUE(*op.controls_at(10.6).stops_retracted);

  const json dis = {
      {"operation", {{"type", "disengage"}, {"profile", "../../data/profiles/h46_disengage.csv"}}}};
  const Operation d =
      operation_from_case(dis, fs::path(BLADESAIL_SOURCE_DIR) / "studies/examples", 27.0);
  EXPECT_NEAR(d.duration_s, 26.0321, 1e-9);
  EXPECT_DOUBLE_EQ(d.profile.fraction(0.0), 1.0);

  const json con = {
      {"operation", {{"type", "constant"}, {"rotor_speed_pct", 20.0}, {"revolutions", 5.0}}}};
  const Operation k = operation_from_case(con, ".", 27.0);
  EXPECT_NEAR(k.rotor_speed(k.duration_s, 27.0).azimuth_rad, 5.0 * 2.0 * std::numbers::pi, 1e-12);
}

TEST(OperationLoader, ReadsWhatTheSchemasComplete) {
  const schema::Context ctx = schema::context_for_file(fs::path(BLADESAIL_SOURCE_DIR) / "x.json");
  json doc;
  doc["operation"] = schema::complete(
      {{"type", "disengage"}, {"analytic", {{"form", "decay_brake"}}}}, operation_schema(), ctx);
  doc["controls"] = schema::complete({{"collective_deg", 2}}, controls_schema(), ctx);
  const Operation op = operation_from_case(doc, ".", 27.65);
  const auto& p = std::get<DecayBrakeProfile>(op.profile.form());
  EXPECT_DOUBLE_EQ(p.decay_time_s, 1.0 / 0.068);
  EXPECT_DOUBLE_EQ(p.brake_fraction, 0.55);
  EXPECT_DOUBLE_EQ(p.brake_duration_s, 14.0);
  EXPECT_NEAR(op.duration_s, 26.0321, 1e-4);
  EXPECT_NEAR(op.controls_at(3.0).collective_rad, 2.0 * std::numbers::pi / 180.0, 1e-15);
}

TEST(OperationLoader, BadProfileFilesNameFileAndLine) {
  auto first = [](const fs::path& p) {
    std::vector<InputIssue> issues;
    check_profile_file(p, issues);
    return issues.empty() ? std::string("no issue") : issues.front().str();
  };
  const fs::path a = write("a.csv", "# c\ntime_s,rotor_speed_pct\n0,0\n2,10\n2,20\n");
  EXPECT_EQ(first(a), a.string() + ": line 5: time_s must increase strictly");
  const fs::path b = write("b.csv", "time_s,rotor_speed_pct\n1,0\n2,10\n");
  EXPECT_EQ(first(b), b.string() + ": line 2: time_s must start at 0, got 1.000000");
  const fs::path c = write("c.csv", "time_s,rotor_speed_pct\n0,0\n1,250\n");
  EXPECT_NE(first(c).find("line 3: rotor_speed_pct must lie in [0, 200]"), std::string::npos);
  const fs::path d = write("d.csv", "time_s,speed\n0,0\n1,25\n");
  EXPECT_NE(first(d).find("missing column \"rotor_speed_pct\""), std::string::npos);
  const fs::path e = write("e.csv", "time_s,rotor_speed_pct\n0,0\n1,x\n");
  EXPECT_NE(first(e).find("line 3"), std::string::npos);
  EXPECT_THROW((void)read_profile_csv(a), InputError);
}

std::vector<InputIssue> check(const schema::Node& node, const json& v) {
  std::vector<InputIssue> issues;
  schema::validate(v, node, schema::Context{}, issues, "/x");
  return issues;
}

TEST(OperationSchema, RejectsInconsistentInput) {
  const schema::Node op = operation_schema();
  EXPECT_TRUE(check(op, {{"type", "engage"}, {"profile", kProfile}}).empty());
  auto both = check(op, {{"type", "engage"},
                         {"profile", kProfile},
                         {"analytic", {{"form", "linear"}, {"duration_s", 10}}}});
  ASSERT_EQ(both.size(), 1u);
  EXPECT_EQ(both[0].pointer, "/x");
  EXPECT_FALSE(check(op, {{"type", "engage"}}).empty());
  EXPECT_FALSE(check(op, {{"type", "engage"}, {"analytic", {{"form", "decay_brake"}}}}).empty());
  const schema::Node controls = controls_schema();
  auto sched = check(
      controls,
      {{"schedules",
        {{"collective_deg", {{"rotor_speed_pct", {0, 50, 40}}, {"collective_deg", {1, 2}}}}}}});
  ASSERT_EQ(sched.size(), 2u);
  EXPECT_EQ(sched[0].pointer, "/x/schedules/collective_deg/rotor_speed_pct/2");
  EXPECT_EQ(sched[1].pointer, "/x/schedules/collective_deg/collective_deg");
  auto twice = check(
      controls, {{"collective_deg", 2},
                 {"schedules", {{"collective_deg", {{"time_s", {0}}, {"collective_deg", {1}}}}}}});
  ASSERT_EQ(twice.size(), 1u);
  EXPECT_EQ(twice[0].pointer, "/x/collective_deg");
  auto frac = check(
      controls,
      {{"schedules", {{"spoiler_fraction", {{"time_s", {0}}, {"spoiler_fraction", {1.5}}}}}}});
  ASSERT_EQ(frac.size(), 1u);
  EXPECT_EQ(frac[0].pointer, "/x/schedules/spoiler_fraction/spoiler_fraction/0");
}

json torque_driven(json extra = json::object()) {
  json td = {{"drivetrain_inertia_kg_m2", 1500.0},
             {"engine_torque_N_m", {{"time_s", {0, 5}}, {"engine_torque_N_m", {0, 8000}}}},
             {"brake_torque_N_m", {{"time_s", {0, 3, 4}}, {"brake_torque_N_m", {2e4, 2e4, 0}}}},
             {"duration_s", 40.0}};
  for (const auto& [k, v] : extra.items()) td[k] = v;
  return td;
}

std::vector<std::string> pointers(const std::vector<InputIssue>& issues) {
  std::vector<std::string> p;
  for (const auto& i : issues) p.push_back(i.pointer);
  return p;
}

TEST(OperationSchema, TorqueDrivenAlternativeAndItsErrors) {
  const schema::Node op = operation_schema();
  using V = std::vector<std::string>;
  EXPECT_TRUE(check(op, {{"type", "engage"}, {"torque_driven", torque_driven()}}).empty());
  // A disengagement needs no engine torque.
  json dis = torque_driven();
  dis.erase("engine_torque_N_m");
  EXPECT_TRUE(check(op, {{"type", "disengage"}, {"torque_driven", dis}}).empty());
  // Engagement without an engine torque (a missing key is reported at its object).
  const auto no_engine = check(op, {{"type", "engage"}, {"torque_driven", dis}});
  ASSERT_EQ(pointers(no_engine), V{"/x/torque_driven"});
  EXPECT_NE(no_engine[0].message.find("missing required key \"engine_torque_N_m\""),
            std::string::npos);
  // Both a profile and the drivetrain: one issue at the operation, naming all three.
  const auto both =
      check(op, {{"type", "engage"}, {"profile", kProfile}, {"torque_driven", torque_driven()}});
  ASSERT_EQ(pointers(both), V{"/x"});
  EXPECT_NE(both[0].message.find("\"torque_driven\""), std::string::npos) << both[0].message;
  EXPECT_NE(check(op, {{"type", "engage"}})[0].message.find("torque_driven"), std::string::npos);
  // Negative inertia, missing duration, negative torque, inconsistent speeds, extra time.
  EXPECT_EQ(
      pointers(check(op, {{"type", "engage"},
                          {"torque_driven", torque_driven({{"drivetrain_inertia_kg_m2", -5.0}})}})),
      V{"/x/torque_driven/drivetrain_inertia_kg_m2"});
  json no_duration = torque_driven();
  no_duration.erase("duration_s");
  const auto missing = check(op, {{"type", "engage"}, {"torque_driven", no_duration}});
  ASSERT_EQ(pointers(missing), V{"/x/torque_driven"});
  EXPECT_NE(missing[0].message.find("missing required key \"duration_s\""), std::string::npos);
  json negative = torque_driven();
  negative["engine_torque_N_m"]["engine_torque_N_m"] = {0, -10};
  EXPECT_EQ(pointers(check(op, {{"type", "engage"}, {"torque_driven", negative}})),
            V{"/x/torque_driven/engine_torque_N_m/engine_torque_N_m/1"});
  EXPECT_EQ(pointers(check(op, {{"type", "disengage"},
                                {"torque_driven", torque_driven({{"governed_speed_pct", 95.0}})}})),
            V{"/x/torque_driven/initial_speed_pct"});  // default initial speed 100 %NR
  EXPECT_EQ(pointers(check(op, {{"type", "engage"},
                                {"torque_driven", torque_driven({{"time_step_s", 50.0}})}})),
            V{"/x/torque_driven/time_step_s"});
  EXPECT_EQ(
      pointers(check(
          op, {{"type", "engage"}, {"torque_driven", torque_driven()}, {"extra_time_s", 2.0}})),
      V{"/x/extra_time_s"});
}

TEST(OperationLoader, TorqueDrivenOperationStartsFromTheUnloadedSolution) {
  const schema::Context ctx = schema::context_for_file(fs::path(BLADESAIL_SOURCE_DIR) / "x.json");
  json doc;
  doc["operation"] = schema::complete({{"type", "engage"}, {"torque_driven", torque_driven()}},
                                      operation_schema(), ctx);
  const Operation op = operation_from_case(doc, ".", 27.65, "case.json");
  ASSERT_TRUE(op.drivetrain.has_value());
  EXPECT_EQ(op.type, OperationType::kEngage);
  EXPECT_EQ(op.duration_s, 40.0);
  EXPECT_EQ(op.drivetrain->inertia_kg_m2, 1500.0);
  EXPECT_EQ(op.drivetrain->governed_fraction, 1.0);
  EXPECT_EQ(op.drivetrain->initial_fraction, 0.0);
  EXPECT_EQ(op.drivetrain->time_step_s, 0.01);
  EXPECT_EQ(op.drivetrain->tolerance_pct, 0.05);
  EXPECT_EQ(op.drivetrain->max_iterations, 20);  // The schema default.
  EXPECT_EQ(op.drivetrain->brake_torque_N_m.value(3.5, 0.0), 1e4);
  // Unloaded: held by the brake until Q_e = 1600 t equals Q_b = 2e4 (4 − t)
  // (t_b = 80000/21600 = 3.7037 s), then I_d Ω̇ = Q_e − Q_b with no blades.
  EXPECT_EQ(op.profile.fraction(3.7), 0.0);
  EXPECT_GT(op.profile.fraction(3.72), 0.0);
  EXPECT_EQ(op.profile.end_s(), 40.0);
  EXPECT_EQ(op.profile.fraction(40.0), 1.0);
  // Disengagement defaults: from 100 %NR.
  json dis = torque_driven();
  dis.erase("engine_torque_N_m");
  doc["operation"] =
      schema::complete({{"type", "disengage"}, {"torque_driven", dis}}, operation_schema(), ctx);
  const Operation d = operation_from_case(doc, ".", 27.65);
  EXPECT_EQ(d.drivetrain->initial_fraction, 1.0);
  EXPECT_EQ(d.drivetrain->engine_torque_N_m.value(1.0, 50.0), 0.0);
  EXPECT_EQ(d.profile.fraction(0.0), 1.0);
  // I_d Ω₀ / Q_b = 1500·27.65/2e4 = 2.07 s < 3 s: at rest before the brake is released.
  EXPECT_EQ(d.profile.fraction(2.1), 0.0);
  EXPECT_EQ(d.profile.fraction(40.0), 0.0);
}

TEST(OperationLoader, TorqueDrivenExampleIsWhatItsDescriptionSays) {
  // studies/examples/h46_engage_torque.json: brake-on start, breakaway near
  // 2.8 s; the unloaded first guess reaches 100 %NR at 8.7 s; with the H-46
  // blades (3 × ∫ m r² dr = 4473 kg·m² from data/rotors/h46.json) and a
  // profile-drag torque kΩ² (k = N ρ c C_d0 (R⁴ − r₀⁴)/8 = 7.7 N·m·s², C_d0 = 0.01)
  // it reaches 100 %NR in 20–30 s, as the measured H-46 engagement does (26 s).
  const fs::path file = fs::path(BLADESAIL_SOURCE_DIR) / "studies/examples/h46_engage_torque.json";
  std::ifstream in(file);
  const json example = json::parse(in);
  json doc;
  doc["operation"] =
      schema::complete(example["operation"], operation_schema(), schema::context_for_file(file));
  const Operation op = operation_from_case(doc, file.parent_path(), 27.65, file.string());
  ASSERT_TRUE(op.drivetrain.has_value());
  auto reaches_full_speed = [](const DrivetrainSolution& s) {
    for (const auto& e : s.events) {
      if (e.kind == DrivetrainEvent::Kind::kGovernorCapture) return e.time_s;
    }
    return -1.0;
  };
  const DrivetrainSolution unloaded = integrate_drivetrain(
      *op.drivetrain, 27.65, 0.0, [](double, double) { return 0.0; }, op.duration_s);
  EXPECT_NEAR(unloaded.events.front().time_s, 2.8, 0.1);  // breakaway
  EXPECT_NEAR(reaches_full_speed(unloaded), 8.7, 0.1);
  EXPECT_NEAR(op.profile.fraction(8.0), unloaded.profile().fraction(8.0), 1e-15);
  const DrivetrainSolution loaded = integrate_drivetrain(
      *op.drivetrain, 27.65, 4473.0, [](double, double w) { return 7.7 * w * w; }, op.duration_s);
  EXPECT_GT(reaches_full_speed(loaded), 20.0);
  EXPECT_LT(reaches_full_speed(loaded), 30.0);
}

// Found by fuzz_json_case (docs/validation/fuzzing.md): completion filled in
// collective_deg = 0 beside its schedule, so the completed controls no longer
// passed their own "constant or scheduled, not both" check and
// complete(complete(x)) threw. A scheduled quantity gets no default now.
TEST(ControlsSchema, CompletedScheduledControlsCompleteAgain) {
  const schema::Node& controls = controls_schema();
  const schema::Context ctx;
  const json x = {
      {"schedules",
       {{"collective_deg", {{"rotor_speed_pct", {0, 30, 60}}, {"collective_deg", {0, 0, 2}}}}}}};
  const json once = schema::complete(x, controls, ctx);
  EXPECT_EQ(schema::complete(once, controls, ctx), once);
  EXPECT_FALSE(once.contains("collective_deg"));
  // Absent constants are 0 for the loader.
  const Controls c = controls_from_json(schema::complete(json::object(), controls, ctx));
  EXPECT_EQ(c.at(0.0, 100.0).collective_rad, 0.0);
  EXPECT_EQ(c.at(0.0, 100.0).cyclic_cos_rad, 0.0);
  EXPECT_EQ(c.at(0.0, 100.0).cyclic_sin_rad, 0.0);
}

}  // namespace
}  // namespace bladesail::operation
