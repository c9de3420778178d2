// Leishman–Beddoes unsteady section aerodynamics in state-space (ODE) form,
// after Leishman & Beddoes 1989 (JAHS 34(3)) and Leishman & Crouse 1989
// (AIAA 89-1319), written from the published equations (docs/theory/aero.md).
//
// States (all integrate in physical time t, with ds/dt = 2 V/c, V clamped below
// by Options::min_speed_mps so no time scale blows up):
//   x[0], x[1]  attached-flow circulatory lag states (rad): α_E = (1−A1−A2) α + x0 + x1
//   x[2]        lagged circulatory normal force C_N' (pressure lag T_p)
//   x[3]        lagged separation point f'' (boundary-layer lag T_f)
//   x[4]        vortex normal force C_N^v (decay T_v)
//   x[5]        vortex clock τ_v in semichords (runs while |C_N'| > C_N1, held at 3 T_vl)
// Indicial constants blend smoothly with Mach number from R.T. Jones's Wagner
// approximation (M <= mach_incompressible) to Leishman's compressible set
// (M >= mach_compressible), with time scaled by β² = 1 − M². Noncirculatory
// loads blend with the same weight from Theodorsen's incompressible apparent
// mass to the compressible impulsive normal force in its quasi-steady limit
// (no 1/M blow-up, no stiff c/a time constant; see the theory chapter).
//
// Static round trip: the separation point f(α) is the exact inverse of the
// Kirchhoff law on the table's cn, and every separated-flow term is written as
// table value + (dynamic − static) correction, so for steady flow (or k → 0)
// the model returns the 360° table exactly, including stall.
//
// Validity blend: the loads are w·LB + (1 − w)·quasi-steady with
// w = w_speed(V_n) · w_alpha(|α|), both smooth steps (C¹); the states keep
// integrating everywhere (towards the quasi-steady values), so the switch is
// continuous and reversible: reverse flow and near-zero speed are quasi-steady.
// Conventions: aero/section.hpp.
#pragma once

#include <memory>
#include <string>

#include <Eigen/Core>

#include "aero/airfoil.hpp"
#include "aero/quasi_steady.hpp"
#include "aero/section.hpp"

namespace bladesail::aero {

struct LbOptions {
  double min_speed_mps = 1.0;    ///< Below: fully quasi-steady; time scales use max(V, this).
  double full_speed_mps = 3.0;   ///< Above: fully unsteady (speed weight 1).
  double alpha_full_deg = 30.0;  ///< |α| below: fully unsteady (angle weight 1).
  double alpha_off_deg = 40.0;   ///< |α| above: quasi-steady (incl. all reverse flow).
  bool noncirculatory = true;    ///< Add the apparent-mass terms.
  /// Empty if valid, else what is wrong.
  std::string validate() const;
};

class LeishmanBeddoesModel {
 public:
  static constexpr int kStates = 6;
  using State = Eigen::Matrix<double, kStates, 1>;

  using Options = LbOptions;

  /// Throws std::invalid_argument if the options are invalid.
  explicit LeishmanBeddoesModel(std::shared_ptr<const Airfoil> airfoil, Options options = {});

  /// States in equilibrium with the given (steady) kinematics.
  State initial_state(const SectionKinematics& k, const SectionGeometry& g) const;
  /// dx/dt for the given states and kinematics.
  State derivatives(const State& x, const SectionKinematics& k, const SectionGeometry& g) const;
  SectionLoads loads(const State& x, const SectionKinematics& k, const SectionGeometry& g) const;
  /// loads() and derivatives() in one call (the flow is computed once); the
  /// same values as the two separate calls, bit for bit.
  SectionLoads loads_and_derivatives(const State& x, const SectionKinematics& k,
                                     const SectionGeometry& g, State& dx) const;

  /// Separation point f(α) from the clean/blended table (exact Kirchhoff inverse, 0..1).
  double separation_point(double alpha_rad, double spoiler_fraction) const;
  /// Weight of the unsteady model at these kinematics (0..1).
  double unsteady_weight(const SectionFlow& f) const;

  const Airfoil& airfoil() const { return *airfoil_; }
  const Options& options() const { return options_; }

 private:
  struct Indicial {
    double a1, b1, a2, b2;  ///< b already multiplied by β².
  };
  Indicial indicial(double mach) const;
  double rate(const SectionFlow& f, const SectionGeometry& g) const;  ///< ds/dt, 1/s.
  StaticPart unsteady_part(const State& x, const SectionFlow& f, double spoiler) const;
  double alpha_lag(const SectionFlow& f) const;
  /// Separation point from the table's cn at a wrapped angle α (Kirchhoff inverse).
  double separation_from_cn(double cn, double alpha_rad) const;
  State derivatives(const State& x, const SectionFlow& f, const SectionKinematics& k,
                    const SectionGeometry& g) const;
  SectionLoads loads(const State& x, const SectionFlow& f, const FlowTrig& trig,
                     const SectionKinematics& k, const SectionGeometry& g) const;
  /// 0 at M <= mach_incompressible .. 1 at M >= mach_compressible (C¹).
  double compressibility_weight(double mach) const;
  /// Apparent mass (incompressible) blended with the compressible impulsive terms.
  ApparentMass noncirculatory(const SectionFlow& f, const SectionKinematics& k,
                              const SectionGeometry& g) const;

  std::shared_ptr<const Airfoil> airfoil_;
  QuasiSteadyModel qs_;
  Options options_;
};

}  // namespace bladesail::aero
