// Quasi-steady nonlinear section aerodynamics: 360° table coefficients at the
// angle of attack of the circulation point (3/4 chord in forward flow, which
// carries the pitch-rate effect), plus Theodorsen's incompressible apparent-mass
// normal force and moment. No states: the same interface as LeishmanBeddoesModel
// with a zero-size state vector, so the transient solver can swap models.
// Conventions: aero/section.hpp.
#pragma once

#include <memory>

#include <Eigen/Core>

#include "aero/airfoil.hpp"
#include "aero/section.hpp"

namespace bladesail::aero {

struct QuasiSteadyOptions {
  bool noncirculatory = true;  ///< Add the apparent-mass terms.
};

class QuasiSteadyModel {
 public:
  static constexpr int kStates = 0;
  using State = Eigen::Matrix<double, kStates, 1>;

  using Options = QuasiSteadyOptions;

  explicit QuasiSteadyModel(std::shared_ptr<const Airfoil> airfoil, Options options = {});

  State initial_state(const SectionKinematics&, const SectionGeometry&) const { return {}; }
  State derivatives(const State&, const SectionKinematics&, const SectionGeometry&) const {
    return {};
  }
  SectionLoads loads(const State& state, const SectionKinematics& k,
                     const SectionGeometry& g) const;
  /// Loads and (empty) state derivatives in one call, as LeishmanBeddoesModel.
  SectionLoads loads_and_derivatives(const State& state, const SectionKinematics& k,
                                     const SectionGeometry& g, State& dx) const {
    (void)dx;
    return loads(state, k, g);
  }
  /// The static part alone (table values at the circulation point).
  StaticPart static_part(const SectionFlow& f, double spoiler_fraction) const;
  /// The same, resolving cn/cc with the cosines of `trig` (no trigonometric call).
  StaticPart static_part(const SectionFlow& f, const FlowTrig& trig, double spoiler_fraction) const;

  const Airfoil& airfoil() const { return *airfoil_; }

 private:
  std::shared_ptr<const Airfoil> airfoil_;
  Options options_;
};

}  // namespace bladesail::aero
