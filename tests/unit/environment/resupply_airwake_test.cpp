// The bundled illustrative resupply-ship airwake is exactly what its
// documented generator produces (the flow features themselves are asserted in
// tests/verification/environment/resupply_airwake_features_test.cpp).
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "environment/airwake_grid.hpp"
#include "environment/resupply_airwake.hpp"
#include "unit/environment/bundled_airwake.hpp"

namespace bladesail::environment {
namespace {

const std::filesystem::path kBundled =
    std::filesystem::path(BLADESAIL_SOURCE_DIR) / "data/airwakes/resupply_illustrative.csv";

TEST(ResupplyAirwake, BundledFileEqualsTheGenerator) {
  testing::expect_bundled_file_equals(illustrative_resupply_airwake(), kBundled,
                                      48u);  // 2 spots x 24 directions
}

TEST(ResupplyAirwake, FileNodesAreTheModelWithinTheRounding) {
  // Independent of the data-set builder: every node of the file is the
  // unrounded model at that node to half a unit of the 4th decimal.
  const AirwakeDataSet file = read_airwake_csv(kBundled);
  for (const auto& entry : file.entries) {
    const auto& g = entry.grid;
    std::size_t n = 0;
    for (double z : g.z()) {
      for (double y : g.y()) {
        for (double x : g.x()) {
          const NodeValues m = illustrative_resupply_flow({x, y, z}, entry.direction_deg);
          for (int c = 0; c < 6; ++c) {
            ASSERT_NEAR(g.values()[n][c], m[c], 0.5e-4 + 1e-12)
                << "spot " << entry.spot << " dir " << entry.direction_deg << " node " << n;
          }
          ++n;
        }
      }
    }
  }
}

}  // namespace
}  // namespace bladesail::environment
