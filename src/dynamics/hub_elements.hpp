// The hinge elements of one blade as the transient sees them: the stops
// (with their rotor-speed engagement state and impact counters) and the
// dampers at the flap and lag hinge dofs of the BladeModel. Shared by the full
// finite element and the modal systems, which differ only in the space the
// moments are projected into.
//
// Stop clearance: gᵢ = signed distance of the hinge angle from stop i, negative
// in contact (droop: β − β_d, flap: β_f − β, lag: ζ − ζ_lag, lead: ζ_lead − ζ).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "core/units.hpp"
#include "dynamics/blade_loads.hpp"
#include "dynamics/blade_sample.hpp"
#include "structure/hinge_elements.hpp"

namespace bladesail::dynamics {

enum class StopId { kDroop, kFlap, kLead, kLag };

/// Droop and flap stops act on the flap hinge, lead and lag stops on the lag hinge.
inline bool is_flap_stop(StopId id) { return id == StopId::kDroop || id == StopId::kFlap; }

/// Hinge moments and their tangents on the hinge dofs.
struct HingeTangent {
  double k_beta = 0.0, c_beta = 0.0;  ///< −∂M/∂β, −∂M/∂β̇ (flap hinge).
  double k_zeta = 0.0, c_zeta = 0.0;  ///< Lag hinge.
};

class HubElements {
 public:
  explicit HubElements(const BladeCase& c);

  /// f += stop and damper moments at (q, q̇); returns their tangent.
  HingeTangent add_moments(const Instant& at, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                           Eigen::VectorXd& f) const;

  int stop_count() const { return static_cast<int>(stops_.size()); }
  StopId stop_id(int i) const { return stops_[static_cast<std::size_t>(i)].id; }
  const rotor::Stop& stop(int i) const { return *stops_[static_cast<std::size_t>(i)].stop; }
  bool engaged(StopId id) const;
  /// Clearance of stop i at q (1 if the stop is retracted: nothing to cross).
  double clearance(int i, const Eigen::VectorXd& q) const;
  /// An arrival on stop i with the blade velocity v (BladeModel dofs). Its
  /// approach speed is the rate of the blade's rigid rotation about that
  /// hinge, ω = uᵀ M v / uᵀ M u (the angular momentum about the hinge over the
  /// inertia): the motion the stop has to arrest, and the same in every
  /// space, where the hinge dof's own rate also carries the ringing of the
  /// stiff local shapes at the root that each space resolves differently. It
  /// is an impact if the hinge flew at least kImpactFlight away from the stop
  /// since it last touched it and approaches at kImpactRate or faster: a blade resting on a
  /// stop that lifts off by a spring penetration or a rounding error and
  /// settles back (a stiff stop spring in full space, release and re-clamp of
  /// mode swapping whenever the clamp reaction hovers about zero) makes no
  /// impact, so the count means the same in every space. The impact records
  /// the approach speed and the kinetic energy ½ I ω² of the rigid rotation
  /// about that hinge, which the stop must absorb.
  void count_impact(int i, const Eigen::VectorXd& v);
  static constexpr double kImpactRate = 0.05;  ///< rad/s (2.9 deg/s).
  static constexpr double kImpactFlight = units::deg(0.1);
  /// Follows the hinges' flight away from each stop; called at every
  /// accepted state with the hinge entries of q set.
  void observe(const Eigen::VectorXd& q);
  /// Updates engagement for the rotor speed at t; true if any stop changed.
  bool update_engagement(double speed_fraction);

  BladeSample sample(const Eigen::VectorXd& q, const Eigen::VectorXd& v) const;
  /// The sample at time t. At an articulated root the bending moment is the
  /// hinge's (stops, dampers, hinge springs), so the root flap and lag moments
  /// are taken from the hinge elements rather than from the root element's
  /// curvature (which a hinged mode set, free at the hinge, cannot carry).
  BladeSample sample(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v) const;
  /// The hinge part of that sample: sets the root flap and lag moments and
  /// the stop contact of `out` from the hinge elements at (t, q, v), of which only the hinge
  /// entries are read; `f` is scratch of q's size.
  void hinge_root_moments(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                          Eigen::VectorXd& f, BladeSample& out) const;
  /// Sets out's stop clearances (deg) from the stops at q (only its hinge
  /// entries are read); absent and retracted stops keep kNoStop.
  void stop_clearances(const Eigen::VectorXd& q, BladeSample& out) const;
  const StopImpacts& impacts() const { return impacts_; }

 private:
  struct StopRef {
    StopId id;
    const rotor::Stop* stop;
  };
  const BladeCase& case_;
  std::vector<StopRef> stops_;
  structure::StopEngagement engaged_;
  StopImpacts impacts_;
  std::vector<double> flight_;  ///< Largest clearance from stop i since it was last touched.
  double flap_inertia_kg_m2_ = 0.0, lag_inertia_kg_m2_ = 0.0;  ///< uᵀ M u about each hinge.
  Eigen::VectorXd flap_momentum_row_, lag_momentum_row_;       ///< M u of each hinge.
};

}  // namespace bladesail::dynamics
