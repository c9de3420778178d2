// One blade's transient equations in modal space, with optional mode swapping.
//
// State: modal amplitudes p of the active mode set, with q = β_s u + Φ p
// (β_s = 0 in the hinged set). Equations (modal mass I):
//   p̈ = −(K0ₚ + Ω²K2ₚ) p − β_s (K0 u + Ω² K2 u)ₚ + Φᵀ [F_Coriolis + F_loads + F_hinge](q, q̇)
// Hinged only ("modal"): every stop is a stiff spring on its hinge angle.
// Mode swapping ("modal_swapping"): when the blade reaches its droop (or flap)
// stop the state is carried into the cantilevered set held at the stop angle,
// and back when the stop's reaction moment changes sign (the stop would have
// to pull), both by the mass-weighted projection
//   p_new = Φ_newᵀ M (q − β_s,new u),  ṗ_new = Φ_newᵀ M q̇
// which conserves the displacement and drops the hinge rate at contact (the
// impact is perfectly plastic at the hinge: its kinetic energy is lost).
// Lead and lag stops stay stiff springs in both sets.
#pragma once

#include <optional>

#include <Eigen/Dense>

#include "dynamics/blade_system.hpp"
#include "dynamics/modal_basis.hpp"

namespace bladesail::dynamics {

class ModalBladeSystem : public BladeSystem {
 public:
  ModalBladeSystem(const BladeCase& c, const ModalBasis& basis, bool swapping);

  Eigen::Index size() const override { return space().modes.shapes.cols(); }
  void mass_times(double t, const Eigen::VectorXd& p, const Eigen::VectorXd& a,
                  Eigen::VectorXd& out) const override;
  void force(double t, const Eigen::VectorXd& p, const Eigen::VectorXd& pd,
             Eigen::VectorXd& out) const override;
  void solve_mass(double t, const Eigen::VectorXd& p, const Eigen::VectorXd& rhs,
                  Eigen::VectorXd& out) override;
  void factor_tangent(double t, const Eigen::VectorXd& p, const Eigen::VectorXd& pd, double c_m,
                      double c_v, double c_q) override;
  void solve_tangent(const Eigen::VectorXd& rhs, Eigen::VectorXd& out) override;

  int event_count() const override { return hub_.stop_count(); }
  double event(int i, double t, const Eigen::VectorXd& p, const Eigen::VectorXd& pd) const override;
  bool cross_event(int i, MotionState& s) override;
  bool begin_step(MotionState& s) override;
  void accept(const MotionState& s) override;
  /// Into the hinged set, or with mode swapping into the cantilevered set if
  /// the blade rests on its droop (flap) stop and the stop pushes.
  void enter(MotionState& s) override;
  /// √(λmax(K0ₚ + Ω²K2ₚ) + Σ k_stop |φ_hinge|²) over the stops in contact
  /// (a bound by Weyl's inequality; ModalSpace::max_stiffness_eigenvalue),
  /// plus the hinge dampers' Σ c |φ_hinge|² (which bounds the overdamped roots).
  double max_frequency(const MotionState& s) const override;
  double displacement_error(const Eigen::VectorXd& dp) const override;

  BladeSample sample(const MotionState& s) const override;
  double aero_torque_at(const MotionState& s) override;
  double lag_momentum(const MotionState& s) const override {
    return (clamped_ ? lag_row_cantilevered_ : lag_row_hinged_).dot(s.v);
  }
  const StopImpacts& impacts() const override { return hub_.impacts(); }
  void physical(const MotionState& s, Eigen::VectorXd& q, Eigen::VectorXd& v) const override;

  /// The stop the blade is clamped on, if it is in the cantilevered set.
  std::optional<int> clamped_stop() const { return clamped_; }
  long swaps() const { return swaps_; }

 private:
  const ModalSpace& space() const;
  double offset() const;  ///< β_s of the active set.
  /// The modal force at (p, ṗ); also fills the hinge tangent if asked.
  void modal_force(const Instant& at, const Eigen::VectorXd& p, const Eigen::VectorXd& pd,
                   Eigen::VectorXd& out, HingeTangent* tangent) const;
  /// Fills motion_ (the aerodynamic stations' displacement and rates) from (p, ṗ).
  void station_motion(const Eigen::VectorXd& p, const Eigen::VectorXd& pd) const;
  /// Puts the hinge angles and rates into the full-space scratch q_, v_ (and
  /// clears f_ there): the hinge elements read only those entries.
  void load_hinge_entries(const Eigen::VectorXd& p, const Eigen::VectorXd& pd) const;
  /// Hinge angle and rate of a hinge dof (with the stop offset).
  /// The active space's mode-shape row at hinge dof `dof`.
  const Eigen::VectorXd& hinge_row(int dof) const;
  structure::HingeState hinge_state(int dof, const Eigen::VectorXd& p,
                                    const Eigen::VectorXd& pd) const;
  /// Moment the clamp exerts on the blade at the flap hinge (positive up).
  double reaction(double t, const Eigen::VectorXd& p, const Eigen::VectorXd& pd) const;
  void swap_to(std::optional<int> stop, MotionState& s);
  /// Maps the physical state (q, q̇) into the set of `stop` (nullopt: hinged)
  /// by the mass-weighted projection.
  void project(std::optional<int> stop, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
               MotionState& s);

  const BladeCase& case_;
  const ModalBasis& basis_;
  bool swapping_;
  mutable BladeLoads loads_;  // On the modal aerodynamic strips.
  HubElements hub_;
  Eigen::VectorXd lag_row_hinged_, lag_row_cantilevered_;  // Φᵀ ℓ of each set.
  std::optional<int> clamped_;  ///< Index of the stop (hub_) the blade rests on.
  long swaps_ = 0;
  // The tangent is symmetric, and positive definite unless a softening
  // hinge element outweighs the mass and stiffness: Cholesky, with LU for
  // that case. `factored_` holds what the factorization was formed from, so
  // a Newton iteration whose hinge tangent did not change reuses it (the
  // same matrix).
  Eigen::LLT<Eigen::MatrixXd> llt_;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
  bool use_lu_ = false;
  struct Factored {
    const ModalSpace* space = nullptr;
    double t = 0.0, c_m = 0.0, c_v = 0.0, c_q = 0.0;
    HingeTangent hinge;
  };
  std::optional<Factored> factored_;
  mutable Eigen::VectorXd q_, v_, f_;          // Full-space scratch (hinge dofs only).
  mutable std::vector<StationMotion> motion_;  // Per aerodynamic station.
  mutable std::vector<structure::SectionLoad> station_loads_;
  mutable Eigen::VectorXd station_values_, station_rates_, load_values_, coriolis_;
  mutable Eigen::VectorXd kron_;  // ṗ ⊗ p of the Coriolis product.
  Eigen::MatrixXd tangent_;       // factor_tangent's workspace.
};

}  // namespace bladesail::dynamics
