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

namespace bladesail::environment {
namespace {

const std::filesystem::path kBundled =
    std::filesystem::path(BLADESAIL_SOURCE_DIR) / "data/airwakes/resupply_illustrative.csv";

TEST(ResupplyAirwake, BundledFileEqualsTheGenerator) {
  const AirwakeDataSet generated = illustrative_resupply_airwake();
  if (const char* env = std::getenv("BLADESAIL_REGENERATE_DATA"); env && std::string(env) == "1") {
    std::ofstream out(kBundled);
    write_airwake_csv(generated, out);
  }
  const AirwakeDataSet file = read_airwake_csv(kBundled);
  ASSERT_EQ(file.entries.size(), generated.entries.size());
  EXPECT_EQ(file.entries.size(), 48u);  // 2 spots x 24 directions
  EXPECT_TRUE(file.three_dimensional && file.has_intensities);
  EXPECT_NE(file.comments.at(0).find("ILLUSTRATIVE"), std::string::npos);
  EXPECT_NE(file.comments.at(0).find("NOT MEASURED, NOT CFD"), std::string::npos);
  for (std::size_t e = 0; e < file.entries.size(); ++e) {
    const auto& a = file.entries[e];
    const auto& b = generated.entries[e];
    ASSERT_EQ(a.spot, b.spot);
    ASSERT_EQ(a.direction_deg, b.direction_deg);
    ASSERT_TRUE(a.grid.same_nodes(b.grid));
    for (std::size_t n = 0; n < a.grid.values().size(); ++n) {
      for (int c = 0; c < 6; ++c) {
        // Both are the double nearest to the same 4-decimal number.
        ASSERT_EQ(a.grid.values()[n][c], b.grid.values()[n][c]) << "entry " << e << " node " << n;
      }
    }
  }
  EXPECT_LT(std::filesystem::file_size(kBundled), 2u * 1024 * 1024);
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
