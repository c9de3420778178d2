// The bundled illustrative frigate airwake is exactly what its documented
// generator produces, and the generator shows the flow features it claims.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "environment/airwake_grid.hpp"
#include "environment/frigate_airwake.hpp"
#include "unit/environment/bundled_airwake.hpp"

namespace bladesail::environment {
namespace {

const std::filesystem::path kBundled =
    std::filesystem::path(BLADESAIL_SOURCE_DIR) / "data/airwakes/frigate_illustrative.csv";

TEST(FrigateAirwake, BundledFileEqualsTheGenerator) {
  testing::expect_bundled_file_equals(illustrative_frigate_airwake(), kBundled,
                                      36u);  // 3 spots x 12 directions
}

TEST(FrigateAirwake, MirrorSymmetricAboutTheCentreline) {
  // A wind from θ and from 360° − θ see mirror-image flows (y → −y, v → −v).
  for (double theta : {30.0, 60.0, 90.0, 150.0}) {
    for (const Eigen::Vector3d& p : {Eigen::Vector3d(-12, 3, 4), Eigen::Vector3d(-5, -6.5, 2)}) {
      const NodeValues a = illustrative_frigate_flow(p, theta);
      const NodeValues b = illustrative_frigate_flow({p.x(), -p.y(), p.z()}, 360.0 - theta);
      EXPECT_NEAR(a[0], b[0], 1e-12);
      EXPECT_NEAR(a[1], -b[1], 1e-12);
      EXPECT_NEAR(a[2], b[2], 1e-12);
      EXPECT_NEAR(a[3], b[3], 1e-12);
    }
  }
}

TEST(FrigateAirwake, ShowsTheDocumentedFeatures) {
  // Headwind: reversed flow against the hangar face at deck level, a deficit
  // recovering downstream, free stream well above the hangar.
  EXPECT_GT(illustrative_frigate_flow({-1, 0, 1}, 0)[0], 0.0);  // u > 0: forward = reversed
  const double u8 = illustrative_frigate_flow({-8, 0, 2}, 0)[0];
  const double u20 = illustrative_frigate_flow({-20, 0, 2}, 0)[0];
  EXPECT_LT(u20, u8);  // more negative u = faster aftward flow further downstream
  EXPECT_GT(-u20, 0.5);
  EXPECT_NEAR(illustrative_frigate_flow({-14, 0, 20}, 0)[0], -1.0, 0.01);
  EXPECT_LT(illustrative_frigate_flow({-6, 0, 5}, 0)[2], -0.05);  // roof downwash
  // Wind from starboard: upwash at the windward (starboard) edge, downwash to port.
  EXPECT_GT(illustrative_frigate_flow({-14, -7, 3}, 90)[2], 0.15);
  EXPECT_LT(illustrative_frigate_flow({-14, 5, 5}, 90)[2], -0.05);
  // Background turbulence 7 % with shear-layer peaks.
  EXPECT_NEAR(illustrative_frigate_flow({-14, 0, 30}, 0)[3], 0.07, 1e-3);
  EXPECT_GT(illustrative_frigate_flow({-4, 0, 5.5}, 0)[3], 0.12);
}

}  // namespace
}  // namespace bladesail::environment
