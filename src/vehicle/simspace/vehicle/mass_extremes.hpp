#pragma once
/// The worst mass properties an attached configuration can have as its tanks drain: the
/// least total mass and the most nearly singular inertia tensor. A flight divides by the mass
/// (the translational equation) and, in 6-DOF, solves I w' = M - w x (I w) (the rotational
/// equation): a zero mass or a singular tensor at any instant is a model that cannot fly, and
/// is refused before the flight rather than found as a NaN in it.
///
/// Where the loads are searched. Mass is linear in the tank loads L_s, so it is least with every
/// tank empty. For StageConfig's linear propellant model the inertia about the assembly's cg is
///     I(L) = J(L) - P(F(L)) / M(L),   P(F) = |F|^2 E - F F^T,
/// with J, F and M affine in L (attached_mass_model.hpp). For a unit vector u,
/// u^T P(F) u / M = |u x F|^2 / M is a quadratic over a positive linear function, convex in
/// (F, M) (Boyd & Vandenberghe, Convex Optimization, 2004, §3.1.5), so u^T I(L) u is concave in
/// L and so is the least principal moment, min_u u^T I(L) u (a minimum of concave functions).
/// A concave function takes its minimum over the box 0 <= L_s <= capacity_s at a corner: the
/// corners are searched. A stage with a mass table is not linear in its load; its table's
/// breakpoints are searched instead of the two ends.

#include <cstddef>
#include <vector>

#include "simspace/math/types.hpp"
#include "simspace/vehicle/vehicle.hpp"

namespace simspace::vehicle {

/// The worst mass properties of one attached configuration over its tank loads.
struct MassExtremes {
  /// Total mass with every attached tank empty: the least mass the configuration has [kg].
  double least_mass_kg = 0.0;
  /// Principal moments of inertia (ascending) at the load where the least principal moment,
  /// relative to the largest, is smallest [kg m^2].
  Vec3 principal_kg_m2 = Vec3::Zero();
  /// Propellant left per tank at that load [kg] (size Vehicle::tank_count()).
  std::vector<double> left_kg;
  /// Whether every corner of the loads was searched (false: the configuration has too many
  /// tanks, and only the all-full, the all-empty and the one-tank-different loads were).
  bool every_corner = true;
};

/// The loads searched are at most this many (2^12: twelve tanks of the linear model).
inline constexpr std::size_t k_max_mass_corners = 4096;

/// The extremes of `attached` of `vehicle` (see the file comment). Cheap first: when the
/// parts' own inertias alone make every tensor well conditioned (the sum of their least
/// principal moments is at least `rel_tol` times a bound of the largest moment), only the
/// full and empty loads are evaluated.
MassExtremes mass_extremes(const Vehicle& vehicle, const AttachedSet& attached,
                           double rel_tol = 1e-9);

/// Whether an inertia tensor with principal moments `principal_kg_m2` (ascending) can be
/// inverted in the rotational equation: its least moment is above `rel_tol` times its largest
/// (and the largest is positive).
bool is_invertible_inertia(const Vec3& principal_kg_m2, double rel_tol = 1e-9);

}  // namespace simspace::vehicle
