// The interface between the time integrators and a mechanical model.
//
// A model is the second-order system  M(q) q̈ = F(t, q, q̇)  in generalized
// coordinates q (modal amplitudes, or finite element dofs): M is the mass
// matrix and F every other force (elastic, centrifugal, gyroscopic,
// aerodynamic, stops, dampers, gravity) with its sign as a force, so that an
// undamped spring gives F = −K q. The tangent of the residual
// r = M q̈ − F is  S = c_m M + c_v C + c_q K  with C = −∂F/∂q̇ and K = −∂F/∂q;
// the implicit schemes choose c_m, c_v, c_q.
//
// A system object belongs to one simulation (it may cache a factorization),
// so it is not shared between threads; the model data it refers to are.
#pragma once

#include <Eigen/Core>

namespace bladesail::dynamics {

class SecondOrderSystem {
 public:
  virtual ~SecondOrderSystem() = default;

  virtual Eigen::Index size() const = 0;
  /// out = M(q) a.
  virtual void mass_times(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& a,
                          Eigen::VectorXd& out) const = 0;
  /// out = F(t, q, v).
  virtual void force(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                     Eigen::VectorXd& out) const = 0;
  /// out = M(q)⁻¹ rhs (explicit schemes).
  virtual void solve_mass(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& rhs,
                          Eigen::VectorXd& out) = 0;
  /// Forms and factorizes S = c_m M + c_v C + c_q K at (t, q, v).
  virtual void factor_tangent(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                              double c_m, double c_v, double c_q) = 0;
  /// out = S⁻¹ rhs with the last factorization.
  virtual void solve_tangent(const Eigen::VectorXd& rhs, Eigen::VectorXd& out) = 0;
  /// Size of a displacement error dq (in this system's coordinates) in the
  /// model's own measure of accuracy (error-controlled steps, Newton
  /// convergence); negative if the model has none.
  virtual double displacement_error(const Eigen::VectorXd&) const { return -1.0; }
};

/// The state of a second-order system at one instant.
struct MotionState {
  double t = 0.0;
  Eigen::VectorXd q, v, a;  ///< Displacement, velocity, acceleration.
};

}  // namespace bladesail::dynamics
