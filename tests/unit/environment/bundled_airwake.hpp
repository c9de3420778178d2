// The check both bundled ILLUSTRATIVE airwake files get: the file is exactly
// what its documented generator produces (regenerate with
// BLADESAIL_REGENERATE_DATA=1), marked illustrative, 3-D with intensities,
// with `entries` (spot, direction) grids, and small enough to bundle.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "environment/airwake_grid.hpp"

namespace bladesail::environment::testing {

inline void expect_bundled_file_equals(const AirwakeDataSet& generated,
                                       const std::filesystem::path& bundled, std::size_t entries) {
  if (const char* env = std::getenv("BLADESAIL_REGENERATE_DATA"); env && std::string(env) == "1") {
    std::ofstream out(bundled);
    write_airwake_csv(generated, out);
  }
  const AirwakeDataSet file = read_airwake_csv(bundled);
  ASSERT_EQ(file.entries.size(), generated.entries.size());
  EXPECT_EQ(file.entries.size(), entries);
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
  EXPECT_LT(std::filesystem::file_size(bundled), 2u * 1024 * 1024);
}

}  // namespace bladesail::environment::testing
