#pragma once
/// Steering laws of flight above the atmosphere (docs/guidance.md): the explicit guidance's
/// thrust-direction program, thrust along the inertial velocity, and an attitude held in the
/// local orbital frame. Same conventions as steering.hpp.

#include "simspace/guidance/steering.hpp"

namespace simspace::guidance {

/// The command of a thrust direction u (ECI, unit) with roll `roll`: body x along u, as the
/// 3-2-1 attitude (yaw = azimuth of u, pitch = its elevation, roll) from the local NED, and
/// the feed-forward rate u x du/dt of the direction (ECI), in body components. The NED frame's
/// own rotation about u (earth and orbital rate, below 1.2e-3 rad/s) is left to the control
/// law's rate term.
AttitudeCommand direction_command(const GuidanceInput& in, const Vec3& u_eci,
                                  const Vec3& u_rate_eci_per_s, double roll_rad);

/// Explicit guidance's steering: the direction of GuidanceInput::steering_program at the
/// mission time (explicit_guidance.hpp); the program is recomputed at the guidance cycles.
/// Before the first cycle (an invalid program) it holds the current attitude.
class ExplicitSteering final : public SteeringLaw {
 public:
  /// Throws InputError("explicit.roll") for a non-finite roll.
  explicit ExplicitSteering(double roll_rad);

 private:
  AttitudeCommand do_command(const GuidanceInput& in) const override;
  double roll_rad_;
};

/// Prograde: body x along the inertial velocity v_eci, roll `roll` (direction_command). The
/// feed-forward rate is that of v_eci under gravity alone, v x g / |v|^2 (thrust along v does
/// not turn it; drag, along the air-relative velocity, is left out). Below min_speed the
/// current attitude is kept.
class Prograde final : public SteeringLaw {
 public:
  /// Throws InputError("prograde.<field>") for a non-finite roll or a min_speed <= 0.
  explicit Prograde(double roll_rad, double min_speed_m_s = 1.0);

 private:
  AttitudeCommand do_command(const GuidanceInput& in) const override;
  double roll_rad_;
  double min_speed_m_s_;
};

/// A 3-2-1 attitude (yaw, pitch, roll) held in the local orbital frame LVLH: z toward the
/// earth's centre (-r/|r|), y against the orbit normal (-(r x v)/|r x v|), x = y x z (along
/// the velocity on a circular orbit). The frame turns at (r x v)/|r|^2 in ECI (exactly so for
/// a circular orbit), the feed-forward rate. yaw = pitch = roll = 0: nose along the orbit,
/// belly to the earth.
class LvlhAttitude final : public SteeringLaw {
 public:
  /// Throws InputError("lvlh.<field>") for a non-finite angle.
  LvlhAttitude(double yaw_rad, double pitch_rad, double roll_rad);

 private:
  AttitudeCommand do_command(const GuidanceInput& in) const override;
  Mat3 dcm_body_from_lvlh_;
};

/// ECI -> LVLH DCM of the position and velocity (rows: the LVLH axes in ECI).
Mat3 dcm_lvlh_from_eci(const Vec3& r_eci_m, const Vec3& v_eci_m_s);

}  // namespace simspace::guidance
