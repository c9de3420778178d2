// Common random numbers: every design point of a study sees the same
// turbulence in a case (the seed depends only on the study seed and the case
// id), and different cases of a seed list see different turbulence. Checked
// on the turbulence signals of the environments the patched case documents
// build, so it holds for what a transient actually integrates.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "analysis/simulate.hpp"
#include "environment/environment_loader.hpp"
#include "optim/study.hpp"

namespace bladesail::optim {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

/// The turbulence signals of case `k` of a design point at t = 0, 0.5, ..., 10 s.
std::vector<Eigen::Vector3d> signals(const Study& study, const DesignPoint& p, std::size_t k) {
  const rotor::Rotor rotor = rotor::rotor_from_json(p.rotor, study.rotor_file.parent_path());
  const environment::ShipEnvironment env = environment::environment_from_case(
      p.cases[k], study.case_file.parent_path(), analysis::turning_of(rotor), rotor.hub.radius_m);
  std::vector<Eigen::Vector3d> out;
  for (int i = 0; i <= 20; ++i) out.push_back(env.snapshot(0.5 * i).turbulence_signals);
  return out;
}

TEST(CommonRandomNumbers, DesignPointsShareACasesTurbulenceAndCasesDiffer) {
  const fs::path root = BLADESAIL_SOURCE_DIR;
  const fs::path dir = fs::temp_directory_path() / "bladesail_crn";
  fs::create_directories(dir);
  const json doc = {
      {"kind", "study"},
      {"name", "crn"},
      {"case", (root / "studies/examples/frigate_gridded_engage.json").string()},
      {"design_variables",
       json::array({{{"name", "droop"},
                     {"targets", json::array({{{"document", "rotor"},
                                               {"pointer", "/hub/stops/droop/angle_deg"}}})},
                     {"lower", -3.0},
                     {"upper", 0.0}}})},
      {"cases", {{"seeds", {1, 2}}}},
      {"objective", {{"metric", "max_down_tip_pct_R"}, {"aggregate", "max"}}}};
  std::ofstream(dir / "study.json") << doc.dump();
  const Study study = load_study(dir / "study.json");
  ASSERT_EQ(study.cases.size(), 2u);
  const DesignPoint a = patch(study, {-2.5}), b = patch(study, {-0.5});
  ASSERT_NE(a.rotor, b.rotor);
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(a.cases[k]["turbulence"]["seed"], study.cases[k].seed);
    EXPECT_EQ(signals(study, a, k), signals(study, b, k)) << "case " << study.cases[k].id;
  }
  EXPECT_NE(study.cases[0].seed, study.cases[1].seed);
  const auto s0 = signals(study, a, 0), s1 = signals(study, a, 1);
  int differing = 0;
  for (std::size_t i = 0; i < s0.size(); ++i) differing += (s0[i] - s1[i]).norm() > 1e-6 ? 1 : 0;
  EXPECT_GT(differing, 15);  // nearly every sample of two realizations differs
  fs::remove_all(dir);
}

}  // namespace
}  // namespace bladesail::optim
