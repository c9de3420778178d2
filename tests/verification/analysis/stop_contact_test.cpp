// The stop-contact columns of the history (flap_stop_contact_k,
// lag_stop_contact_k; restraint_contact of a coupled hub) against the hinge
// angles and the stop angles: the stops are stiff springs, so a hinge is in
// contact exactly when it penetrates an engaged stop (clearance < 0).
#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>
#include <string>

#include <gtest/gtest.h>

#include "transient_fixtures.hpp"

namespace bladesail {
namespace {

std::size_t column(const analysis::History& h, const std::string& name) {
  const auto it = std::find(h.columns.begin(), h.columns.end(), name);
  EXPECT_NE(it, h.columns.end()) << name;
  return static_cast<std::size_t>(it - h.columns.begin());
}

/// Hinge angles within this of a stop angle are not compared. A row's
/// contact is the sign of the solver's stop clearance (hub_elements.hpp)
/// interpolated to the row like its hinge angle; the clearance is linear in
/// the angle, so the two agree up to the rounding of interpolating β − β_stop
/// rather than β (~1e-15 deg). A stiff stop spring is in contact exactly
/// while penetrated (clearance < 0), so no wider band is needed.
constexpr double kAngleToleranceDeg = 1e-9;

struct Stop {
  double angle_deg;
  int side;  ///< −1 lower (droop, lag), +1 upper (flap, lead).
};

/// Compares a contact column with the hinge angle against the stops (engaged
/// when `engaged(row)`): returns the rows compared. With `clamps` (modal
/// swapping, where a blade on a flap-hinge stop is clamped exactly at its
/// angle) a row at a stop angle is in contact; without, it is not compared.
template <class Engaged>
int compare(const analysis::History& h, const std::string& contact, const std::string& angle,
            const Stop& lower, const Stop& upper, Engaged engaged, bool clamps = false) {
  const std::size_t c = column(h, contact), a = column(h, angle);
  int compared = 0;
  for (std::size_t i = 0; i < h.rows.size(); ++i) {
    const double beta = h.rows[i][a];
    const bool at_lower = std::abs(beta - lower.angle_deg) < kAngleToleranceDeg;
    const bool at_upper = std::abs(beta - upper.angle_deg) < kAngleToleranceDeg;
    if (((at_lower || at_upper) && !clamps) || !engaged(i).has_value()) continue;
    const bool on = *engaged(i);
    const int expected = on && (beta < lower.angle_deg || at_lower)   ? lower.side
                         : on && (beta > upper.angle_deg || at_upper) ? upper.side
                                                                      : 0;
    EXPECT_EQ(h.rows[i][c], expected)
        << contact << " at t = " << h.rows[i][0] << " s, " << angle << " = " << beta;
    ++compared;
  }
  return compared;
}

/// The bundled H-46 engagement to 14 s (past the flap stops' retraction at
/// 50 %NR, about 11.6 s along the profile) in `space`.
analysis::History h46_engagement(analysis::SolutionSpace space) {
  analysis::LoadedCase lc =
      analysis::load_case(testing::kRoot / "studies/examples/h46_engage_linear.json");
  lc.c.operation.duration_s = 14.0;
  lc.solver.space = space;
  const analysis::Result r = analysis::simulate(lc.rotor, lc.c, lc.solver);
  EXPECT_TRUE(r.ok) << r.failure;
  return r.history;
}

/// Whether the flap stops are engaged at row i of an H-46 run-up: while
/// Ω ≤ 50 %NR. The solver updates the engagement at each step's start, so
/// rows within 0.5 %NR of the retraction speed are left out (nullopt).
std::function<std::optional<bool>(std::size_t)> flap_stops_engaged(const analysis::History& h) {
  const std::size_t speed = column(h, "rotor_speed_pct");
  return [&h, speed](std::size_t i) -> std::optional<bool> {
    const double s = h.rows[i][speed];
    if (std::abs(s - 50.0) < 0.5) return std::nullopt;
    return s < 50.0;
  };
}

TEST(StopContact, TheH46EngagementIsOnAStopExactlyWhereItsHingePenetratesIt) {
  // H-46 stops (data/rotors/h46.json):
  // droop −1°, flap +3° (retract above 50 %NR), lag −12°, lead +5° (fixed).
  const analysis::History h = h46_engagement(analysis::SolutionSpace::kModal);
  ASSERT_FALSE(h.rows.empty());
  const auto flap_engaged = flap_stops_engaged(h);
  const auto always = [](std::size_t) -> std::optional<bool> { return true; };
  int droop_rows = 0, lifted_rows = 0;
  for (int b = 1; b <= 3; ++b) {
    const std::string k = std::to_string(b);
    const int flap = compare(h, "flap_stop_contact_" + k, "flap_hinge_deg_" + k, {-1.0, -1},
                             {3.0, 1}, flap_engaged);
    const int lag =
        compare(h, "lag_stop_contact_" + k, "lag_hinge_deg_" + k, {-12.0, -1}, {5.0, 1}, always);
    // Nearly every row is compared (those left out: within 0.5 %NR of the
    // retraction speed, about 12 of 701).
    EXPECT_GT(flap, static_cast<int>(0.95 * h.rows.size()));
    EXPECT_GT(lag, static_cast<int>(0.99 * h.rows.size()));
    for (const auto& row : h.rows) {
      const double c = row[column(h, "flap_stop_contact_" + k)];
      droop_rows += c == -1.0;
      lifted_rows += c == 0.0;
    }
    // At rest (static start) the blade lies on its droop stop, pressed into
    // the stop spring by its weight.
    EXPECT_EQ(h.rows.front()[column(h, "flap_stop_contact_" + k)], -1.0);
    EXPECT_LT(h.rows.front()[column(h, "flap_hinge_deg_" + k)], -1.0);
  }
  // Both states occur: the blades rest on the droop stops and leave them.
  EXPECT_GT(droop_rows, 0);
  EXPECT_GT(lifted_rows, 0);
  // The contact columns follow the torque, the earlier columns keep their places.
  EXPECT_EQ(h.columns[3 + 8 * 3], "rotor_aero_torque_N_m");
  EXPECT_EQ(h.columns[4 + 8 * 3], "flap_stop_contact_1");
  EXPECT_EQ(h.columns[5 + 8 * 3], "lag_stop_contact_1");
}

TEST(StopContact, InModalSwappingAClampedBladeIsInContact) {
  // The same engagement with mode swapping: a blade on its droop or flap stop
  // is clamped at the stop angle (clearance 0, no penetration), which counts
  // as contact; every row is compared but those at the retraction speed.
  const analysis::History h = h46_engagement(analysis::SolutionSpace::kModalSwapping);
  ASSERT_FALSE(h.rows.empty());
  const auto engaged = flap_stops_engaged(h);
  int clamped = 0;
  for (int b = 1; b <= 3; ++b) {
    const std::string k = std::to_string(b);
    const int flap = compare(h, "flap_stop_contact_" + k, "flap_hinge_deg_" + k, {-1.0, -1},
                             {3.0, 1}, engaged, true);
    EXPECT_GT(flap, static_cast<int>(0.95 * h.rows.size()));
    for (const auto& row : h.rows) clamped += row[column(h, "flap_hinge_deg_" + k)] == -1.0;
  }
  EXPECT_GT(clamped, 0);  // Blades rest clamped on the droop stop.
}

TEST(StopContact, TheTeeteringHubIsOnItsStopsExactlyWhereItsTeeterExceedsThem) {
  // The bundled teetering run-up with its stops moved in from 11.7 to 4 deg,
  // which its swings (to 11.4 deg with the bundled stops) reach: the
  // restraint contact is 1 exactly where |teeter angle| > 4 (its clearance,
  // 4 − |β_T|, is interpolated to the rows as the tilt is).
  analysis::LoadedCase lc =
      analysis::load_case(testing::kRoot / "studies/examples/teetering_model_engage_step.json");
  ASSERT_TRUE(lc.rotor.hub.coupled && lc.rotor.hub.coupled->restraint);
  const double stop_deg = 4.0;
  lc.rotor.hub.coupled->restraint->angle_rad = stop_deg * units::kDegToRad;
  const analysis::Result r = analysis::simulate(lc.rotor, lc.c, lc.solver);
  ASSERT_TRUE(r.ok) << r.failure;
  const analysis::History& h = r.history;
  const std::size_t contact = column(h, "restraint_contact"), teeter = column(h, "teeter_deg");
  EXPECT_EQ(h.columns.back(), "restraint_contact");
  int on = 0, compared = 0;
  for (const auto& row : h.rows) {
    const double beta = std::abs(row[teeter]);
    if (std::abs(beta - stop_deg) < kAngleToleranceDeg) continue;
    EXPECT_EQ(row[contact], beta > stop_deg ? 1.0 : 0.0) << "t = " << row[0] << " s, " << beta;
    on += row[contact] == 1.0;
    ++compared;
  }
  EXPECT_GT(on, 0);  // The stops are reached.
  EXPECT_EQ(compared, static_cast<int>(h.rows.size()));
}

}  // namespace
}  // namespace bladesail
