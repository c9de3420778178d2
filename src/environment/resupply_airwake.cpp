#include "environment/resupply_airwake.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "environment/illustrative_airwake.hpp"

namespace bladesail::environment {

namespace {

using illustrative::logistic;
using illustrative::smoothstep;

// Geometry, m (ship frame S).
constexpr double kDeckAft = -22.0;      // stern
constexpr double kDeckHalf = 10.0;      // deck half-width b
constexpr double kHangarHalf = 9.0;     // hangar half-width
constexpr double kHangarHeight = 11.0;  // H

// Feature strengths (fractions of V) and lengths (m); the formulas, with these
// values written in, are in docs/theory/environment.md §2.2. The edge terms
// were set (illustratively, not from data) so that the representative H-46
// engagement exceeds the 18 %R clearance at the seed's incident wind (42 kt
// from 25° starboard) while headwinds hold it: the measured envelope is in
// the same section.
constexpr double kDeficit = 1.15;        // hangar-wake deficit at the face
constexpr double kWakeDescent = 0.45;    // fraction of H the shear layer descends
constexpr double kRoofDownwash = 0.45;   // peak roof downwash
constexpr double kFaceUpflow = 0.10;     // upflow against the hangar face
constexpr double kEdgeUpwash = 1.2;      // windward-edge upwash per |sin θ|^0.5
constexpr double kUpwashExponent = 0.5;  // upwash grows as |sin θ|^0.5
constexpr double kEdgeWidth = 8.0;       // lateral extent of the upwash
constexpr double kEdgeDepth = 20.0;      // height over which the upwash fades
constexpr double kLeeDownwash = 0.60;    // leeward downwash per |sin θ|
constexpr double kLeeDeficit = 0.5;      // leeward separation deficit per |sin θ|
constexpr double kBackground = 0.12;     // background longitudinal intensity

/// The hangar wake seen at (x, y, z) for a wind with cos θ = c, sin θ = s.
struct HangarWake {
  double deficit;    // δ_h, fraction of V
  double w;          // roof downwash + face upflow, fraction of V
  double intensity;  // shear-layer intensity added to the background
};

HangarWake hangar_wake(double x, double y, double z, double c, double s) {
  const double H = kHangarHeight;
  // Trace the point upstream along the wind to the hangar face plane x = 0.
  const double rc = smoothstep(0.1, 0.5, c);  // only winds with a headwind part
  const double lambda = std::max(0.0, -x / std::max(c, 0.15));
  const double y0 = y - lambda * s;
  const double shadow = rc * logistic(kHangarHalf - std::abs(y0)) * logistic(2.0 * -x);
  const double z_wake = H * (1.0 - kWakeDescent * (1.0 - std::exp(-lambda / (1.5 * H))));
  const double below = logistic((z_wake - z) / 1.5);
  const double l = lambda / H;
  const double ground = 1.0 - std::exp(-z / 3.0);  // no flow through the deck
  const double w_roof = -kRoofDownwash * shadow * l * std::exp(1.0 - l) * ground *
                        std::exp(-std::pow((z - 0.6 * H) / (0.6 * H), 2));
  const double w_face = kFaceUpflow * shadow * below * std::exp(-lambda / (0.4 * H));
  const double i_shear =
      0.10 * shadow * std::exp(-std::pow((z - z_wake) / 1.5, 2)) * std::exp(-lambda / (4.0 * H));
  return {kDeficit * shadow * below * std::exp(-lambda / (2.5 * H)), w_roof + w_face, i_shear};
}

/// The deck edges at oblique winds: windward upwash, leeward separation.
struct DeckEdges {
  double deficit;
  double w;
  double intensity;
};

DeckEdges deck_edges(double x, double y, double z, double s) {
  const double a = std::abs(s);
  const double b = kDeckHalf;
  const double eta = b + (s >= 0.0 ? y : -y);  // distance leeward of the windward edge
  const double along = logistic((x - kDeckAft) / 1.5);
  const double w_up = kEdgeUpwash * std::pow(a, kUpwashExponent) * along *
                      std::exp(-std::pow(eta / kEdgeWidth, 2)) * std::exp(-z / kEdgeDepth);
  const double z_sep = 1.0 + 0.3 * std::clamp(eta, 0.0, 2.0 * b);
  const double in_lee = along * logistic(eta / 0.7);
  const double deficit = kLeeDeficit * a * in_lee * logistic((z_sep - z) / 1.0);
  const double w_down = -kLeeDownwash * a * along * logistic((eta - 4.0) / 2.0) *
                        std::exp(-std::max(0.0, eta - 2.0 * b) / 6.0) * std::exp(-z / 12.0);
  const double i_edge = 0.10 * a * in_lee * std::exp(-std::pow((z - z_sep) / 1.2, 2));
  return {deficit, w_up + w_down, i_edge};
}

}  // namespace

NodeValues illustrative_resupply_flow(const Eigen::Vector3d& p, double direction_deg) {
  const double th = direction_deg * std::numbers::pi / 180.0;
  const double c = std::cos(th), s = std::sin(th);
  const double x = p.x(), y = p.y(), z = p.z();
  const double i0 = kBackground;
  if (x > 0.0 && std::abs(y) < kHangarHalf && z < kHangarHeight) {
    return {0, 0, 0, i0, 0.8 * i0, 0.7 * i0};  // inside the hangar block
  }
  const HangarWake hw = hangar_wake(x, y, z, c, s);
  const DeckEdges de = deck_edges(x, y, z, s);
  const double q = std::max(-0.5, 1.0 - hw.deficit - de.deficit);
  const double i_long = i0 + hw.intensity + de.intensity;
  return {-c * q, s * q, hw.w + de.w, i_long, 0.8 * i_long, 0.7 * i_long};
}

Eigen::Vector2d illustrative_resupply_spot(int spot) {
  return spot == 2 ? Eigen::Vector2d(-8.0, 0.0) : Eigen::Vector2d(-11.0, 0.0);
}

AirwakeDataSet illustrative_resupply_airwake() {
  const illustrative::GridLayout layout{
      {illustrative_resupply_spot(1), illustrative_resupply_spot(2)}, 15, {2.0, 4.0, 6.0, 8.0}};
  return illustrative::sample_data_set(
      layout, illustrative_resupply_flow, "illustrative resupply-ship airwake",
      {"ILLUSTRATIVE resupply-ship (AOR-type) airwake - NOT MEASURED, NOT CFD. Generated by",
       "bladesail::environment::illustrative_resupply_airwake() "
       "(src/environment/resupply_airwake.cpp)",
       "from an analytic model of flow features (deep hangar wake deficit, strong roof",
       "downwash over a short deck, strong windward deck-edge upwash at oblique winds,",
       "leeward separation, 12 % background turbulence); see docs/theory/environment.md.",
       "A unit test checks that this file equals the generator's output; regenerate with",
       "BLADESAIL_REGENERATE_DATA=1 unit_environment_tests.",
       "Ship frame: origin on the deck centreline at the hangar face, x forward, y port, z up (m).",
       "Deck x in [-22, 0], half-width 10 m; hangar half-width 9 m, height 11 m.",
       "Spots: 1 (-11, 0) deck centre, 2 (-8, 0) forward. u,v,w_over_V: mean velocity / WOD",
       "speed, ship axes; intensity_*: sigma / WOD speed along the wind axes (longitudinal,",
       "lateral, vertical)."});
}

}  // namespace bladesail::environment
