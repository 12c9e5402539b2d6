#pragma once
/// The two drag models of ballistic flights (docs/range-safety.md): a jettisoned part's
/// `debris:` drag, and the vehicle's own aerodynamic drag at zero incidence for the
/// drag-included IIP.

#include "simspace/safety/ballistic_flight.hpp"
#include "simspace/safety/debris.hpp"
#include "simspace/vehicle/aerodynamics.hpp"

namespace simspace::safety {

/// C_D S = scale C_D(M) S of a part's DebrisConfig (scale: the footprint's drag dispersion).
class DebrisDrag final : public DragModel {
 public:
  /// `reference_area_m2` > 0 [m^2], `scale` >= 0 [-]; `debris` is copied.
  DebrisDrag(DebrisConfig debris, double reference_area_m2, double scale = 1.0);
  double drag_area_m2(const AirState& air) const override;

 private:
  DebrisConfig debris_;
  double area_m2_;
};

/// C_D S of an aerodynamic model flown at zero incidence: -F_x / qbar from
/// vehicle::AeroModel::evaluate with alpha = beta = 0, no body rates (the axial force of a
/// rocket model, the drag of a body-axis model), at the body's Mach, qbar and altitude.
class AxialDrag final : public DragModel {
 public:
  /// `model` must outlive this object.
  explicit AxialDrag(const vehicle::AeroModel& model) : model_(model) {}
  double drag_area_m2(const AirState& air) const override;

 private:
  const vehicle::AeroModel& model_;
};

/// The reference area [m^2] of a rocket or body-axis model; 0 for other models (DAVE-ML).
double reference_area_m2(const vehicle::AeroModel& model);

}  // namespace simspace::safety
