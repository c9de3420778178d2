#include "dynamics/shaft_torque.hpp"

#include <vector>

namespace bladesail::dynamics {

Eigen::VectorXd lag_inertia_row(const structure::BladeModel& model, const rotor::Rotor& rotor) {
  // The virtual work of the lag load m(r)·r per span: Σ_g w_g m r v(r; e_j).
  std::vector<structure::SectionLoad> loads(model.gauss_points().size());
  for (std::size_t g = 0; g < loads.size(); ++g) {
    const double r = model.gauss_points()[g].r_m;
    loads[g].lag_N_per_m = rotor.blade.at(r).mass_kg_per_m * r;
  }
  Eigen::VectorXd row = Eigen::VectorXd::Zero(model.size());
  model.add_section_loads(loads, row);
  return row;
}

double blade_shaft_inertia_kg_m2(const structure::BladeModel& model, const rotor::Rotor& rotor) {
  double inertia = 0.0;
  for (const structure::GaussPoint& g : model.gauss_points()) {
    inertia += g.weight_m * rotor.blade.at(g.r_m).mass_kg_per_m * g.r_m * g.r_m;
  }
  return inertia;
}

}  // namespace bladesail::dynamics
