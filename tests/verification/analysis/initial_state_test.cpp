// The start of a transient (analysis/initial_state.hpp): the same start for
// the same physics whatever the profile type, static starts that converge
// over a grid of winds, airwakes and rotors, consistent root loads at t = 0
// in every space, periodic starts at low rotor speed, and the refusals and
// failure reports of the solver.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

#include <gtest/gtest.h>

#include "aero/quasi_steady.hpp"
#include "analysis/case_schema.hpp"
#include "analysis/initial_state.hpp"
#include "core/json_file.hpp"
#include "core/schema.hpp"
#include "dynamics/modal_basis.hpp"
#include "structure/blade_model.hpp"
#include "transient_fixtures.hpp"

namespace bladesail {
namespace {

using nlohmann::json;

const std::filesystem::path kExamples = testing::kRoot / "studies/examples";

/// A case from a whole (uncompleted) document placed in the examples folder.
analysis::LoadedCase loaded_from(const json& raw) {
  const json doc = schema::complete(raw, analysis::case_schema(),
                                    schema::context_for_file(kExamples / "generated.json"));
  analysis::LoadedCase lc;
  lc.rotor = rotor::load_rotor(kExamples / doc["rotor"].get<std::string>());
  lc.c = analysis::case_from_json(doc, kExamples, kExamples / "generated.json", lc.rotor);
  lc.c.environment =
      std::make_shared<const environment::ShipEnvironment>(environment::environment_from_case(
          doc, kExamples, analysis::turning_of(lc.rotor), lc.rotor.hub.radius_m, "generated.json"));
  lc.c.history_rate_hz = 1000.0;
  lc.solver = analysis::validated_solver(doc, "generated.json");
  return lc;
}

/// The example with edits merged in (RFC 7386 merge patch).
analysis::LoadedCase loaded(const json& edits) {
  json doc = read_json_file(kExamples / "h46_engage_linear.json");
  doc.merge_patch(edits);
  return loaded_from(doc);
}

/// Tip deflection of every blade at t = 0 (the start), from a 1 ms run.
std::vector<double> start_tips(analysis::LoadedCase lc) {
  lc.c.operation.duration_s = 1e-3;
  const analysis::Result r = analysis::simulate(lc.rotor, lc.c, lc.solver);
  EXPECT_TRUE(r.ok) << r.failure;
  std::vector<double> tips;
  if (!r.ok) return tips;
  for (std::size_t b = 0; b < r.blades.size(); ++b) tips.push_back(r.history.rows[0][3 + 8 * b]);
  return tips;
}

TEST(InitialState, EveryProfileTypeGivesTheSameStartForTheSamePhysics) {
  // A run-up from rest: tabulated (the H-46 table and a violent 0 → 100 %NR
  // in 0.2 s), linear and exponential. The rotor is at rest before t = 0
  // whatever comes after, so the static start is the same to rounding.
  const std::filesystem::path fast = std::filesystem::temp_directory_path() / "bs_fast_run_up.csv";
  std::ofstream(fast) << "time_s,rotor_speed_pct\n0,0\n0.2,100\n";
  const json operations[] = {
      {{"type", "engage"}, {"profile", "../../data/profiles/h46_engage.csv"}},
      {{"type", "engage"}, {"profile", fast.string()}},
      {{"type", "engage"}, {"analytic", {{"form", "linear"}, {"duration_s", 26.0}}}},
      {{"type", "engage"}, {"analytic", {{"form", "exponential"}}}},
  };
  std::vector<double> reference;
  for (const json& op : operations) {
    json doc = read_json_file(kExamples / "h46_engage_linear.json");
    doc["operation"] = op;
    doc["wind"] = {{"speed_kt", 45}, {"direction_deg", 300}};
    const std::vector<double> tips = start_tips(loaded_from(doc));
    ASSERT_EQ(tips.size(), 3u) << op.dump();
    if (reference.empty()) reference = tips;
    for (std::size_t b = 0; b < tips.size(); ++b) {
      EXPECT_NEAR(tips[b], reference[b], 1e-9) << op.dump() << " blade " << b + 1;
    }
  }
  // The blade droops on its stop (−4.5 %R in still air): the start is a
  // real equilibrium, not an undeformed blade.
  for (double t : reference) EXPECT_LT(t, -1.0);
}

/// A rotor's blade model and default modal basis, built once for many cases.
struct PreparedBlade {
  rotor::Rotor rotor;
  std::string name;
  std::unique_ptr<structure::BladeModel> model;
  dynamics::ModalBasis basis;
};

PreparedBlade prepare(const std::string& name) {
  PreparedBlade p;
  p.name = name;
  p.rotor = rotor::load_rotor(kExamples / ("../../data/rotors/" + name + ".json"));
  const analysis::LoadedCase lc = loaded(json::object());  // The example's collective and solver.
  structure::StructureOptions so;
  so.collective_rad = lc.c.operation.controls.at(0.0, 0.0).collective_rad;
  p.model = std::make_unique<structure::BladeModel>(p.rotor, so);
  p.basis = dynamics::build_modal_basis(
      *p.model, lc.solver.modal_reference_fraction * p.rotor.hub.rotor_speed_rad_per_s,
      lc.solver.modes, lc.solver.space == analysis::SolutionSpace::kModalSwapping,
      dynamics::strip_stations(p.rotor, lc.solver.aero_stations));
  return p;
}

/// One static start per blade of the example with `edits` on the prepared
/// rotor; fails the test with the reason if any fails.
void expect_static_starts(const PreparedBlade& p, json edits) {
  edits["rotor"] = "../../data/rotors/" + p.name + ".json";
  const analysis::LoadedCase lc = loaded(edits);
  const aero::QuasiSteadyModel qs(lc.c.airfoil);
  for (int b = 0; b < p.rotor.hub.blades; ++b) {
    const dynamics::BladeCase bc{p.rotor,
                                 *p.model,
                                 *lc.c.environment,
                                 lc.c.operation,
                                 &qs,
                                 lc.c.atmosphere.density_kg_per_m3,
                                 lc.c.atmosphere.gravity_m_per_s2,
                                 2.0 * units::kPi * b / p.rotor.hub.blades,
                                 nullptr};
    analysis::StartSummary info;
    try {
      const dynamics::MotionState s =
          analysis::initial_state(bc, lc.c.initial, lc.solver, &p.basis, info);
      EXPECT_TRUE(s.q.allFinite()) << p.name << " " << edits.dump();
    } catch (const analysis::StartFailure& e) {
      ADD_FAILURE() << p.name << " blade " << b + 1 << " " << edits.dump() << ": " << e.what();
    }
  }
}

TEST(InitialState, StaticStartsConvergeOverWindsAirwakesAndRotors) {
  // Every bundled rotor (the default solver), wind 0–60 kt from every 30°,
  // gust factor 0 and 0.5, every deterministic airwake, and the gridded
  // frigate airwake with its roll at 40 kt.
  for (const std::string name : {"h46", "baseline", "h46_flap_damper", "h46_spoiler"}) {
    const PreparedBlade p = prepare(name);
    for (const char* airwake : {"horizontal", "constant", "step", "linear"}) {
      for (double speed : {0.0, 30.0, 60.0}) {
        for (double gust : {0.0, 0.5}) {
          for (int direction = 0; direction < 360; direction += 30) {
            expect_static_starts(
                p, {{"wind", {{"speed_kt", speed}, {"direction_deg", direction}}},
                    {"airwake", std::string(airwake) == "horizontal"
                                    ? json{{"type", airwake}, {"gust_factor", nullptr}}
                                    : json{{"type", airwake}, {"gust_factor", gust}}}});
          }
        }
      }
    }
  }
  json frigate = read_json_file(kExamples / "frigate_gridded_engage.json");
  frigate["airwake"]["gust_factor"] = nullptr;  // Removes the example's (merge patch).
  const PreparedBlade h46 = prepare("h46");
  for (int direction = 0; direction < 360; direction += 30) {
    expect_static_starts(h46, {{"wind", {{"speed_kt", 40}, {"direction_deg", direction}}},
                               {"airwake", frigate["airwake"]},
                               {"ship", frigate["ship"]}});
  }
}

TEST(InitialState, RootFlapMomentAtRestAgreesInEverySpace) {
  // Still air, the blade at rest on its droop stop: the root flap moment is
  // the weight's moment about the flap hinge less the hinge's share, the same
  // in every space; a modal start solved in its own space carries it from
  // t = 0 on (a projected start rang by ±30 % for 0.1 s).
  double reference = 0.0;
  for (const char* space : {"full", "modal", "modal_swapping"}) {
    analysis::LoadedCase lc =
        loaded({{"wind", {{"speed_kt", 0}, {"direction_deg", 0}}}, {"solver", {{"space", space}}}});
    lc.c.operation.duration_s = 0.05;
    const analysis::Result r = analysis::simulate(lc.rotor, lc.c, lc.solver);
    ASSERT_TRUE(r.ok) << space << ": " << r.failure;
    const std::size_t column = 3 + 5;  // root_flap_moment_N_m_1
    const double m0 = r.history.rows.front()[column];
    if (reference == 0.0) reference = m0;
    EXPECT_NEAR(m0, reference, 1e-3 * std::abs(reference)) << space;
    for (const auto& row : r.history.rows) {
      EXPECT_NEAR(row[column], m0, 0.01 * std::abs(m0)) << space << " t = " << row[0];
    }
  }
  // The weight's moment about the flap hinge, ∫ m g (r − e) dr over the
  // rotor file's mass table (trapezoids; the drooped blade's cosines differ
  // from 1 by < 0.2 %).
  const analysis::LoadedCase lc = loaded(json::object());
  const auto& st = lc.rotor.blade.stations;
  const double e = lc.rotor.hub.flap_hinge_offset_m, g = lc.c.atmosphere.gravity_m_per_s2;
  double weight_moment = 0.0;
  for (std::size_t i = 1; i < st.size(); ++i) {
    const double r0 = std::max(st[i - 1].r_m, e), r1 = std::max(st[i].r_m, e);
    weight_moment +=
        0.5 * g * (r1 - r0) * (st[i - 1].mass_kg_per_m * (r0 - e) + st[i].mass_kg_per_m * (r1 - e));
  }
  std::printf("root flap moment at rest %.1f N m, weight moment %.1f N m\n", reference,
              weight_moment);
  EXPECT_NEAR(std::abs(reference), weight_moment, 0.005 * weight_moment);
}

// Constant 2, 5, 10 and 20 %NR in a 30 kt linear airwake: the response
// repeats (tip and flap hinge to 0.01 %R and deg, lag hinge to 0.1 deg,
// after 1 to 4 revolutions) within the default 40 revolutions, in the
// default modal space with both schemes and in full space with Newmark
// (docs/validation/transient.md lists the revolutions taken). One test per
// space and scheme, so that ctest runs them side by side.
void expect_periodic_starts_settle(const char* space, const char* scheme,
                                   std::vector<double> speeds_pct) {
  for (const double pct : speeds_pct) {
    json doc = read_json_file(kExamples / "h46_engage_linear.json");
    doc["operation"] = {{"type", "constant"}, {"rotor_speed_pct", pct}, {"revolutions", 0.5}};
    doc["wind"] = {{"speed_kt", 30}, {"direction_deg", 300}};
    doc["solver"] = {{"space", space}, {"scheme", scheme}};
    analysis::LoadedCase lc = loaded_from(doc);
    const analysis::Result r = analysis::simulate(lc.rotor, lc.c, lc.solver);
    EXPECT_TRUE(r.ok) << pct << " %NR " << space << " " << scheme << ": " << r.failure;
    // metrics.json reports how the start was found.
    const json start = r.metrics_json()["start"];
    std::printf("%.0f %%NR %s %s: %d revolutions, period %d\n", pct, space, scheme,
                start["revolutions"].get<int>(), start["period_revolutions"].get<int>());
    EXPECT_GE(start["revolutions"].get<int>(), 2);
    EXPECT_LE(start["revolutions"].get<int>(), 40);
    EXPECT_GE(start["period_revolutions"].get<int>(), 1);
  }
}

TEST(InitialState, PeriodicStartsAtLowRotorSpeedSettleInModalSpaceWithNewmark) {
  expect_periodic_starts_settle("modal", "newmark", {2.0, 5.0, 10.0, 20.0});
  expect_periodic_starts_settle("modal_swapping", "newmark", {10.0});
}

TEST(InitialState, PeriodicStartsAtLowRotorSpeedSettleInModalSpaceWithRk4) {
  expect_periodic_starts_settle("modal", "rk4", {2.0, 5.0, 10.0, 20.0});
}

TEST(InitialState, PeriodicStartsAtLowRotorSpeedSettleInFullSpace) {
  expect_periodic_starts_settle("full", "newmark", {2.0, 5.0, 10.0, 20.0});
}

TEST(InitialState, RungeKuttaInFullSpaceIsRefusedUpFront) {
  analysis::SolverOptions o;
  o.space = analysis::SolutionSpace::kFull;
  o.driver.scheme = dynamics::Scheme::kRk4;
  EXPECT_NE(o.validate().find("rk4"), std::string::npos);
}

TEST(InitialState, AFailedRunReportsNoResults) {
  // A violent run-up (0 → 100 %NR in 0.2 s) throws the lag hinge past 30°:
  // the run fails with its reason and time, and metrics.json holds no numbers.
  const std::filesystem::path fast = std::filesystem::temp_directory_path() / "bs_fast_run_up.csv";
  std::ofstream(fast) << "time_s,rotor_speed_pct\n0,0\n0.2,100\n";
  json doc = read_json_file(kExamples / "h46_engage_linear.json");
  doc["operation"] = {{"type", "engage"}, {"profile", fast.string()}};
  analysis::LoadedCase lc = loaded_from(doc);
  const analysis::Result r = analysis::simulate(lc.rotor, lc.c, lc.solver);
  ASSERT_FALSE(r.ok);
  const json m = r.metrics_json();
  EXPECT_EQ(m["status"], "failed");
  EXPECT_NE(m["failure"]["reason"].get<std::string>().find("lag hinge"), std::string::npos);
  EXPECT_GT(m["failure"]["time_s"].get<double>(), 0.0);
  EXPECT_TRUE(m["max_down_tip_pct_R"].is_null());
  EXPECT_TRUE(m["max_up_tip_pct_R"].is_null());
  EXPECT_TRUE(m["blades"].is_null());
  EXPECT_EQ(r.one_line().find("max down"), std::string::npos);
}

}  // namespace
}  // namespace bladesail
