// What the bundled ILLUSTRATIVE airwake models (frigate_airwake.hpp,
// resupply_airwake.hpp) share: the smooth blending functions their formulas
// are written with, and the sampling of a flow model onto the bundled grid
// layout (11 × 11 nodes 2 m apart centred on each landing spot, at given
// heights above the deck, every `direction_step_deg` of WOD direction),
// values rounded to 4 decimals as the CSV files hold them.
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "environment/airwake_grid.hpp"

namespace bladesail::environment::illustrative {

inline double logistic(double u) { return 1.0 / (1.0 + std::exp(-u)); }

/// 0 below a, 1 above b, smooth (cubic) in between.
inline double smoothstep(double a, double b, double x) {
  const double t = std::clamp((x - a) / (b - a), 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

/// v rounded to 4 decimals (as the bundled files print it), never −0.
inline double round4(double v) {
  const double r = std::round(v * 1e4) / 1e4;
  return r == 0.0 ? 0.0 : r;
}

/// Where a data set samples its model.
struct GridLayout {
  std::vector<Eigen::Vector2d> spots;  ///< Landing spot k + 1 at spots[k] (ship frame, m).
  int direction_step_deg = 30;         ///< Directions 0, step, ..., < 360.
  std::vector<double> heights_m;       ///< Node heights above the deck.
};

/// The flow model: node values at a ship-frame point for a wind from direction_deg.
using FlowModel = std::function<NodeValues(const Eigen::Vector3d& p_ship_m, double direction_deg)>;

/// The data set of `flow` sampled on `layout` (build_data_set with 3-D
/// grids and intensities), its rounded values, `label` and `comments`.
AirwakeDataSet sample_data_set(const GridLayout& layout, const FlowModel& flow,
                               const std::string& label, const std::vector<std::string>& comments);

}  // namespace bladesail::environment::illustrative
