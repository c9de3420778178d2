// One blade's transient equations in full finite element space:
//   M q̈ = −(K0 + Ω²K2) q + F_Coriolis(q, q̇, Ω) + F_loads(t, q, q̇) + F_hinge(q, q̇)
// with F_loads from BladeLoads and F_hinge the stops and dampers at the flap
// and lag hinge dofs (HubElements). The tangent factorized for Newton is
// S = c_m M + c_q (K0 + Ω²K2 + K_stops) + c_v C_dampers (the Coriolis and
// aerodynamic tangents are left to the iterations), with KLU (SuiteSparse)
// re-using its symbolic analysis. Events: the stop clearances.
#pragma once

#include <memory>

#include "dynamics/blade_system.hpp"

namespace bladesail::dynamics {

class FeBladeSystem : public BladeSystem {
 public:
  explicit FeBladeSystem(const BladeCase& c);
  ~FeBladeSystem() override;

  Eigen::Index size() const override { return case_.model.size(); }
  void mass_times(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& a,
                  Eigen::VectorXd& out) const override;
  void force(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
             Eigen::VectorXd& out) const override;
  void solve_mass(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& rhs,
                  Eigen::VectorXd& out) override;
  void factor_tangent(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v, double c_m,
                      double c_v, double c_q) override;
  void solve_tangent(const Eigen::VectorXd& rhs, Eigen::VectorXd& out) override;

  int event_count() const override { return hub_.stop_count(); }
  double event(int i, double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v) const override;
  bool cross_event(int i, MotionState& s) override;
  double displacement_error(const Eigen::VectorXd& dq) const override {
    return case_.model.deflection_measure(dq);
  }
  bool begin_step(MotionState& s) override;
  void accept(const MotionState& s) override;

  BladeSample sample(const MotionState& s) const override { return hub_.sample(s.t, s.q, s.v); }
  double aero_torque_at(const MotionState& s) override;
  double lag_momentum(const MotionState& s) const override { return lag_row_.dot(s.v); }
  const StopImpacts& impacts() const override { return hub_.impacts(); }
  void physical(const MotionState& s, Eigen::VectorXd& q, Eigen::VectorXd& v) const override {
    q = s.q;
    v = s.v;
  }

 private:
  const BladeCase& case_;
  mutable BladeLoads loads_;
  HubElements hub_;
  Eigen::VectorXd lag_row_;  // ℓ (shaft_torque.hpp).
  struct Solvers;
  std::unique_ptr<Solvers> solvers_;
};

}  // namespace bladesail::dynamics
