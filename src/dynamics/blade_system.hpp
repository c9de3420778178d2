// The common face of one blade's transient system, in either space: the
// event-driven SecondOrderSystem plus what the observer needs (the physical
// displacement, the sample, the aerodynamic torque, the impact counters).
#pragma once

#include "dynamics/event_driver.hpp"
#include "dynamics/hub_elements.hpp"

namespace bladesail::dynamics {

class BladeSystem : public EventModel {
 public:
  /// Observed quantities at a state of this system.
  virtual BladeSample sample(const MotionState& s) const = 0;
  /// Aerodynamic torque of this blade at a state (N·m, opposing rotation).
  virtual double aero_torque_at(const MotionState& s) = 0;
  /// Lag momentum ∫ m r v̇ dr of this blade about the shaft at a state
  /// (N·m·s; its rate is the lag-inertia torque, dynamics/shaft_torque.hpp).
  virtual double lag_momentum(const MotionState& s) const = 0;
  virtual const StopImpacts& impacts() const = 0;
  /// `s` holds a state in the BladeModel dof space (an initial condition):
  /// maps it into this system's coordinates.
  virtual void enter(MotionState&) {}
  /// Physical displacement and velocity in the BladeModel dof space.
  virtual void physical(const MotionState& s, Eigen::VectorXd& q, Eigen::VectorXd& v) const = 0;
};

}  // namespace bladesail::dynamics
