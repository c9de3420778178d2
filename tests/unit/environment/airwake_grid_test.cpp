// Gridded airwake data: interpolation exact at nodes and linear between,
// direction interpolation, out-of-grid handling, CSV and Tecplot readers giving
// identical data, and bad files reported with file and line.
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "environment/airwake_grid.hpp"
#include "environment/frigate_airwake.hpp"

namespace bladesail::environment {
namespace {

namespace fs = std::filesystem;

fs::path temp_file(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / ("bladesail_env_" + name);
  std::ofstream(p) << text;
  return p;
}

/// An affine field: trilinear interpolation must reproduce it exactly.
NodeValues affine(double x, double y, double z, double dir) {
  return {0.1 + 0.02 * x - 0.03 * y + 0.05 * z + 0.001 * dir,
          -0.2 + 0.01 * x + 0.04 * y,
          0.3 - 0.02 * z,
          0.07 + 0.001 * x,
          0.05,
          0.04 + 0.002 * y};
}

AirwakeDataSet affine_data(const std::vector<double>& dirs, bool three_d) {
  std::vector<AirwakeRecord> recs;
  for (double d : dirs) {
    for (double z : three_d ? std::vector<double>{2.0, 5.0, 9.0} : std::vector<double>{0.0}) {
      for (double y : {-4.0, -1.0, 0.0, 3.0}) {
        for (double x : {-10.0, -6.0, -5.0, 0.0, 2.0}) {
          recs.push_back({1, d, x, y, z, affine(x, y, z, d), 0});
        }
      }
    }
  }
  return build_data_set(recs, "affine", three_d, true);
}

TEST(AirwakeGrid, ExactAtNodesAndLinearBetween) {
  const AirwakeDataSet data = affine_data({0.0}, true);
  const AirwakeGrid& g = data.entries.at(0).grid;
  for (std::size_t k = 0; k < g.z().size(); ++k)
    for (std::size_t j = 0; j < g.y().size(); ++j)
      for (std::size_t i = 0; i < g.x().size(); ++i) {
        const Eigen::Vector3d p(g.x()[i], g.y()[j], g.z()[k]);
        const auto s = g.sample(p, OutOfGrid::kError, "");
        const NodeValues& n = g.at(i, j, k);
        EXPECT_EQ(s.velocity_over_V.x(), n[0]);  // exactly the node value
        EXPECT_EQ(s.velocity_over_V.z(), n[2]);
        EXPECT_EQ(s.intensity.z(), n[5]);
      }
  // Between nodes: an affine field is reproduced to rounding (1e-14 relative).
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(-7.3, -2.2, 3.1), Eigen::Vector3d(1.5, 2.9, 8.9),
                                   Eigen::Vector3d(-5.5, 0.5, 5.0)}) {
    const auto s = g.sample(p, OutOfGrid::kError, "");
    const NodeValues e = affine(p.x(), p.y(), p.z(), 0.0);
    EXPECT_NEAR(s.velocity_over_V.x(), e[0], 1e-14);
    EXPECT_NEAR(s.velocity_over_V.y(), e[1], 1e-14);
    EXPECT_NEAR(s.velocity_over_V.z(), e[2], 1e-14);
    EXPECT_NEAR(s.intensity.x(), e[3], 1e-14);
    EXPECT_NEAR(s.intensity.z(), e[5], 1e-14);
  }
}

TEST(AirwakeGrid, TwoDimensionalGridHoldsForEveryHeight) {
  const AirwakeDataSet data = affine_data({0.0}, false);
  const AirwakeGrid& g = data.entries.at(0).grid;
  const auto a = g.sample({-3.0, 1.0, 0.0}, OutOfGrid::kError, "");
  const auto b = g.sample({-3.0, 1.0, 7.5}, OutOfGrid::kError, "");
  EXPECT_EQ(a.velocity_over_V, b.velocity_over_V);
  EXPECT_NEAR(a.velocity_over_V.x(), affine(-3.0, 1.0, 0.0, 0.0)[0], 1e-14);
}

TEST(AirwakeGrid, OutOfGridClampsOrThrowsAsDocumented) {
  const AirwakeDataSet data = affine_data({0.0}, true);
  const AirwakeGrid& g = data.entries.at(0).grid;
  // Clamp: the value at the nearest boundary along each exceeded axis.
  const auto c = g.sample({5.0, -1.0, 20.0}, OutOfGrid::kClamp, "");
  EXPECT_NEAR(c.velocity_over_V.x(), affine(2.0, -1.0, 9.0, 0.0)[0], 1e-14);
  try {
    (void)g.sample({5.0, -1.0, 20.0}, OutOfGrid::kError, "wake.csv");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.issues().at(0).file, "wake.csv");
    EXPECT_NE(std::string(e.what()).find("outside the airwake grid"), std::string::npos);
  }
}

TEST(AirwakeGrid, DirectionInterpolationIsLinearAndPeriodic) {
  const AirwakeDataSet data = affine_data({0.0, 30.0, 60.0, 330.0}, true);
  const Eigen::Vector3d p(-4.0, 1.0, 4.0);
  auto u = [&](double dir) {
    return data.for_direction(1, dir).sample(p, OutOfGrid::kError, "").velocity_over_V.x();
  };
  const double base = affine(p.x(), p.y(), p.z(), 0.0)[0];
  EXPECT_EQ(u(30.0), data.entries[1].grid.sample(p, OutOfGrid::kError, "").velocity_over_V.x());
  EXPECT_NEAR(u(45.0), base + 0.001 * 45.0, 1e-14);
  // Across north: 345 lies halfway between 330 and 0 (=360).
  EXPECT_NEAR(u(345.0), base + 0.5 * 0.001 * 330.0, 1e-14);
  // Between 60 and 330 (the long gap): linear over 270 degrees.
  EXPECT_NEAR(u(195.0), base + 0.001 * (60.0 + 0.5 * 270.0), 1e-13);
  EXPECT_THROW((void)data.for_direction(2, 0.0), InputError);
  const AirwakeDataSet one = affine_data({30.0}, true);
  EXPECT_NO_THROW((void)one.for_direction(1, 30.0));
  EXPECT_THROW((void)one.for_direction(1, 40.0), InputError);
}

void expect_same(const AirwakeDataSet& a, const AirwakeDataSet& b) {
  ASSERT_EQ(a.entries.size(), b.entries.size());
  EXPECT_EQ(a.three_dimensional, b.three_dimensional);
  EXPECT_EQ(a.has_intensities, b.has_intensities);
  for (std::size_t e = 0; e < a.entries.size(); ++e) {
    EXPECT_EQ(a.entries[e].spot, b.entries[e].spot);
    EXPECT_EQ(a.entries[e].direction_deg, b.entries[e].direction_deg);
    ASSERT_TRUE(a.entries[e].grid.same_nodes(b.entries[e].grid));
    EXPECT_EQ(a.entries[e].grid.values(), b.entries[e].grid.values());
  }
}

TEST(AirwakeFiles, TecplotPointBlockAndCsvGiveIdenticalAirwakes) {
  AirwakeDataSet frigate = illustrative_frigate_airwake();
  frigate.entries.resize(4);  // spot 1, directions 0..90: enough to compare
  std::ostringstream csv, point, block;
  write_airwake_csv(frigate, csv);
  write_airwake_tecplot(frigate, point, TecplotPacking::kPoint);
  write_airwake_tecplot(frigate, block, TecplotPacking::kBlock);
  const auto a = read_airwake_file(temp_file("same.csv", csv.str()));
  const auto b = read_airwake_file(temp_file("same_point.dat", point.str()));
  const auto c = read_airwake_file(temp_file("same_block.tec", block.str()));
  expect_same(a, b);
  expect_same(a, c);
  expect_same(a, frigate);
}

TEST(AirwakeFiles, HandWrittenTecplotMatchesItsCsv) {
  // Written by hand, not by our writer: BLOCK packing over several lines,
  // Fortran D exponents, F= instead of DATAPACKING, quoted and bare names,
  // variables in another order, an extra variable that is ignored.
  const std::string tec = R"(# two zones, 2-D, no intensities
TITLE = "hand written"
VARIABLES = "X_M" "y_m" "p_Pa" "w_over_V" "u_over_V" v_over_V
ZONE T="a", I=2, J=2, F=BLOCK
AUXDATA spot="2"
AUXDATA direction_deg="90"
0 1 0 1
-1 -1 1 1
101325 101325 101325 101325
0.1D+00 2.0d-1 0.3 0.4
-1 -0.9 -0.8 -0.7
0 0 0 0.05
ZONE T="b", I=2, J=2, DATAPACKING=POINT
AUXDATA spot="2"
AUXDATA direction_deg="0"
0 -1 0 0.0 -1.0 0.0
1 -1 0 0.0 -1.0 0.0
0 1 0 0.0 -1.0 0.0
1 1 0 0.0 -0.5 0.0
)";
  const std::string csv = R"(spot,direction_deg,x_m,y_m,u_over_V,v_over_V,w_over_V
2,90,0,-1,-1,0,0.1
2,90,1,-1,-0.9,0,0.2
2,90,0,1,-0.8,0,0.3
2,90,1,1,-0.7,0.05,0.4
2,0,0,-1,-1,0,0
2,0,1,-1,-1,0,0
2,0,0,1,-1,0,0
2,0,1,1,-0.5,0,0
)";
  expect_same(read_airwake_file(temp_file("hand.dat", tec)),
              read_airwake_file(temp_file("hand.csv", csv)));
}

std::string error_of(const std::string& name, const std::string& text) {
  const fs::path p = temp_file(name, text);
  try {
    (void)read_airwake_file(p);
  } catch (const InputError& e) {
    EXPECT_EQ(e.issues().at(0).file, p.string());
    return e.issues().at(0).pointer + ": " + e.issues().at(0).message;
  }
  ADD_FAILURE() << "no InputError for " << name;
  return "";
}

TEST(AirwakeFiles, BadFilesNameFileAndLine) {
  const std::string head = "# c\nspot,direction_deg,x_m,y_m,u_over_V,v_over_V,w_over_V\n";
  EXPECT_EQ(
      error_of("missing.csv", head + "1,0,0,0,1,0,0\n1,0,1,0,1,0,0\n1,0,0,1,1,0,0\n").substr(0, 7),
      "line 3:");  // 3 nodes cannot fill a 2 x 2 grid
  EXPECT_NE(
      error_of("dup.csv", head + "1,0,0,0,1,0,0\n1,0,1,0,1,0,0\n1,0,0,1,1,0,0\n1,0,0,0,1,0,0\n")
          .find("line 6: spot 1, direction 0 deg: node (0, 0, 0) given twice (first at line 3)"),
      std::string::npos);
  EXPECT_NE(error_of("dir.csv", head + "1,360,0,0,1,0,0\n").find("line 3: direction_deg"),
            std::string::npos);
  EXPECT_NE(error_of("col.csv", "spot,direction_deg,x_m,u_over_V,v_over_V,w_over_V\n1,0,0,1,0,0\n")
                .find("missing column \"y_m\""),
            std::string::npos);
  EXPECT_NE(error_of("short.dat",
                     "VARIABLES = x_m y_m u_over_V v_over_V w_over_V\nZONE I=2, J=1\n"
                     "AUXDATA spot=\"1\"\nAUXDATA direction_deg=\"0\"\n0 0 1 0 0\n1 0 1\n")
                .find("line 6: zone needs 10 values"),
            std::string::npos);
  EXPECT_NE(
      error_of("aux.dat", "VARIABLES = x_m y_m u_over_V v_over_V w_over_V\nZONE I=1\n0 0 1 0 0\n")
          .find("line 2: zone needs AUXDATA"),
      std::string::npos);
  EXPECT_NE(error_of("fe.dat",
                     "VARIABLES = x_m y_m u_over_V v_over_V w_over_V\nZONE N=3, E=1, "
                     "ZONETYPE=FETRIANGLE\n")
                .find("finite-element"),
            std::string::npos);
  EXPECT_NE(error_of("ext.xyz", "whatever").find("unknown airwake file type"), std::string::npos);
}

/// The message of the InputError that parsing `text` must raise ("" and a failure if none).
template <class Parse>
std::string parse_error(Parse parse, const std::string& text) {
  try {
    (void)parse(text, "fuzz");
  } catch (const InputError& e) {
    return e.issues().at(0).pointer + ": " + e.issues().at(0).message;
  }
  ADD_FAILURE() << "no InputError for:\n" << text;
  return "";
}

// Inputs found by the fuzz harnesses (docs/validation/fuzzing.md): each hung,
// read past the end, allocated without bound or converted an out-of-range
// double to an integer (undefined) before the fix.
TEST(AirwakeFiles, FuzzFindingsAreClearErrors) {
  const std::string vars = "VARIABLES = \"x_m\" \"y_m\" \"u_over_V\" \"v_over_V\" \"w_over_V\"\n";
  const std::string aux = "AUXDATA spot=\"1\"\nAUXDATA direction_deg=\"0\"\n";
  // A stray ")": the tokenizer made empty words forever (hang, then out of memory).
  EXPECT_EQ(parse_error(parse_airwake_tecplot, vars + "ZONE I=1 )\n"), "line 2: unbalanced \")\"");
  // AUXDATA name = at the end of the file: read one token past the end.
  EXPECT_EQ(parse_error(parse_airwake_tecplot, vars + "ZONE I=2 AUXDATA spot ="),
            "line 2: missing value of AUXDATA spot");
  // 4e9 x 4e9 nodes: the size overflowed and the reader tried to allocate it.
  EXPECT_NE(parse_error(parse_airwake_tecplot,
                        vars + "ZONE I=4000000000, J=4000000000\n" + aux + "1 2 3 4 5\n")
                .find("is more than the values in the rest of the file"),
            std::string::npos);
  EXPECT_NE(parse_error(parse_airwake_tecplot, vars + "ZONE I=3, J=3\n" + aux + "1 2 3 4 5\n")
                .find("zone needs 3 x 3 x 1 nodes, more than the 5 values left in the file"),
            std::string::npos);
  // I = 1e300: converted to size_t (undefined behaviour).
  EXPECT_NE(parse_error(parse_airwake_tecplot, vars + "ZONE I=1e300\n" + aux + "1 2 3 4 5\n")
                .find("I = 1e300 is more than the values"),
            std::string::npos);
  // spot = 1e12: converted to int (undefined behaviour), in both readers.
  EXPECT_EQ(parse_error(parse_airwake_tecplot,
                        vars + "ZONE I=1\nAUXDATA spot=\"1e12\"\nAUXDATA direction_deg=\"0\"\n"
                               "1 2 3 4 5\n"),
            "line 2: AUXDATA spot must be an integer >= 1, got \"1e12\"");
  EXPECT_EQ(
      parse_error(parse_airwake_csv,
                  "spot,direction_deg,x_m,y_m,u_over_V,v_over_V,w_over_V\n1e12,0,0,0,1,1,1\n"),
      "line 2: spot must be an integer >= 1");
}

}  // namespace
}  // namespace bladesail::environment
