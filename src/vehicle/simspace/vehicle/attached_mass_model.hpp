#pragma once
/// The mass properties of one attached configuration, precomputed so that an evaluation costs
/// O(tanks) instead of a parallel-axis sum over every part (the flight evaluates them, and
/// their rate, at every right-hand-side evaluation; the configuration changes only at phase
/// transitions).
///
/// StageConfig's linear model makes the assembly's mass M, first moment F = M C and inertia
/// about the body origin J linear in the propellant left L_s of each tank:
///     M = M0 + sum L_s,   F = F0 + sum L_s c_s,   J = J0 + sum L_s K_s,
///     K_s = I_full,s / m_full,s + P(c_s),   P(d) = |d|^2 E - d d^T,
/// with M0, F0, J0 the dry structures and items, c_s the propellant body's cg and I_full,s its
/// inertia at full load about that cg. Then C = F / M and I = J - M P(C). Their rates for tank
/// flows L_s' follow by differentiating: M' = sum L_s', F' = sum L_s' c_s, J' = sum L_s' K_s,
///     C' = (F' - M' C) / M,   I' = J' - M' P(C) - M (2 C.C' E - C' C^T - C C'^T),
/// the same quantities as the part-by-part sums of Vehicle::mass_properties(_rate), which remain
/// the reference (a test compares the two). Stages with a mass table are not linear in L: they
/// are evaluated from their tables at each call and added to the sums. An empty (or overshot,
/// negative) tank has no propellant and no flow, as in Vehicle.

#include <span>
#include <vector>

#include "simspace/vehicle/mass_properties.hpp"
#include "simspace/vehicle/vehicle.hpp"

namespace simspace::vehicle {

class AttachedMassModel {
 public:
  /// The configuration `attached` of `vehicle` (which must outlive the model).
  AttachedMassModel(const Vehicle& vehicle, const AttachedSet& attached);

  /// As Vehicle::mass_properties(propellant_left_kg, attached). Allocation-free.
  MassProperties mass_properties(std::span<const double> propellant_left_kg) const;

  /// As Vehicle::mass_properties_rate, given the total mass [kg] and cg [m] that
  /// mass_properties returns. Allocation-free.
  MassPropertiesRate rate(std::span<const double> propellant_left_kg,
                          std::span<const double> propellant_rate_kg_s, double total_mass_kg,
                          const Vec3& total_cg_body_m) const;

 private:
  /// A linear tank: its propellant body's cg and K_s of the header comment.
  struct Tank {
    std::size_t index;
    double capacity_kg;
    Vec3 cg_body_m;
    Mat3 inertia_origin_per_kg;  ///< K_s [m^2]
  };
  /// The rates M', F' and J'.
  struct Rates {
    double mass_kg_s = 0.0;
    Vec3 first_moment_kg_m_s = Vec3::Zero();
    Mat3 inertia_origin_kg_m2_s = Mat3::Zero();
  };

  double left_kg(const Tank& tank, std::span<const double> propellant_left_kg) const;
  /// Stage `s` (with a mass table) with `left` kg in [0, capacity]: the whole stage as one part.
  MassProperties table_stage(std::size_t s, double left) const;

  const Vehicle* vehicle_;
  MassAccumulator fixed_;               ///< M0, F0, J0: dry structures and items
  std::vector<Tank> tanks_;             ///< attached stages of the linear model with propellant
  std::vector<std::size_t> table_stages_;  ///< attached stages with a mass table
};

}  // namespace simspace::vehicle
