// Gridded airwake data: mean velocities (and optionally turbulence
// intensities) over the deck, from CFD or wind-tunnel surveys, per landing
// spot and wind-over-deck (WOD) direction.
//
// Data layout (one record per grid node; docs/file-formats.md):
//  * coordinates x_m, y_m, z_m in the ship frame S (x forward, y port, z up,
//    metres from the data's deck reference point; z above the deck). z_m may
//    be absent: a 2-D grid at rotor height, the values then hold for every z;
//  * u_over_V, v_over_V, w_over_V: the mean air velocity relative to the ship,
//    S components, divided by the WOD speed V (so the data scale with V);
//  * optional intensity_long, intensity_lat, intensity_vert: standard
//    deviations / V of the fluctuations along the wind axes (longitudinal =
//    where the free stream goes, lateral = 90° to its left, vertical = up);
//  * grouped by `spot` (integer >= 1) and `direction_deg` (where the wind
//    comes from, clockwise from the bow). Each (spot, direction) group must
//    fill a rectilinear grid: every combination of its distinct x, y, z
//    values exactly once. All directions of one spot share one grid.
// Two readers: CSV (columns as named above, any order) and Tecplot ASCII
// ORDERED zones, POINT or BLOCK packing, one zone per (spot, direction) given
// by AUXDATA spot="…" and AUXDATA direction_deg="…" in the zone header, with
// the same variable names. A Tecplot file and a CSV holding the same records
// give identical data sets.
//
// Interpolation: trilinear in space (bilinear for 2-D grids); linear in
// direction between the two nearest directions of the spot, periodically
// across 360°. Out of grid: `kClamp` holds the boundary value along each axis
// that is exceeded (documented default); `kError` throws InputError naming the
// file and the point.
// Immutable after construction; sampling is thread-safe and allocation-free.
#pragma once

#include <array>
#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/error.hpp"
#include "core/input_file.hpp"

namespace bladesail::environment {

enum class OutOfGrid { kClamp, kError };

/// Values at one node: u, v, w over V (ship axes), then the three intensities.
using NodeValues = std::array<double, 6>;

/// One rectilinear grid of node values (one spot, one direction).
class AirwakeGrid {
 public:
  AirwakeGrid() = default;
  /// Axes strictly increasing (z may have one value: 2-D); values indexed
  /// (k·ny + j)·nx + i.
  AirwakeGrid(std::vector<double> x, std::vector<double> y, std::vector<double> z,
              std::vector<NodeValues> values);

  struct Sample {
    Eigen::Vector3d velocity_over_V;  ///< Ship axes.
    Eigen::Vector3d intensity;        ///< Wind axes (long, lat, vert), σ/V.
  };
  /// Interpolated values at the point p (ship frame, m). `label` names the
  /// data in the error thrown for a point outside the grid with kError.
  Sample sample(const Eigen::Vector3d& p, OutOfGrid mode, const std::string& label) const;
  /// sample(p, mode, label).velocity_over_V alone (bit for bit), half the work.
  Eigen::Vector3d sample_velocity(const Eigen::Vector3d& p, OutOfGrid mode,
                                  const std::string& label) const;
  bool contains(const Eigen::Vector3d& p) const;
  bool same_nodes(const AirwakeGrid& other) const;
  /// (1 − w)·a + w·b node by node; the grids must have the same nodes.
  static AirwakeGrid blend(const AirwakeGrid& a, const AirwakeGrid& b, double w);

  const std::vector<double>& x() const { return x_; }
  const std::vector<double>& y() const { return y_; }
  const std::vector<double>& z() const { return z_; }
  const std::vector<NodeValues>& values() const { return values_; }
  const NodeValues& at(std::size_t i, std::size_t j, std::size_t k) const {
    return values_[(k * y_.size() + j) * x_.size() + i];
  }

 private:
  /// Interpolates the first `Count` node values at p (after the out-of-grid check).
  template <std::size_t Count>
  std::array<double, Count> interpolate(const Eigen::Vector3d& p, OutOfGrid mode,
                                        const std::string& label) const;

  std::vector<double> x_, y_, z_;
  std::vector<NodeValues> values_;
  /// Nodes per metre of each equally spaced axis (O(1) look-up), 0 otherwise.
  std::array<double, 3> nodes_per_m_{0.0, 0.0, 0.0};
  /// 1 / (segment length) of each axis (a multiplication instead of a division).
  std::array<std::vector<double>, 3> per_segment_;
};

/// Every grid of one data file.
struct AirwakeDataSet {
  struct Entry {
    int spot = 1;
    double direction_deg = 0.0;  ///< In [0, 360).
    AirwakeGrid grid;
  };
  std::string label;                  ///< The file, for messages.
  bool three_dimensional = false;     ///< z_m given.
  bool has_intensities = false;       ///< intensity_* given.
  std::vector<Entry> entries;         ///< Sorted by spot, then direction.
  std::vector<std::string> comments;  ///< Header/provenance lines.
  SourceFile source;                  ///< The file read (empty path if parsed from text).

  std::vector<int> spots() const;
  std::vector<double> directions(int spot) const;
  /// The grid of `spot` for a wind from `direction_deg`, interpolated linearly
  /// between the two nearest directions (periodic). Throws InputError (label,
  /// `pointer`) if the spot is absent, or if it has a single direction and
  /// `direction_deg` is not it.
  AirwakeGrid for_direction(int spot, double direction_deg, const std::string& pointer = "") const;
};

/// One record (one node of one grid) as read from a file, with its line.
struct AirwakeRecord {
  int spot = 1;
  double direction_deg = 0.0;
  double x = 0.0, y = 0.0, z = 0.0;
  NodeValues values{};
  std::size_t line = 0;
};

/// Groups records into grids and checks the layout (InputError with file and line).
AirwakeDataSet build_data_set(const std::vector<AirwakeRecord>& records, const std::string& label,
                              bool three_dimensional, bool has_intensities,
                              std::vector<std::string> comments = {});

/// The file read, then parse_airwake_csv().
AirwakeDataSet read_airwake_csv(const std::filesystem::path& file);
/// Parses CSV text; `label` names the source in messages.
AirwakeDataSet parse_airwake_csv(const std::string& text, const std::string& label);
/// The file read, then parse_airwake_tecplot().
AirwakeDataSet read_airwake_tecplot(const std::filesystem::path& file);
/// Parses Tecplot text; `label` names the source in messages.
AirwakeDataSet parse_airwake_tecplot(const std::string& text, const std::string& label);
/// By extension: .csv is CSV; .dat, .tec, .plt and .txt are Tecplot ASCII.
AirwakeDataSet read_airwake_file(const std::filesystem::path& file);
/// The checks of read_airwake_file, appending issues (for `bladesail validate`).
void check_airwake_file(const std::filesystem::path& file, std::vector<InputIssue>& issues);

/// Writers (used by the illustrative data generator and the tests). Comment
/// lines are written first, each prefixed with '#'.
void write_airwake_csv(const AirwakeDataSet& data, std::ostream& out);
enum class TecplotPacking { kPoint, kBlock };
void write_airwake_tecplot(const AirwakeDataSet& data, std::ostream& out, TecplotPacking packing);

}  // namespace bladesail::environment
