// A shared rotor preparation (analysis/prepared_rotor.hpp) changes nothing
// but the work: simulate(prepared, ...) gives bitwise the results of the
// plain simulate() on bundled examples in the modal and the full space, also
// from two threads sharing one preparation, and a preparation is refused for
// a rotor, start collective or modal space it was not built for.
#include <filesystem>
#include <stdexcept>
#include <thread>

#include <gtest/gtest.h>

#include "analysis/case_schema.hpp"
#include "analysis/prepared_rotor.hpp"
#include "analysis/simulate.hpp"
#include "core/json_file.hpp"
#include "core/schema.hpp"

namespace bladesail {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const fs::path kRoot = BLADESAIL_SOURCE_DIR;

/// A bundled case with top-level blocks replaced, completed by its schema.
json completed_case(const std::string& example, const json& replace) {
  const fs::path file = kRoot / "studies/examples" / example;
  json doc = read_json_file(file);
  for (const auto& [key, value] : replace.items()) doc[key] = value;
  return schema::complete(doc, analysis::case_schema(), schema::context_for_file(file));
}

struct Loaded {
  rotor::Rotor rotor;
  analysis::CaseInputs in;
};

/// The case with its rotor, the rotor's completed document merge-patched
/// with `rotor_patch`.
Loaded load(const std::string& example, const json& replace,
            const json& rotor_patch = json::object()) {
  const json doc = completed_case(example, replace);
  const fs::path file = kRoot / "studies/examples" / example;
  const rotor::Rotor original =
      rotor::load_rotor(file.parent_path() / doc["rotor"].get<std::string>());
  json rotor_doc = original.document;
  rotor_doc.merge_patch(rotor_patch);
  Loaded l{rotor::rotor_from_json(rotor_doc, kRoot / "data/rotors"), {}};
  l.in = analysis::case_inputs_from_json(doc, file.parent_path(), file, l.rotor);
  return l;
}

/// The metrics less the wall time (the one thing a preparation changes).
json metrics(const analysis::Result& r) {
  json j = r.metrics_json();
  j["solver"].erase("wall_time_s");
  return j;
}

/// Exact equality (double == double: bitwise but for ±0; there are no NaN).
void expect_same(const analysis::Result& a, const analysis::Result& b) {
  EXPECT_EQ(metrics(a), metrics(b));
  EXPECT_EQ(a.history.columns, b.history.columns);
  EXPECT_EQ(a.history.rows, b.history.rows);
  EXPECT_GE(a.history.rows.size(), 5u);  // not vacuous
}

TEST(PreparedRotor, ModalTransientIsBitwiseThePlainOneAlsoFromTwoThreads) {
  // The H-46 engagement at its own (default, modal) settings.
  const Loaded l = load("h46_engage_linear.json", json::object());
  ASSERT_EQ(l.in.solver.space, analysis::SolutionSpace::kModal);
  const analysis::Result plain = analysis::simulate(l.rotor, l.in.c, l.in.solver);
  ASSERT_TRUE(plain.ok) << plain.failure;
  const auto prepared =
      analysis::prepare_rotor(l.rotor, analysis::start_collective_rad(l.in.c), l.in.solver);
  ASSERT_NE(prepared->basis(), nullptr);
  analysis::Result a, b;
  std::thread first([&] { a = analysis::simulate(*prepared, l.rotor, l.in.c, l.in.solver); });
  std::thread second([&] { b = analysis::simulate(*prepared, l.rotor, l.in.c, l.in.solver); });
  first.join();
  second.join();
  expect_same(plain, a);
  expect_same(plain, b);
}

TEST(PreparedRotor, FullSpaceAndScheduledCollectiveAreBitwiseThePlainOnes) {
  // A third of a revolution at 60 %NR from a static start in the full FE
  // space (Newmark), one blade of 6 elements; then the gridded frigate
  // engagement, whose collective is scheduled on rotor speed, in mode
  // swapping, cut to 2 s (short: the test runs under ASan).
  const Loaded full =
      load("h46_engage_linear.json",
           {{"operation", {{"type", "constant"}, {"rotor_speed_pct", 60}, {"revolutions", 0.35}}},
            {"initial", {{"type", "static"}}},
            {"solver", {{"space", "full"}, {"scheme", "newmark"}}}},
           {{"hub", {{"blades", 1}}}, {"blade", {{"elements", 6}}}});
  const Loaded swapping =
      load("frigate_gridded_engage.json",
           {{"operation",
             {{"type", "engage"},
              {"analytic", {{"form", "exponential"}, {"time_constant_s", 7.5}, {"cut_s", 2}}}}},
            {"solver", {{"space", "modal_swapping"}}}});
  for (const Loaded* l : {&full, &swapping}) {
    const analysis::Result plain = analysis::simulate(l->rotor, l->in.c, l->in.solver);
    ASSERT_TRUE(plain.ok) << plain.failure;
    const auto prepared =
        analysis::prepare_rotor(l->rotor, analysis::start_collective_rad(l->in.c), l->in.solver);
    EXPECT_EQ(prepared->basis() == nullptr, l == &full);
    expect_same(plain, analysis::simulate(*prepared, l->rotor, l->in.c, l->in.solver));
  }
}

TEST(PreparedRotor, IsRefusedForAnotherRotorCollectiveOrModalSpace) {
  const Loaded l = load("h46_engage_linear.json", json::object());
  const double collective = analysis::start_collective_rad(l.in.c);
  const analysis::SolverOptions& o = l.in.solver;
  const auto prepared = analysis::prepare_rotor(l.rotor, collective, o);
  EXPECT_NO_THROW(prepared->check(l.rotor, collective, o));

  // What the model and basis do not read may change: the scheme, the steps,
  // the threads.
  analysis::SolverOptions other_steps = o;
  other_steps.driver.azimuth_step_rad *= 0.5;
  other_steps.threads = 2;
  EXPECT_NO_THROW(prepared->check(l.rotor, collective, other_steps));

  // What they read may not.
  EXPECT_THROW(prepared->check(l.rotor, collective + 1e-3, o), std::invalid_argument);
  for (auto edit :
       {+[](analysis::SolverOptions& s) { s.modes += 1; },
        +[](analysis::SolverOptions& s) { s.aero_stations += 1; },
        +[](analysis::SolverOptions& s) { s.modal_reference_fraction = 0.9; },
        +[](analysis::SolverOptions& s) { s.space = analysis::SolutionSpace::kModalSwapping; }}) {
    analysis::SolverOptions changed = o;
    edit(changed);
    EXPECT_THROW(prepared->check(l.rotor, collective, changed), std::invalid_argument);
    EXPECT_THROW((void)analysis::simulate(*prepared, l.rotor, l.in.c, changed),
                 std::invalid_argument);
  }
  json four_blades_doc = l.rotor.document;
  four_blades_doc["hub"]["blades"] = 4;
  const rotor::Rotor four_blades = rotor::rotor_from_json(four_blades_doc, kRoot / "data/rotors");
  EXPECT_THROW(prepared->check(four_blades, collective, o), std::invalid_argument);

  // The full space reads none of the modal settings: one key for all.
  analysis::SolverOptions full = o, full_more_modes = o;
  full.space = full_more_modes.space = analysis::SolutionSpace::kFull;
  full_more_modes.modes = o.modes + 4;
  EXPECT_EQ(analysis::preparation_key(l.rotor, collective, full),
            analysis::preparation_key(l.rotor, collective, full_more_modes));

  // Unkeyed and undocumented rotors cannot be checked or keyed.
  const analysis::PreparedRotor unkeyed(l.rotor, collective, o, "");
  EXPECT_THROW(unkeyed.check(l.rotor, collective, o), std::invalid_argument);
  rotor::Rotor in_memory = l.rotor;
  in_memory.document = nullptr;
  EXPECT_THROW((void)analysis::prepare_rotor(in_memory, collective, o), std::invalid_argument);
}

}  // namespace
}  // namespace bladesail
