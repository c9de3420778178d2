// Stops, stop engagement (retraction hysteresis) and hinge dampers as pure functions.
#include "structure/hinge_elements.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace bladesail::structure {
namespace {

rotor::Stop droop() {
  rotor::Stop s;
  s.angle_rad = -0.02;
  s.stiffness_N_m_per_rad = 1e6;
  s.damping_N_m_s_per_rad = 100.0;
  s.retract_above = 0.5;
  s.reengage_below = 0.4;
  return s;
}

TEST(Stop, LinearSpringBeyondTheStopOnly) {
  const rotor::Stop s = droop();
  EXPECT_EQ(stop_moment(s, StopSide::kLower, {-0.01, 0.0}).moment_N_m, 0.0);
  const HingeMoment m = stop_moment(s, StopSide::kLower, {-0.03, 0.0});
  EXPECT_NEAR(m.moment_N_m, 1e6 * 0.01, 1e-6);
  EXPECT_EQ(m.d_angle_N_m_per_rad, -1e6);
  // Moving into the stop the damper adds; it never pulls the blade on to it.
  EXPECT_NEAR(stop_moment(s, StopSide::kLower, {-0.03, -1.0}).moment_N_m, 1e4 + 100.0, 1e-9);
  EXPECT_EQ(stop_moment(s, StopSide::kLower, {-0.02000001, 10.0}).moment_N_m, 0.0);
  // Upper stop mirrors it.
  rotor::Stop up = s;
  up.angle_rad = 0.05;
  EXPECT_NEAR(stop_moment(up, StopSide::kUpper, {0.06, 0.0}).moment_N_m, -1e4, 1e-9);
}

TEST(Stop, RetractsAboveAndReengagesBelowWithHysteresis) {
  const rotor::Stop s = droop();
  EXPECT_TRUE(stop_engaged(s, 0.45, true));
  EXPECT_FALSE(stop_engaged(s, 0.51, true));
  EXPECT_FALSE(stop_engaged(s, 0.45, false));  // run-down, not yet below 40 %
  EXPECT_TRUE(stop_engaged(s, 0.39, false));
  rotor::Stop fixed = s;
  fixed.retract_above.reset();
  EXPECT_TRUE(stop_engaged(fixed, 1.0, false));
}

TEST(HingeMoments, FlapDamperOnlyInItsSpeedBand) {
  rotor::Hub hub;
  hub.flap_damper = rotor::FlapDamper{500.0, 0.6};
  hub.stops.droop = droop();
  const StopEngagement engaged = update_engagement(hub.stops, 0.3, {});
  EXPECT_TRUE(engaged.droop);
  EXPECT_FALSE(engaged.flap);  // no flap stop defined
  EXPECT_NEAR(flap_hinge_moment(hub, engaged, 0.3, {0.0, 2.0}).moment_N_m, -1000.0, 1e-9);
  EXPECT_EQ(flap_hinge_moment(hub, engaged, 0.7, {0.0, 2.0}).moment_N_m, 0.0);
  hub.lag_damping_N_m_s_per_rad = 3000.0;
  const HingeMoment lag = lag_hinge_moment(hub, engaged, {0.0, -0.1});
  EXPECT_NEAR(lag.moment_N_m, 300.0, 1e-9);
  EXPECT_EQ(lag.d_rate_N_m_s_per_rad, -3000.0);
}

TEST(HingeMoments, ElastomericDamperMomentAndTangent) {
  const rotor::ElastomericDamper d{2.0e4, -1.5e4, 800.0, 50.0};
  const HingeState z{0.12, -0.7};
  const HingeMoment m = elastomeric_moment(d, z);
  EXPECT_NEAR(
      m.moment_N_m,
      -(2.0e4 * 0.12 - 1.5e4 * std::pow(0.12, 3)) - (800.0 * -0.7 + 50.0 * std::pow(-0.7, 3)),
      1e-9);
  // The tangent is the derivative of the moment (central differences, O(δ²)).
  const double h = 1e-6;
  const auto at = [&](double a, double r) { return elastomeric_moment(d, {a, r}).moment_N_m; };
  EXPECT_NEAR(m.d_angle_N_m_per_rad, (at(0.12 + h, -0.7) - at(0.12 - h, -0.7)) / (2 * h), 1e-4);
  EXPECT_NEAR(m.d_rate_N_m_s_per_rad, (at(0.12, -0.7 + h) - at(0.12, -0.7 - h)) / (2 * h), 1e-4);
  // It adds to the viscous lag damper at the lag hinge.
  rotor::Hub hub;
  hub.lag_damping_N_m_s_per_rad = 100.0;
  hub.elastomeric_lag_damper = d;
  EXPECT_NEAR(lag_hinge_moment(hub, {}, z).moment_N_m, m.moment_N_m + 70.0, 1e-9);
}

}  // namespace
}  // namespace bladesail::structure
