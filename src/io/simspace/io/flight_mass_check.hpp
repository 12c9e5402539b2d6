#pragma once
/// The mass properties a mission's vehicle has in flight, checked at load: a positive mass at
/// every instant of every phase and, in 6-DOF, an inertia tensor the rotational equation can
/// invert (vehicle/mass_extremes.hpp: the worst loads of each attached configuration). A
/// vehicle that fails would fly into a division by zero ("altitude is NaN" further down the
/// computation, or a rotation silently frozen); the error names the key to change instead.

#include "simspace/io/config_node.hpp"
#include "simspace/sim/mission.hpp"

namespace simspace::io {

/// Checks `mission` (built from the tree `root`) phase by phase, each phase's configuration
/// being the vehicle less what it and the earlier phases jettisoned. Throws InputError at the
/// first attached stage's dry mass properties (`vehicle.stages[i].dry.mass` for the mass,
/// `vehicle.stages[i].dry.inertia` or `dry` for the inertia, or the stage's `dave_ml` /
/// `mass_table`), else the first attached item's, else (nothing left) the phase's `jettison`,
/// saying in which phase, with which tank loads and which parts attached.
void check_flight_mass(const sim::MissionConfig& mission, const ConfigNode& root);

}  // namespace simspace::io
