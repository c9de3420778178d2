// External loads on one blade at one instant, in the BladeModel dof space:
// aerodynamics at the blade's Gauss points (quasi-steady, 360° tables), gravity
// and the deck-motion inertia, the rotor-acceleration (Ω̇) and centrifugal
// load vectors. Everything here is a pure function of (t, q, q̇) and the
// immutable case data, so the same code serves the full FE and the modal spaces.
//
// Section kinematics (docs/theory/transient.md): in the rotating blade frame B
// (x radial out, y lead, z up), the air velocity relative to a section at
// p_B = (r, v, w) is U = V_air,B − Ω ẑ × p_B − (0, v̇, ẇ), with V_air,B from
// ShipEnvironment::air_velocity_blade (deck motion included). With the flap and
// lag slopes w', v' of the elastic axis,
//   U_T = v' U_x − U_y   (from the leading edge to the trailing edge)
//   U_P = w' U_x − U_z   (down through the section)
//   U_R = U_x
// and the pitch is θ = θ₀ + θ₁c cos ψ + θ₁s sin ψ + θ_tw(r) + φ. Aerodynamic
// loads act only outboard of the root cutout. The plunge/pitch accelerations
// of the apparent-mass terms are not fed back (their added mass is ≈ 2 % of
// the blade's); pitch rate is.
//
// Unsteady (Leishman–Beddoes) sections carry states. They are committed at
// the start of each step (accept_states, time t_n) and, for a force evaluation
// at t in the step, integrated from t_n to t with the kinematics linear in
// between (their rates (k(t) − k_n)/(t − t_n), which carry the section
// accelerations) by Heun's rule in sub-steps short enough for the fastest
// state (λ h ≤ 1). A force evaluation therefore sees the states consistent
// with the motion it is given, so the coupling is implicit within each step
// and second order in h, whatever the structural scheme.
#pragma once

#include <memory>
#include <vector>

#include <Eigen/Core>

#include "aero/leishman_beddoes.hpp"
#include "aero/quasi_steady.hpp"
#include "environment/ship_environment.hpp"
#include "operation/operation_loader.hpp"
#include "rotor/rotor.hpp"
#include "structure/blade_model.hpp"

namespace bladesail::dynamics {

/// The immutable data one blade transient reads (all shared read-only).
struct BladeCase {
  const rotor::Rotor& rotor;
  const structure::BladeModel& model;
  const environment::ShipEnvironment& environment;
  const operation::Operation& operation;
  const aero::QuasiSteadyModel* quasi_steady = nullptr;  ///< nullptr: no aerodynamics.
  double density_kg_per_m3 = 1.225;
  double gravity_m_per_s2 = 9.80665;
  double azimuth_offset_rad = 0.0;  ///< Blade k of N: 2πk/N.
  /// Non-null: Leishman–Beddoes sections replace the quasi-steady ones.
  const aero::LeishmanBeddoesModel* unsteady = nullptr;

  bool has_aero() const { return quasi_steady != nullptr || unsteady != nullptr; }
};

/// The quantities that depend on time only.
struct Instant {
  double t_s = 0.0;
  double omega_rad_per_s = 0.0;
  double omega_dot_rad_per_s2 = 0.0;
  double speed_fraction = 0.0;  ///< Ω/Ω₀.
  double psi_rad = 0.0;         ///< This blade's azimuth.
  operation::ControlSettings controls;
  environment::EnvironmentSnapshot snapshot;
  Eigen::Vector3d gravity_blade;  ///< g − a_hub in blade axes (m/s²).
};

Instant instant_at(const BladeCase& c, double t_s);
/// Ω, Ω̇, Ω/Ω₀ and azimuth travelled at t: the rotor-speed part of instant_at
/// alone, for per-step decisions that need no environment snapshot.
operation::RotorSpeedSample rotor_speed_at(const BladeCase& c, double t_s);
/// instant_at without the environment (snapshot, gravity): the rotor speed,
/// azimuth and controls, all the hinge elements read.
Instant hinge_instant_at(const BladeCase& c, double t_s);

/// A point of the aerodynamic quadrature: radius, span weight, the span
/// [lo_m, hi_m] it stands for (of length weight_m; the stations' spans tile
/// the aerodynamic span) and, for the full FE space, the BladeModel Gauss
/// point it coincides with.
struct AeroStation {
  double r_m = 0.0;
  double weight_m = 0.0;
  double lo_m = 0.0, hi_m = 0.0;
  int gauss = -1;
};

/// The FE Gauss points outboard of the root cutout (full FE space).
std::vector<AeroStation> gauss_stations(const structure::BladeModel& model,
                                        const rotor::Rotor& rotor);
/// The modal spaces' quadrature of the aerodynamic span, independent of the
/// FE mesh: two-point Gauss–Legendre on equal panels (fourth order on smooth
/// loads), `count` points (rounded up to even). The spoiler band's ends are
/// panel edges, so the loads are smooth on every panel: the rule keeps its
/// order with a band, and the points move continuously with the band's ends
/// (a study's objective stays continuous in them).
std::vector<AeroStation> strip_stations(const rotor::Rotor& rotor, int count);

/// Motion of the elastic axis at one aerodynamic station.
struct StationMotion {
  structure::SectionDisplacement d;   ///< Displacement and slopes.
  structure::SectionDisplacement dd;  ///< Their rates.
};

class BladeLoads {
 public:
  BladeLoads(const BladeCase& c, std::vector<AeroStation> stations);

  /// f += every load except the structural stiffness, Coriolis and hinge
  /// elements (full FE space). Also records the aerodynamic torque of this blade.
  void add(const Instant& at, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
           Eigen::VectorXd& f);
  /// Torque about the shaft that the air exerts against the rotation (N·m),
  /// from the last add(): positive when it must be overcome by the engine.
  double aero_torque_N_m() const { return torque_; }

  /// The aerodynamic stations: Gauss points outboard of the root cutout.
  int station_count() const { return static_cast<int>(stations_.size()); }
  /// Span the spoiler band covers in the quadrature: Σ coverage · weight (m).
  double spoiled_span_m() const;
  /// Section loads at every station from the stations' motion; returns the
  /// aerodynamic torque (N·m, positive opposing rotation). No allocation.
  double aero_loads(const Instant& at, const std::vector<StationMotion>& motion,
                    std::vector<structure::SectionLoad>& loads) const;

  /// Unsteady sections: commits the states at `at` from the stations' motion
  /// there (the start of the next step). The first call, or one earlier than
  /// the last, sets them in equilibrium with the motion; a later one advances
  /// them as a force evaluation would. No-op for quasi-steady sections.
  void accept_states(const Instant& at, const std::vector<StationMotion>& motion);
  /// The same from the physical displacement and velocity (FE dof space).
  void accept_states(const Instant& at, const Eigen::VectorXd& q, const Eigen::VectorXd& v);

 private:
  struct Station {
    int gauss = 0;  ///< Index into BladeModel::gauss_points().
    double r_m = 0.0, weight_m = 0.0;
    double twist_rad = 0.0;
    /// Fraction of the station's span inside the blade's spoiler band, so the
    /// loads (and a study's objective) vary continuously with the band's ends.
    double spoiler_coverage = 0.0;
    aero::SectionGeometry geometry;
  };
  using LbState = aero::LeishmanBeddoesModel::State;
  /// The committed unsteady states of one station and the kinematics they belong to.
  struct Committed {
    LbState x = LbState::Zero();
    aero::SectionKinematics k;
  };
  /// Per-instant quantities shared by every station.
  struct Frame {
    double cos_psi, sin_psi, pitch0, pitch_rate;
  };
  Frame frame(const Instant& at) const;
  aero::SectionKinematics kinematics(const Instant& at, const Frame& fr, const Station& st,
                                     const StationMotion& m) const;
  /// States at time t from the committed ones, for kinematics k at t.
  LbState states_at(const Committed& c, const aero::SectionKinematics& k, double tau_s,
                    const aero::SectionGeometry& g) const;
  void fill_motion(const Eigen::VectorXd& q, const Eigen::VectorXd& v);

  const BladeCase& case_;
  std::vector<Station> stations_;
  std::vector<Committed> committed_;  // Unsteady sections: one per station.
  double committed_t_s_ = 0.0;
  bool has_committed_ = false;
  double max_decay_per_speed_ = 0.0;  // Bound of the fastest state's rate per (2V/c).
  std::vector<structure::SectionLoad> section_loads_;  // One per Gauss point.
  std::vector<structure::SectionLoad> station_loads_;  // One per station.
  std::vector<StationMotion> motion_;
  double torque_ = 0.0;
};

}  // namespace bladesail::dynamics
