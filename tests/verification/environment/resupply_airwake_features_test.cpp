// The illustrative resupply-ship airwake shows the flow features its
// documentation (docs/theory/environment.md §2.2) claims, by sign and
// magnitude, both in the analytic model and in the bundled data file the
// solver reads; and it is harsher than the illustrative frigate where it is
// meant to be (roof downwash, windward-edge upwash, background turbulence).
// Thresholds are the documented values with margins, not values read back
// from a run of the code.
#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "environment/airwake_grid.hpp"
#include "environment/frigate_airwake.hpp"
#include "environment/resupply_airwake.hpp"

namespace bladesail::environment {
namespace {

using P = Eigen::Vector3d;

double w(const P& p, double theta) { return illustrative_resupply_flow(p, theta)[2]; }
double u(const P& p, double theta) { return illustrative_resupply_flow(p, theta)[0]; }

TEST(ResupplyAirwakeFeatures, FreeStreamFarAboveTheShip) {
  // 60 m (5.5 hangar heights) up: the wake and the edge flows have faded to
  // under 1 % of V (the edge upwash decays as e^(−z/20 m): 0.5 % left).
  for (double theta : {0.0, 25.0, 90.0, 200.0}) {
    const NodeValues n = illustrative_resupply_flow({-11, 0, 60}, theta);
    const double th = theta * std::acos(-1.0) / 180.0;
    EXPECT_NEAR(n[0], -std::cos(th), 1e-2) << theta;
    EXPECT_NEAR(n[1], std::sin(th), 1e-2) << theta;
    EXPECT_NEAR(n[2], 0.0, 1e-2) << theta;
  }
}

TEST(ResupplyAirwakeFeatures, HeadwindDownwashBehindTheHangarRoof) {
  // Peak −0.45 V one hangar height (11 m) behind the face at 0.6 H, times the
  // deck factor 1 − e^(−z/3): −0.40 V; the frigate's peak is −0.25 V.
  EXPECT_LT(w({-11, 0, 6.6}, 0), -0.35);
  EXPECT_GT(w({-11, 0, 6.6}, 0), -0.45);
  EXPECT_LT(w({-11, 0, 5}, 0), -0.25);  // at the hub of spot 1
  EXPECT_LT(w({-11, 0, 5}, 0), 1.2 * illustrative_frigate_flow({-6, 0, 5}, 0)[2]);
  // The downwash fades towards the deck and far behind the face.
  EXPECT_GT(w({-11, 0, 1}, 0), 0.5 * w({-11, 0, 6.6}, 0));
  EXPECT_GT(w({-40, 0, 6.6}, 0), 0.5 * w({-11, 0, 6.6}, 0));
}

TEST(ResupplyAirwakeFeatures, DeepHangarWakeDeficitRecoveringDownstream) {
  // Headwind: the deck centre at hub height gets under half the free stream,
  // the stern more, the flow 20 m behind the stern more still.
  const double at_spot = -u({-11, 0, 5}, 0);
  const double at_stern = -u({-21, 0, 5}, 0);
  const double behind = -u({-42, 0, 5}, 0);
  EXPECT_LT(at_spot, 0.5);
  EXPECT_GT(at_spot, 0.0);
  EXPECT_GT(at_stern, at_spot);
  EXPECT_GT(behind, at_stern);
  // Outside the hangar's shadow (beside it, y = ±15 m) the deficit is small.
  EXPECT_GT(-u({-11, 15, 5}, 0), 0.9);
}

TEST(ResupplyAirwakeFeatures, WindwardEdgeUpwashAndLeewardDownwashAtObliqueWind) {
  // Wind from 25° starboard (the seed's incident): upwash over the starboard
  // (windward, y = −10 m) deck edge and at the starboard edge of a rotor disk
  // on spot 1, downwash at its port edge.
  EXPECT_GT(w({-11, -10, 5}, 25), 0.45);
  EXPECT_GT(w({-11, -7.77, 5}, 25), 0.35);
  EXPECT_LT(w({-11, 7.77, 5}, 25), -0.35);
  // Stronger than the frigate's windward-edge upwash at the same wind.
  EXPECT_GT(w({-11, -10, 3}, 25), 3.0 * illustrative_frigate_flow({-11, -7, 3}, 25)[2]);
  // From 25° port the picture is mirrored: the upwash is at the port edge.
  EXPECT_NEAR(w({-11, 10, 5}, 335), w({-11, -10, 5}, 25), 1e-12);
  // A headwind has no windward edge: no upwash there.
  EXPECT_LT(w({-11, -10, 5}, 0), 0.0);
}

TEST(ResupplyAirwakeFeatures, MirrorSymmetricAboutTheCentreline) {
  for (double theta : {15.0, 25.0, 60.0, 90.0, 150.0}) {
    for (const P& p : {P(-12, 3, 4), P(-5, -6.5, 2), P(-18, 9, 7)}) {
      const NodeValues a = illustrative_resupply_flow(p, theta);
      const NodeValues b = illustrative_resupply_flow({p.x(), -p.y(), p.z()}, 360.0 - theta);
      EXPECT_NEAR(a[0], b[0], 1e-12);
      EXPECT_NEAR(a[1], -b[1], 1e-12);
      EXPECT_NEAR(a[2], b[2], 1e-12);
      EXPECT_NEAR(a[3], b[3], 1e-12);
    }
  }
}

TEST(ResupplyAirwakeFeatures, BackgroundTurbulenceTwelvePercentWithShearLayerPeaks) {
  // 12 % longitudinal (10–15 % over large ships), lateral 0.8x, vertical 0.7x.
  const NodeValues far = illustrative_resupply_flow({-11, 0, 60}, 0);
  EXPECT_NEAR(far[3], 0.12, 1e-6);
  EXPECT_NEAR(far[4], 0.096, 1e-6);
  EXPECT_NEAR(far[5], 0.084, 1e-6);
  EXPECT_GT(far[3], illustrative_frigate_flow({-14, 0, 60}, 0)[3] + 0.04);
  // Hangar shear layer just behind the roof edge: +0.10 at its peak.
  EXPECT_GT(illustrative_resupply_flow({-4, 0, 9.5}, 0)[3], 0.18);
  // Never below the background anywhere on the deck.
  for (double theta = 0.0; theta < 360.0; theta += 15.0) {
    for (double x = -21.0; x <= -1.0; x += 4.0) {
      for (double y = -9.0; y <= 9.0; y += 3.0) {
        EXPECT_GE(illustrative_resupply_flow({x, y, 4}, theta)[3], 0.12 - 1e-12);
      }
    }
  }
}

TEST(ResupplyAirwakeFeatures, BundledDataCarryTheFeaturesAtTheIncidentDirection) {
  // What the solver reads: the file, spot 1, blended to 25° between the 15°
  // and 30° grids, at the rotor hub height (5 m) and the disk's edges.
  const AirwakeDataSet data = read_airwake_csv(std::filesystem::path(BLADESAIL_SOURCE_DIR) /
                                               "data/airwakes/resupply_illustrative.csv");
  ASSERT_EQ(data.spots().size(), 2u);
  const AirwakeGrid g = data.for_direction(1, 25.0);
  const auto at = [&](const P& p) { return g.sample(p, OutOfGrid::kError, data.label); };
  EXPECT_GT(at({-11, -7.77, 5}).velocity_over_V.z(), 0.3);  // starboard: upwash
  EXPECT_LT(at({-11, 7.77, 5}).velocity_over_V.z(), -0.3);  // port: downwash
  EXPECT_LT(data.for_direction(1, 0.0)
                .sample({-11, 0, 5}, OutOfGrid::kError, data.label)
                .velocity_over_V.z(),
            -0.25);  // headwind: roof downwash at the hub
  EXPECT_NEAR(at({-11, -7.77, 5}).intensity.x(), 0.12, 0.01);
}

}  // namespace
}  // namespace bladesail::environment
