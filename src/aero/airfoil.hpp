// Airfoil section data: 360° static tables, Leishman–Beddoes constants and an
// optional deployed-spoiler table, read from an airfoil descriptor (kind "airfoil").
//
// Conventions
//  * Angle of attack α in radians inside the code, wrapped to (−π, π]; tables are
//    in degrees over exactly −180..180 with equal values at both ends.
//  * cl ⊥ relative wind, cd along it, cm about the quarter chord (measured from
//    the geometric leading edge at every α, also in reverse flow), positive nose up.
//  * Normal/chordwise coefficients: cn = cl cos α + cd sin α (normal to the chord,
//    positive towards the upper surface), cc = cl sin α − cd cos α (along the chord,
//    positive towards the leading edge).
//  * Interpolation is linear in α and periodic: exact at the nodes, continuous
//    through ±180°.
//  * Spoiler: coefficients = (1 − s)·clean + s·spoiler, s ∈ [0, 1] the deployment
//    fraction; s = 0 returns the clean values bit for bit.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/input_file.hpp"
#include "core/schema.hpp"

namespace bladesail::aero {

/// Static coefficients at one angle of attack.
struct Coefficients {
  double cl = 0.0, cd = 0.0, cm = 0.0;
  double cn(double alpha_rad) const;  ///< Normal force coefficient.
  double cc(double alpha_rad) const;  ///< Chord force coefficient (towards the LE).
};

/// One periodic 360° table of cl, cd, cm against α.
class AirfoilTable {
 public:
  AirfoilTable() = default;
  /// Nodes in degrees, strictly increasing, first −180 and last +180, values equal
  /// at both ends. Throws InputError naming `label` otherwise.
  AirfoilTable(std::vector<double> alpha_deg, std::vector<double> cl, std::vector<double> cd,
               std::vector<double> cm, const std::string& label);
  /// Reads a CSV with columns alpha_deg, cl, cd, cm (see core/csv_table.hpp):
  /// the file read, then parse_csv().
  static AirfoilTable read_csv(const std::filesystem::path& file);
  /// Parses CSV text; `label` names the source in messages.
  static AirfoilTable parse_csv(const std::string& text, const std::string& label);

  Coefficients at(double alpha_rad) const;  ///< Any α (wrapped).
  const std::vector<double>& alpha_deg() const { return alpha_deg_; }
  bool empty() const { return alpha_deg_.empty(); }

  /// Segment i (nodes i, i + 1) and weight t of an angle in degrees: i is the
  /// last node at or below the angle, at most the last segment. O(1): a
  /// uniform cell index gives the segment to within a step.
  struct Bracket {
    std::size_t i = 0;
    double t = 0.0;
  };
  Bracket bracket_deg(double alpha_deg) const;
  Coefficients at(const Bracket& b) const;  ///< Linear interpolation in segment b.i.
  /// Smallest cd of the table (at its nodes, hence over all α: the table is linear between them).
  double min_cd() const;

 private:
  /// One segment with its differences precomputed (one cache line).
  struct Segment {
    double alpha_deg, per_deg;  ///< Left node and 1 / width.
    double cl, cd, cm, dcl, dcd, dcm;
  };
  void build_index();

  std::vector<double> alpha_deg_, cl_, cd_, cm_;
  std::vector<Segment> segments_;
  std::vector<std::uint32_t> cell_segment_;  ///< Segment holding the left end of each cell.
  double cells_per_deg_ = 0.0;
};

/// Leishman–Beddoes constants (time constants in semichords, s = 2Ut/c).
/// NACA 0012 defaults: Leishman & Crouse 1989 (AIAA 89-1319) at M = 0.3, as
/// tabulated in shared/reference/model-notes.md.
struct LbConstants {
  double cn_alpha_per_rad = 0.0;               ///< Normal force slope; 0 = fitted from the table.
  double alpha0_rad = 0.0;                     ///< Zero-lift angle (from the table unless given).
  double cn1 = 1.45;                           ///< Critical lagged normal force for LE separation.
  double t_p = 1.7;                            ///< Pressure lag.
  double t_f = 3.0;                            ///< Boundary-layer (separation point) lag.
  double t_v = 6.0;                            ///< Vortex lift decay.
  double t_vl = 7.0;                           ///< Vortex travel time over the chord.
  double k0 = 0.0025, k1 = -0.135, k2 = 0.04;  ///< Centre-of-pressure law.
  double eta = 0.965;                          ///< Chord force recovery factor.
  /// Compressible attached-flow indicial constants (used at M >= mach_compressible).
  double a1 = 0.3, b1 = 0.14, a2 = 0.7, b2 = 0.53;
  /// Incompressible (R.T. Jones Wagner) constants (used at M <= mach_incompressible).
  double a1_inc = 0.165, b1_inc = 0.0455, a2_inc = 0.335, b2_inc = 0.3;
  double mach_incompressible = 0.1, mach_compressible = 0.3;
};

/// An airfoil: immutable, shared read-only.
class Airfoil {
 public:
  Airfoil(std::string name, AirfoilTable clean, std::optional<AirfoilTable> spoiler, LbConstants lb,
          bool fit_cn_alpha, bool fit_alpha0);

  const std::string& name() const { return name_; }
  /// Clean (s = 0) or blended coefficients; s is clamped to [0, 1]. With no
  /// spoiler table, s is ignored.
  Coefficients at(double alpha_rad, double spoiler_fraction = 0.0) const;
  bool has_spoiler() const { return spoiler_.has_value(); }
  const AirfoilTable& clean() const { return clean_; }
  const LbConstants& lb() const { return lb_; }
  /// Friction (viscous, attached-flow) part of the drag coefficient: the clean
  /// table's minimum cd, at least 0. In yawed flow it acts along the total
  /// velocity; the rest of cd is pressure drag, acting in the plane normal to
  /// the span (cross-flow principle; aero/section.hpp, docs/theory/aero.md §3).
  double friction_cd() const { return friction_cd_; }

  /// Provenance: the files it was read from (descriptor, tables) and its
  /// completed descriptor; empty when built in memory.
  std::vector<SourceFile> source_files;
  nlohmann::json document;
  /// Highest Mach number the tables hold for (descriptor key max_mach); unset: unknown.
  std::optional<double> max_mach;

 private:
  std::string name_;
  AirfoilTable clean_;
  std::optional<AirfoilTable> spoiler_;
  bool spoiler_same_nodes_ = false;  ///< One bracket serves both tables.
  LbConstants lb_;
  double friction_cd_ = 0.0;
};

/// The schema of kind "airfoil".
const schema::Node& airfoil_schema();

/// Builds from a completed descriptor; `base_dir` resolves the table paths.
Airfoil airfoil_from_json(const nlohmann::json& completed, const std::filesystem::path& base_dir,
                          const std::string& label);

/// Reads, validates and builds an airfoil descriptor; throws InputError.
Airfoil load_airfoil(const std::filesystem::path& file);

/// Wraps an angle to (−π, π].
double wrap_angle(double rad);

}  // namespace bladesail::aero
