// What a blade demands of the rotor shaft besides its aerodynamic drag, for
// the torque-driven rotor speed (docs/theory/transient.md).
//
// About the shaft, a blade's angular momentum is, to the order of the
// structural model (linear lag displacement v, lead positive),
//   H = Ω I_b + ∫ m r v̇ dr,   I_b = ∫ m r² dr
// over the elastic blade (hub parts inboard of it belong to the drivetrain).
// So the hub supplies dH/dt − Q_air = Ω̇ I_b + ∫ m r v̈ dr − Q_air: the rigid
// inertia, which the drivetrain carries on its left-hand side, and the
// lag-inertia torque ∫ m r v̈ dr = ℓᵀ q̈, which it feeds back as a load with the
// aerodynamic torque. The Coriolis torque of the radial foreshortening
// (2Ω ∫ m r u̇ dr, second order in the flap deflection) is left out.
#pragma once

#include <Eigen/Core>

#include "rotor/rotor.hpp"
#include "structure/blade_model.hpp"

namespace bladesail::dynamics {

/// ℓ in the BladeModel dof space, with ℓᵀ q̇ = ∫ m r v̇ dr (the lag momentum)
/// and ℓᵀ q̈ = ∫ m r v̈ dr (the lag-inertia torque).
Eigen::VectorXd lag_inertia_row(const structure::BladeModel& model, const rotor::Rotor& rotor);

/// I_b = ∫ m r² dr over the elastic blade (kg·m², one blade).
double blade_shaft_inertia_kg_m2(const structure::BladeModel& model, const rotor::Rotor& rotor);

}  // namespace bladesail::dynamics
