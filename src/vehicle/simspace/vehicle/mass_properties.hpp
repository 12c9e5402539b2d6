#pragma once
/// Mass properties of rigid components and their combination (paper §2.4: the vehicle's mass,
/// centre of gravity C_g and moments of inertia I_1, I_2 change as propellant burns, eq. 18-20
/// and 26). Body axes (docs/conventions.md): origin at the body reference station, x forward
/// along the vehicle axis, y right, z down.

#include <span>
#include <string_view>

#include "simspace/math/types.hpp"

namespace simspace::vehicle {

/// Mass, centre of mass and inertia tensor of one rigid component or of an assembly.
struct MassProperties {
  double mass_kg = 0.0;           ///< mass [kg], >= 0
  Vec3 cg_body_m = Vec3::Zero();  ///< centre of mass in body axes [m]
  /// Inertia tensor about the component's own centre of mass, body axes [kg m^2]:
  /// diagonal I_xx = sum m (y^2 + z^2) ..., off-diagonal I_xy = -sum m x y (tensor sign
  /// convention, so that angular momentum h = I omega).
  Mat3 inertia_cg_body_kg_m2 = Mat3::Zero();
};

/// Time derivative of an assembly's mass properties (for the jet-damping and variable-mass
/// terms of eq. 26 and the 6-DOF rotational equations).
struct MassPropertiesRate {
  double mass_rate_kg_s = 0.0;                    ///< dm/dt [kg/s], <= 0 while burning
  Vec3 cg_rate_body_m_s = Vec3::Zero();           ///< d(cg_body)/dt [m/s]
  Mat3 inertia_rate_body_kg_m2_s = Mat3::Zero();  ///< d(I about the moving cg)/dt [kg m^2/s]
};

/// The parallel-axis (Huygens-Steiner) term m (|d|^2 E - d d^T) [kg m^2]: the inertia a point
/// mass `mass_kg` at offset `d_m` from a reference point adds about that point.
Mat3 parallel_axis_term(double mass_kg, const Vec3& d_m);

/// Time derivative of parallel_axis_term(mass_kg, d_m) at constant mass for an offset moving
/// at `d_rate_m_s` [m/s]: m (2 d.d' E - d' d^T - d d'^T) [kg m^2/s].
Mat3 parallel_axis_rate_term(double mass_kg, const Vec3& d_m, const Vec3& d_rate_m_s);

/// One part's contribution to the rate of an assembly's inertia about the assembly's moving
/// cg C [kg m^2/s], the general parallel-axis rate formula written once for every kind of part:
///     I' = sum_s [ I_s' + m_s' P(d_s) + m_s (2 d_s.c_s' E - c_s' d_s^T - d_s c_s'^T) ],
/// with d_s = c_s - C, P(d) = |d|^2 E - d d^T. The terms in C' that the chain rule also gives,
/// sum_s m_s (2 d_s.C' E - C' d_s^T - d_s C'^T), vanish because sum_s m_s d_s = 0 (C is the
/// assembly's cg), so C' is not needed. `part` holds m_s, c_s and I_s (about c_s);
/// `mass_rate_kg_s` = m_s', `cg_rate_m_s` = c_s', `inertia_rate_kg_m2_s` = I_s' (about c_s).
Mat3 inertia_rate_contribution(const MassProperties& part, double mass_rate_kg_s,
                               const Vec3& cg_rate_m_s, const Mat3& inertia_rate_kg_m2_s,
                               const Vec3& assembly_cg_m);

/// Accumulates components into one assembly without allocating: the first and second moments
/// are summed about the body origin, and the inertia is moved to the combined centre of mass
/// at the end (I_cg = J_origin - m (|c|^2 E - c c^T)).
class MassAccumulator {
 public:
  /// Adds a rigid component (mass >= 0, inertia about its own cg).
  void add(const MassProperties& part);
  /// Adds `mass_kg` of a body that scales with its mass: its cg `cg_body_m` [m] is fixed and
  /// its inertia about the body origin is `mass_kg` times `inertia_origin_per_kg` [m^2]
  /// (StageConfig's propellant body: I_full / m_full + P(cg)).
  void add_scaled(double mass_kg, const Vec3& cg_body_m, const Mat3& inertia_origin_per_kg);
  /// Total mass added so far [kg].
  double mass_kg() const noexcept { return mass_kg_; }
  /// The assembly: total mass, combined cg and inertia about it. A massless assembly returns
  /// mass 0, cg at the origin and a zero tensor.
  MassProperties result() const;

 private:
  double mass_kg_ = 0.0;
  Vec3 first_moment_kg_m_ = Vec3::Zero();
  Mat3 inertia_origin_kg_m2_ = Mat3::Zero();
};

/// Combines components into one assembly (parallel-axis theorem about the combined cg).
MassProperties combine(std::span<const MassProperties> parts);

/// Whether `inertia_kg_m2` can be the inertia tensor of a real body about its centre of mass:
/// symmetric and positive definite with principal moments satisfying the triangle inequalities
/// I_a + I_b >= I_c, each to a relative tolerance `rel_tol` of the largest principal moment.
/// The zero tensor (a point mass) is accepted.
bool is_physical_inertia(const Mat3& inertia_kg_m2, double rel_tol = 1e-9);

/// Checks a component's mass properties: finite values, mass >= 0 and a physical inertia
/// (is_physical_inertia). Throws InputError(key, ...) saying which condition failed.
void require_valid(const MassProperties& props, std::string_view key);

}  // namespace simspace::vehicle
