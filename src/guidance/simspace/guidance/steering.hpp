#pragma once
/// Steering laws: the commanded attitude of the vehicle as a function of time and state
/// (SIMSPACE II paper §2.3 "control forces", §3.1 linear tangent steering; docs/guidance.md).
///
/// A law is an immutable object built from a plain config struct; everything that changes at
/// run time arrives in a GuidanceInput, and a law that needs memory (the attitude at phase
/// start) reads it from there. Laws hold no hidden state, so one law serves many threads.
///
/// Frames (docs/conventions.md): ECI, local NED at the vehicle's sub-point, launch inertial
/// (`launch_i`: the launch-site NED axes at t = 0 frozen in inertial space) and body (x nose,
/// y right, z down). Euler angles are the aerospace 3-2-1 sequence (yaw, pitch, roll) from a
/// reference frame to body unless a law says otherwise; pitch is the elevation of body x above
/// the reference horizontal, yaw (the azimuth of body x) is measured from north toward east.

#include <memory>
#include <optional>
#include <vector>

#include "simspace/flow/steering_program.hpp"
#include "simspace/math/interp/table.hpp"
#include "simspace/math/rotations.hpp"
#include "simspace/math/types.hpp"

namespace simspace::guidance {

/// Everything a steering law may read at one instant. Filled by the caller (the simulator)
/// every evaluation; no field is remembered by a law.
struct GuidanceInput {
  double t_s = 0.0;        ///< mission time [s] (t = 0 at the launch-inertial epoch)
  double t_phase_s = 0.0;  ///< time since the start of the current phase [s], >= 0
  Mat3 dcm_ned_from_eci = Mat3::Identity();       ///< local NED at the vehicle's sub-point
  Mat3 dcm_launch_i_from_eci = Mat3::Identity();  ///< launch-inertial frame (conventions.md)
  Vec3 r_eci_m = Vec3::Zero();                    ///< position of the body reference point, ECI
  Vec3 v_eci_m_s = Vec3::Zero();                  ///< inertial velocity, ECI components
  Vec3 v_rel_ned_m_s = Vec3::Zero();          ///< air-relative velocity (wind and earth rotation
                                              ///< removed), local NED components [m/s]
  Mat3 dcm_body_from_eci = Mat3::Identity();  ///< current attitude
  Mat3 dcm_body_from_eci_at_phase_start = Mat3::Identity();  ///< attitude when the phase began
  Vec3 omega_body_rad_s = Vec3::Zero();  ///< body rate relative to ECI, body components [rad/s]
  /// Gravitational acceleration at the vehicle, ECI [m/s^2] (the gravity turn's rate
  /// feed-forward; zero when the caller has none, which drops gravity from that rate).
  Vec3 gravity_eci_m_s2 = Vec3::Zero();
  double earth_rate_rad_s = 0.0;  ///< earth rotation rate about ECI z [rad/s]
  /// The explicit guidance's thrust-direction program (the discrete state's; ExplicitSteering).
  flow::SteeringProgram steering_program{};
  /// Whether the caller reads the command's rate. A 3-DOF flight takes the attitude alone
  /// (AttitudeSteeringBlock): the laws then may leave AttitudeCommand::omega_body_rad_s zero
  /// rather than compute a feed-forward nobody reads.
  bool needs_rate = true;
};

/// A commanded attitude and its feed-forward rate.
struct AttitudeCommand {
  Mat3 dcm_body_from_eci = Mat3::Identity();  ///< commanded attitude
  /// Commanded angular velocity of the commanded body frame relative to ECI, in commanded-body
  /// components [rad/s] (the paper's q_c, §2.3). A feed-forward term: laws that do not know
  /// the rate of their reference give zero, and the control law's PD term closes the gap.
  Vec3 omega_body_rad_s = Vec3::Zero();
};

/// Which clock a time-programmed law reads.
enum class TimeOrigin {
  phase,    ///< t = GuidanceInput::t_phase_s (time since phase start)
  mission,  ///< t = GuidanceInput::t_s (mission time)
};

/// The frame a law's Euler angles are measured from.
enum class EulerReference {
  launch_inertial,  ///< launch-inertial frame: the command rate is the full inertial rate
  local_ned,        ///< local NED at the vehicle: the command rate omits the NED frame's own
                    ///< rotation (earth rate and transport rate, below 1e-3 rad/s near earth)
};

/// Interface of every steering law (non-virtual `command` checks, private `do_command` works).
class SteeringLaw {
 public:
  virtual ~SteeringLaw() = default;
  /// The commanded attitude at the instant described by `in`. Throws NumericalError when the
  /// times in `in` are not finite, InputError when a table law is asked outside its table with
  /// the error policy.
  AttitudeCommand command(const GuidanceInput& in) const;

 private:
  virtual AttitudeCommand do_command(const GuidanceInput& in) const = 0;
};

/// Pitch [rad] of body x above the launch-inertial horizontal for an attitude: the elevation
/// asin(-x_body . z_launch_i), well defined at every attitude including vertical (+pi/2).
double launch_inertial_pitch_rad(const Mat3& dcm_body_from_eci, const Mat3& dcm_launch_i_from_eci);

// --------------------------------------------------------------------------------------------

/// Inertial attitude hold: either the attitude the vehicle had at phase start, or a fixed
/// 3-2-1 attitude (yaw, pitch, roll) in the launch-inertial frame. Command rate zero.
class HoldAttitude final : public SteeringLaw {
 public:
  /// Holds GuidanceInput::dcm_body_from_eci_at_phase_start.
  static HoldAttitude at_phase_start();
  /// Holds dcm_from_euler321(yaw, pitch, roll) from the launch-inertial frame [rad, finite].
  static HoldAttitude launch_inertial(double yaw_rad, double pitch_rad, double roll_rad);

 private:
  explicit HoldAttitude(std::optional<Mat3> dcm_body_from_launch_i);
  AttitudeCommand do_command(const GuidanceInput& in) const override;
  std::optional<Mat3> dcm_body_from_launch_i_;  ///< empty: hold the phase-start attitude
};

/// Config of VerticalRise.
struct VerticalRiseConfig {
  double launch_azimuth_rad = 0.0;  ///< launch azimuth from north toward east, finite
};

/// Vertical rise: body x along local up (-down of the local NED), body z horizontal pointing
/// downrange along the launch azimuth, body y horizontal to the right of downrange. That is
/// the 3-2-1 attitude (yaw = azimuth, pitch = +90 deg, roll = 0) from the local NED, so a
/// later pitch-over in the launch plane (a decrease of pitch) is a pure rotation about body y.
/// Command rate zero (the local vertical turns with the earth at about 7.3e-5 rad/s).
class VerticalRise final : public SteeringLaw {
 public:
  /// Throws InputError("vertical_rise.launch_azimuth_rad") if the azimuth is not finite.
  explicit VerticalRise(const VerticalRiseConfig& config);

 private:
  AttitudeCommand do_command(const GuidanceInput& in) const override;
  Mat3 dcm_body_from_ned_;
};

/// Config of PitchRate.
struct PitchRateConfig {
  double launch_azimuth_rad = 0.0;  ///< yaw of the command in the launch-inertial frame
  double pitch_rate_rad_s = 0.0;    ///< d(pitch)/dt, negative for a pitch-over toward downrange
  double roll_rad = 0.0;            ///< roll of the 3-2-1 command
};

/// Constant pitch rate in the launch-inertial frame: pitch(t) = pitch0 + rate * t_phase with
/// pitch0 = launch_inertial_pitch_rad of the phase-start attitude; yaw = launch azimuth.
/// Command = 3-2-1 (azimuth, pitch(t), roll) from launch_i; feed-forward rate from the 3-2-1
/// kinematics (for roll = 0: rate about body y).
class PitchRate final : public SteeringLaw {
 public:
  /// Throws InputError("pitch_rate.<field>") for a non-finite field.
  explicit PitchRate(const PitchRateConfig& config);

 private:
  AttitudeCommand do_command(const GuidanceInput& in) const override;
  PitchRateConfig config_;
};

/// Config of PitchKick.
struct PitchKickConfig {
  double launch_azimuth_rad = 0.0;  ///< yaw of the command in the launch-inertial frame
  double kick_angle_rad = 0.0;      ///< pitch decrease from the phase-start pitch (tilt toward
                                    ///< downrange when positive, toward uprange when negative)
  double kick_rate_rad_s = 0.0;     ///< magnitude of the pitch rate during the kick, > 0
  double roll_rad = 0.0;            ///< roll of the 3-2-1 command
};

/// Pitch kick: pitch(t) = pitch0 - sign(kick) min(rate t_phase, |kick|), then hold; yaw =
/// launch azimuth in launch_i. Feed-forward rate -sign(kick) rate while kicking, then zero.
class PitchKick final : public SteeringLaw {
 public:
  /// Throws InputError("pitch_kick.<field>") for a non-finite field or a rate <= 0.
  explicit PitchKick(const PitchKickConfig& config);

 private:
  AttitudeCommand do_command(const GuidanceInput& in) const override;
  PitchKickConfig config_;
};

/// Config of GravityTurn.
struct GravityTurnConfig {
  double launch_azimuth_rad = 0.0;  ///< heading used when v_rel is vertical (no heading)
  double roll_rad = 0.0;            ///< roll about the velocity vector, held constant
  double min_speed_m_s = 1e-3;      ///< below this |v_rel| the current attitude is kept, > 0
};

/// Gravity turn: body x along the air-relative velocity (zero angle of attack and sideslip).
/// Command = 3-2-1 from the local NED with yaw = heading of v_rel (atan2(v_E, v_N)), pitch =
/// flight-path angle of v_rel (atan2(-v_D, |v_horizontal|)) and roll = config roll. With
/// |v_horizontal| <= 1e-9 |v_rel| the heading is the launch azimuth; with |v_rel| below
/// min_speed the command is the current attitude (command rate zero).
///
/// Feed-forward rate (docs/guidance.md, "gravity-turn rate"): at zero incidence thrust and
/// drag lie along v_rel and cannot turn it, so the direction x = v_rel/|v_rel| turns under
///   dv_rel/dt|_ECI = g - Omega x v - omega_ned x w      (v inertial velocity, w the wind,
///                                                         omega_ned the NED frame's rate)
/// alone: omega_perp = x cross (dv_rel/dt) / |v_rel|. The roll component keeps the roll about
/// v_rel constant in the NED frame: omega_x = x . omega_ned - psi_dot sin(gamma), psi_dot the
/// heading rate of v_rel in NED. omega_ned = Omega + transport rate (v_E/r, -v_N/r,
/// -v_E tan(lat)/r) of the ground velocity with r = |r_eci| (spherical radii; the ellipsoid's
/// meridian and prime-vertical radii differ from r by < 0.7 %, which changes only the roll
/// feed-forward, by ~1e-5 rad/s). Lift, side force, misalignment and control forces are left
/// out: they vanish at zero incidence. Without this term a rate-damped control law lags the
/// turn by 2 zeta / wn times its rate.
class GravityTurn final : public SteeringLaw {
 public:
  /// Throws InputError("gravity_turn.<field>") for a non-finite field or min_speed <= 0.
  explicit GravityTurn(const GravityTurnConfig& config);

 private:
  AttitudeCommand do_command(const GuidanceInput& in) const override;
  GravityTurnConfig config_;
  math::SinCos azimuth_;  ///< of config_.launch_azimuth_rad
  math::SinCos roll_;     ///< of config_.roll_rad
};

/// Config of LinearTangent.
struct LinearTangentConfig {
  double launch_azimuth_rad = 0.0;             ///< yaw of the command in the launch-inertial frame
  double a = 0.0;                              ///< A, dimensionless
  double b_per_s = 0.0;                        ///< B [1/s]
  TimeOrigin time_origin = TimeOrigin::phase;  ///< clock t of tan(theta) = A - B t
  double roll_rad = 0.0;                       ///< roll of the 3-2-1 command
};

/// Linear tangent steering (paper §3.1): tan(theta) = A - B t, theta the pitch above the
/// launch-inertial horizontal in (-pi/2, pi/2), yaw = launch azimuth. Feed-forward pitch rate
/// d(theta)/dt = -B / (1 + (A - B t)^2).
class LinearTangent final : public SteeringLaw {
 public:
  /// Throws InputError("linear_tangent.<field>") for a non-finite field.
  explicit LinearTangent(const LinearTangentConfig& config);

 private:
  AttitudeCommand do_command(const GuidanceInput& in) const override;
  LinearTangentConfig config_;
};

/// Config of BilinearTangent.
struct BilinearTangentConfig {
  double launch_azimuth_rad = 0.0;  ///< yaw of the command in the launch-inertial frame
  double a1 = 0.0;                  ///< numerator constant (vertical component), dimensionless
  double b1_per_s = 0.0;            ///< numerator slope [1/s]
  double a2 = 1.0;                  ///< denominator constant (horizontal component)
  double b2_per_s = 0.0;            ///< denominator slope [1/s]
  TimeOrigin time_origin = TimeOrigin::phase;  ///< clock t
  double roll_rad = 0.0;                       ///< roll of the 3-2-1 command
};

/// Bilinear tangent steering: tan(theta) = (a1 + b1 t) / (a2 + b2 t), evaluated as
/// theta = atan2(a1 + b1 t, a2 + b2 t) so that numerator and denominator are the vertical and
/// horizontal components of the thrust direction (theta in (-pi, pi]; a negative denominator
/// points the nose uprange). Feed-forward d(theta)/dt = (n' d - n d') / (n^2 + d^2).
class BilinearTangent final : public SteeringLaw {
 public:
  /// Throws InputError("bilinear_tangent.<field>") for a non-finite field or a1 = a2 = 0 with
  /// b1 = b2 = 0 (no direction at all).
  explicit BilinearTangent(const BilinearTangentConfig& config);

 private:
  AttitudeCommand do_command(const GuidanceInput& in) const override;
  BilinearTangentConfig config_;
};

/// What a table law does at a time outside [times.front(), times.back()].
enum class TableEnds {
  hold,   ///< hold the end attitude (angles of the end point, zero command rate)
  error,  ///< throw InputError naming the table's times key
};

/// Config of EulerAngleTable.
struct EulerAngleTableConfig {
  math::EulerSequence sequence = math::EulerSequence::zyx;     ///< zyx = 3-2-1 (yaw, pitch, roll)
  EulerReference reference = EulerReference::launch_inertial;  ///< frame of the angles
  TimeOrigin time_origin = TimeOrigin::phase;                  ///< clock of `times_s`
  std::vector<double> times_s{};      ///< strictly increasing breakpoints, at least 2 [s]
  std::vector<Vec3> angles_rad{};     ///< angles at each breakpoint, in order of application [rad]
  TableEnds ends = TableEnds::error;  ///< policy outside the table
  /// Interpolation of each angle between the breakpoints (interp::Table semantics); needs
  /// interp::min_points(method) breakpoints.
  interp::Method method = interp::Method::linear;
};

/// Commanded Euler angles vs time, each angle interpolated between breakpoints by the
/// config's method (linear by default; no wrapping: give continuous angles). Feed-forward
/// rate: the body rates of the Euler rates (the interpolant's time derivative; for linear the
/// segment's constant rates) at the interpolated angles (math::body_rates_from_euler_rates).
/// Outside the table with `ends: hold` the end angles hold and the rate is zero.
class EulerAngleTable final : public SteeringLaw {
 public:
  /// Throws InputError("euler_angle_table.times_s" / ".angles_rad" / ".method") for fewer
  /// than 2 points (or than the method needs), unequal lengths, non-increasing times or
  /// non-finite values.
  explicit EulerAngleTable(EulerAngleTableConfig config);

 private:
  AttitudeCommand do_command(const GuidanceInput& in) const override;
  EulerAngleTableConfig config_;
  /// Yaw, pitch and roll (in order of application) against time for a method other than
  /// linear; empty for linear, which interpolates the segment directly.
  std::vector<interp::Table1D> tables_;
};

/// Config of EulerRateTable.
struct EulerRateTableConfig {
  math::EulerSequence sequence = math::EulerSequence::zyx;     ///< zyx = 3-2-1 (yaw, pitch, roll)
  EulerReference reference = EulerReference::launch_inertial;  ///< frame of the angles
  std::vector<double> times_s{};  ///< strictly increasing breakpoints in phase time, >= 2 [s]
  /// Euler angle rates [rad/s], in order of application, one per segment: rates_rad_s[k]
  /// holds on [times_s[k], times_s[k+1]); size times_s.size() - 1.
  std::vector<Vec3> rates_rad_s{};
  /// Angles at times_s.front(); empty: the angles of the phase-start attitude in the reference
  /// frame (math::euler_from_dcm, whose gimbal-lock convention then applies).
  std::optional<Vec3> initial_angles_rad{};
  TableEnds ends = TableEnds::error;  ///< policy outside the table (hold: angles frozen)
};

/// Commanded Euler-angle rates vs phase time (paper §2.3): the attitude is the exact integral
/// of the piecewise-constant rates (angles piecewise linear in t), and the command rate is the
/// kinematic body rate q_c = B(angles) * rates (math::body_rates_matrix). The paper prints
/// q_c for a pitch-yaw-roll (2-3-1) sequence with two sign slips; see docs/guidance.md.
class EulerRateTable final : public SteeringLaw {
 public:
  /// Throws InputError("euler_rate_table.<field>") for fewer than 2 times, sizes that do not
  /// match, non-increasing times or non-finite values.
  explicit EulerRateTable(EulerRateTableConfig config);

 private:
  AttitudeCommand do_command(const GuidanceInput& in) const override;
  EulerRateTableConfig config_;
  std::vector<Vec3> increments_rad_;  ///< angle change from times_s[0] to times_s[k]
};

/// Config of Spin.
struct SpinConfig {
  double spin_rate_rad_s = 0.0;          ///< roll rate superimposed about body x [rad/s]
  double roll_at_phase_start_rad = 0.0;  ///< extra roll at t_phase = 0 [rad]
};

/// Spin: a roll rate superimposed on another law. With phi = roll0 + rate t_phase,
/// C_cmd = rot_x(phi) C_inner and omega_cmd = rot_x(phi) omega_inner + (rate, 0, 0).
class Spin final : public SteeringLaw {
 public:
  /// Throws InputError("spin.inner") for a null law, "spin.<field>" for a non-finite field.
  Spin(std::shared_ptr<const SteeringLaw> inner, const SpinConfig& config);

 private:
  AttitudeCommand do_command(const GuidanceInput& in) const override;
  std::shared_ptr<const SteeringLaw> inner_;
  SpinConfig config_;
};

}  // namespace simspace::guidance
