#include "simspace/guidance/steering.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <utility>

#include "simspace/core/error.hpp"
#include "simspace/dynamics/incidence_rates.hpp"

namespace simspace::guidance {
namespace {

void require_finite(double value, const std::string& key) {
  if (!std::isfinite(value)) {
    throw InputError(key, fmt::format("expected a finite number, got {}", value));
  }
}

void require_finite(const Vec3& value, const std::string& key) {
  if (!value.allFinite()) {
    throw InputError(key, "expected three finite numbers");
  }
}

double law_time_s(const GuidanceInput& in, TimeOrigin origin) {
  return origin == TimeOrigin::phase ? in.t_phase_s : in.t_s;
}

Mat3 dcm_reference_from_eci(const GuidanceInput& in, EulerReference reference) {
  return reference == EulerReference::launch_inertial ? in.dcm_launch_i_from_eci
                                                      : in.dcm_ned_from_eci;
}

/// The launch-plane command shared by the pitch programmes: 3-2-1 (azimuth, pitch, roll) from
/// launch_i, and the body rate of a pure pitch rate at those angles.
AttitudeCommand launch_plane_command(const GuidanceInput& in, double azimuth_rad, double pitch_rad,
                                     double pitch_rate_rad_s, double roll_rad) {
  const Vec3 angles_rad(azimuth_rad, pitch_rad, roll_rad);
  AttitudeCommand cmd;
  cmd.dcm_body_from_eci =
      math::dcm_from_euler321(azimuth_rad, pitch_rad, roll_rad) * in.dcm_launch_i_from_eci;
  if (!in.needs_rate) return cmd;
  cmd.omega_body_rad_s =
      math::body_rates_from_euler321_rates(angles_rad, Vec3(0.0, pitch_rate_rad_s, 0.0));
  return cmd;
}

/// Checks a table's breakpoints: at least 2, strictly increasing, finite.
void validate_times(const std::vector<double>& times_s, const std::string& key) {
  if (times_s.size() < 2) {
    throw InputError(key, fmt::format("expected at least 2 breakpoints, got {}", times_s.size()));
  }
  for (std::size_t k = 0; k < times_s.size(); ++k) {
    require_finite(times_s[k], fmt::format("{}[{}]", key, k));
    if (k > 0 && !(times_s[k] > times_s[k - 1])) {
      throw InputError(key, fmt::format("expected strictly increasing times, but [{}] = {} "
                                        "follows [{}] = {}",
                                        k, times_s[k], k - 1, times_s[k - 1]));
    }
  }
}

/// A table time resolved against its ends: the segment k with times[k] <= t < times[k+1]
/// (the last segment includes its right end), the time to use inside it, and whether the
/// request was outside (then the caller holds the end attitude).
struct TablePoint {
  std::size_t segment = 0;
  double t_s = 0.0;
  bool outside = false;
};

TablePoint locate(const std::vector<double>& times_s, double t_s, TableEnds ends,
                  const char* key) {  // not a std::string: no allocation per evaluation
  const double first = times_s.front();
  const double last = times_s.back();
  TablePoint point;
  if (t_s < first || t_s > last) {
    if (ends == TableEnds::error) {
      throw InputError(key, fmt::format("time {} s is outside the table [{}, {}] s (ends policy "
                                        "'error')",
                                        t_s, first, last));
    }
    point.outside = true;
  }
  point.t_s = std::clamp(t_s, first, last);
  const auto upper = std::upper_bound(times_s.begin(), times_s.end(), point.t_s);
  const auto index = static_cast<std::size_t>(upper - times_s.begin());
  point.segment = std::min(index == 0 ? 0 : index - 1, times_s.size() - 2);
  return point;
}

AttitudeCommand euler_command(const GuidanceInput& in, math::EulerSequence sequence,
                              EulerReference reference, const Vec3& angles_rad,
                              const Vec3& rates_rad_s) {
  AttitudeCommand cmd;
  cmd.dcm_body_from_eci =
      math::dcm_from_euler(sequence, angles_rad) * dcm_reference_from_eci(in, reference);
  if (!in.needs_rate) return cmd;
  cmd.omega_body_rad_s = math::body_rates_from_euler_rates(sequence, angles_rad, rates_rad_s);
  return cmd;
}

}  // namespace

AttitudeCommand SteeringLaw::command(const GuidanceInput& in) const {
  if (!std::isfinite(in.t_s) || !std::isfinite(in.t_phase_s)) {
    throw NumericalError(
        fmt::format("steering law called at a non-finite time (t = {} s, "
                    "t_phase = {} s)",
                    in.t_s, in.t_phase_s));
  }
  return do_command(in);
}

double launch_inertial_pitch_rad(const Mat3& dcm_body_from_eci, const Mat3& dcm_launch_i_from_eci) {
  const Mat3 c = dcm_body_from_eci * dcm_launch_i_from_eci.transpose();
  // Row 0 is body x in launch_i components; launch_i z points down.
  return std::atan2(-c(0, 2), std::hypot(c(0, 0), c(0, 1)));
}

// --- HoldAttitude ------------------------------------------------------------------------------

HoldAttitude::HoldAttitude(std::optional<Mat3> dcm_body_from_launch_i)
    : dcm_body_from_launch_i_(std::move(dcm_body_from_launch_i)) {}

HoldAttitude HoldAttitude::at_phase_start() {
  return HoldAttitude(std::nullopt);
}

HoldAttitude HoldAttitude::launch_inertial(double yaw_rad, double pitch_rad, double roll_rad) {
  require_finite(yaw_rad, "hold.yaw_rad");
  require_finite(pitch_rad, "hold.pitch_rad");
  require_finite(roll_rad, "hold.roll_rad");
  return HoldAttitude(math::dcm_from_euler321(yaw_rad, pitch_rad, roll_rad));
}

AttitudeCommand HoldAttitude::do_command(const GuidanceInput& in) const {
  AttitudeCommand cmd;
  cmd.dcm_body_from_eci = dcm_body_from_launch_i_
                              ? Mat3(*dcm_body_from_launch_i_ * in.dcm_launch_i_from_eci)
                              : in.dcm_body_from_eci_at_phase_start;
  return cmd;
}

// --- VerticalRise ------------------------------------------------------------------------------

VerticalRise::VerticalRise(const VerticalRiseConfig& config) {
  require_finite(config.launch_azimuth_rad, "vertical_rise.launch_azimuth_rad");
  dcm_body_from_ned_ =
      math::dcm_from_euler321(config.launch_azimuth_rad, 0.5 * std::numbers::pi, 0.0);
}

AttitudeCommand VerticalRise::do_command(const GuidanceInput& in) const {
  AttitudeCommand cmd;
  cmd.dcm_body_from_eci = dcm_body_from_ned_ * in.dcm_ned_from_eci;
  return cmd;
}

// --- PitchRate ---------------------------------------------------------------------------------

PitchRate::PitchRate(const PitchRateConfig& config) : config_(config) {
  require_finite(config.launch_azimuth_rad, "pitch_rate.launch_azimuth_rad");
  require_finite(config.pitch_rate_rad_s, "pitch_rate.pitch_rate_rad_s");
  require_finite(config.roll_rad, "pitch_rate.roll_rad");
}

AttitudeCommand PitchRate::do_command(const GuidanceInput& in) const {
  const double pitch0_rad =
      launch_inertial_pitch_rad(in.dcm_body_from_eci_at_phase_start, in.dcm_launch_i_from_eci);
  const double pitch_rad = pitch0_rad + config_.pitch_rate_rad_s * in.t_phase_s;
  return launch_plane_command(in, config_.launch_azimuth_rad, pitch_rad, config_.pitch_rate_rad_s,
                              config_.roll_rad);
}

// --- PitchKick ---------------------------------------------------------------------------------

PitchKick::PitchKick(const PitchKickConfig& config) : config_(config) {
  require_finite(config.launch_azimuth_rad, "pitch_kick.launch_azimuth_rad");
  require_finite(config.kick_angle_rad, "pitch_kick.kick_angle_rad");
  require_finite(config.kick_rate_rad_s, "pitch_kick.kick_rate_rad_s");
  require_finite(config.roll_rad, "pitch_kick.roll_rad");
  if (!(config.kick_rate_rad_s > 0.0)) {
    throw InputError("pitch_kick.kick_rate_rad_s",
                     fmt::format("expected a rate > 0, got {}", config.kick_rate_rad_s));
  }
}

AttitudeCommand PitchKick::do_command(const GuidanceInput& in) const {
  const double pitch0_rad =
      launch_inertial_pitch_rad(in.dcm_body_from_eci_at_phase_start, in.dcm_launch_i_from_eci);
  const double direction = config_.kick_angle_rad >= 0.0 ? 1.0 : -1.0;
  const double kick_abs_rad = std::abs(config_.kick_angle_rad);
  const double turned_rad = config_.kick_rate_rad_s * std::max(in.t_phase_s, 0.0);
  const bool kicking = turned_rad < kick_abs_rad;
  const double pitch_rad = pitch0_rad - direction * std::min(turned_rad, kick_abs_rad);
  const double pitch_rate_rad_s = kicking ? -direction * config_.kick_rate_rad_s : 0.0;
  return launch_plane_command(in, config_.launch_azimuth_rad, pitch_rad, pitch_rate_rad_s,
                              config_.roll_rad);
}

// --- GravityTurn -------------------------------------------------------------------------------

GravityTurn::GravityTurn(const GravityTurnConfig& config)
    : config_(config),
      azimuth_{std::sin(config.launch_azimuth_rad), std::cos(config.launch_azimuth_rad)},
      roll_{std::sin(config.roll_rad), std::cos(config.roll_rad)} {
  require_finite(config.launch_azimuth_rad, "gravity_turn.launch_azimuth_rad");
  require_finite(config.roll_rad, "gravity_turn.roll_rad");
  if (!(config.min_speed_m_s > 0.0) || !std::isfinite(config.min_speed_m_s)) {
    throw InputError("gravity_turn.min_speed_m_s",
                     fmt::format("expected a finite speed > 0, got {}", config.min_speed_m_s));
  }
}

AttitudeCommand GravityTurn::do_command(const GuidanceInput& in) const {
  // Relative size of the horizontal speed below which v_rel counts as vertical: the heading
  // atan2(v_E, v_N) is then noise, and the launch azimuth is used.
  constexpr double k_vertical_ratio = 1e-9;
  const Vec3& v = in.v_rel_ned_m_s;
  const double speed_m_s = v.norm();
  AttitudeCommand cmd;
  if (!(speed_m_s >= config_.min_speed_m_s)) {
    cmd.dcm_body_from_eci = in.dcm_body_from_eci;
    return cmd;
  }
  // The command's heading and flight-path angle are those of v_rel: their sines and cosines
  // are its components over its norms (no trigonometric call).
  const double horizontal_m_s = std::hypot(v.x(), v.y());
  const bool vertical = horizontal_m_s <= k_vertical_ratio * speed_m_s;
  const math::SinCos heading =
      vertical ? azimuth_ : math::SinCos{v.y() / horizontal_m_s, v.x() / horizontal_m_s};
  const math::SinCos gamma{-v.z() / speed_m_s, horizontal_m_s / speed_m_s};
  cmd.dcm_body_from_eci = math::dcm_from_euler321(heading, gamma, roll_) * in.dcm_ned_from_eci;
  if (!in.needs_rate) return cmd;

  // Feed-forward rate (header comment). All vectors in ECI unless named _ned.
  const Mat3& c_ned_eci = in.dcm_ned_from_eci;
  const Vec3 omega_earth(0.0, 0.0, in.earth_rate_rad_s);
  const Vec3 v_ground = in.v_eci_m_s - omega_earth.cross(in.r_eci_m);
  const Vec3 omega_ned = dynamics::ned_frame_rate_eci(c_ned_eci, c_ned_eci * v_ground,
                                                      in.r_eci_m.norm(), in.earth_rate_rad_s);
  const Vec3 v_rel = c_ned_eci.transpose() * v;
  const Vec3 wind = v_ground - v_rel;
  const Vec3 dv_rel = in.gravity_eci_m_s2 - omega_earth.cross(in.v_eci_m_s) - omega_ned.cross(wind);
  const Vec3 x_axis = v_rel / speed_m_s;
  const Vec3 omega_perp = x_axis.cross(dv_rel) / speed_m_s;
  // Heading rate of v_rel seen in NED: d(v_rel_ned)/dt = C (dv_rel - omega_ned x v_rel); the
  // along-track part of the acceleration, left out of dv_rel, does not change the heading.
  double heading_rate_rad_s = 0.0;
  if (!vertical) {
    const Vec3 dv_ned = c_ned_eci * (dv_rel - omega_ned.cross(v_rel));
    heading_rate_rad_s =
        (v.x() * dv_ned.y() - v.y() * dv_ned.x()) / (horizontal_m_s * horizontal_m_s);
  }
  const double roll_rate_rad_s =
      x_axis.dot(omega_ned) - heading_rate_rad_s * gamma.sin;
  cmd.omega_body_rad_s = cmd.dcm_body_from_eci * (omega_perp + roll_rate_rad_s * x_axis);
  return cmd;
}

// --- LinearTangent -----------------------------------------------------------------------------

LinearTangent::LinearTangent(const LinearTangentConfig& config) : config_(config) {
  require_finite(config.launch_azimuth_rad, "linear_tangent.launch_azimuth_rad");
  require_finite(config.a, "linear_tangent.a");
  require_finite(config.b_per_s, "linear_tangent.b_per_s");
  require_finite(config.roll_rad, "linear_tangent.roll_rad");
}

AttitudeCommand LinearTangent::do_command(const GuidanceInput& in) const {
  const double tan_theta = config_.a - config_.b_per_s * law_time_s(in, config_.time_origin);
  const double pitch_rad = std::atan(tan_theta);
  const double pitch_rate_rad_s = -config_.b_per_s / (1.0 + tan_theta * tan_theta);
  return launch_plane_command(in, config_.launch_azimuth_rad, pitch_rad, pitch_rate_rad_s,
                              config_.roll_rad);
}

// --- BilinearTangent ---------------------------------------------------------------------------

BilinearTangent::BilinearTangent(const BilinearTangentConfig& config) : config_(config) {
  require_finite(config.launch_azimuth_rad, "bilinear_tangent.launch_azimuth_rad");
  require_finite(config.a1, "bilinear_tangent.a1");
  require_finite(config.b1_per_s, "bilinear_tangent.b1_per_s");
  require_finite(config.a2, "bilinear_tangent.a2");
  require_finite(config.b2_per_s, "bilinear_tangent.b2_per_s");
  require_finite(config.roll_rad, "bilinear_tangent.roll_rad");
  if (config.a1 == 0.0 && config.a2 == 0.0 && config.b1_per_s == 0.0 && config.b2_per_s == 0.0) {
    throw InputError("bilinear_tangent", "expected a nonzero numerator or denominator");
  }
}

AttitudeCommand BilinearTangent::do_command(const GuidanceInput& in) const {
  const double t_s = law_time_s(in, config_.time_origin);
  const double num = config_.a1 + config_.b1_per_s * t_s;
  const double den = config_.a2 + config_.b2_per_s * t_s;
  const double norm2 = num * num + den * den;
  const double pitch_rad = std::atan2(num, den);
  // At a common zero of numerator and denominator the direction is undefined; the rate then
  // has no meaning and is set to zero (the attitude atan2(0, 0) = 0 is level flight).
  const double pitch_rate_rad_s =
      norm2 > 0.0 ? (config_.b1_per_s * den - num * config_.b2_per_s) / norm2 : 0.0;
  return launch_plane_command(in, config_.launch_azimuth_rad, pitch_rad, pitch_rate_rad_s,
                              config_.roll_rad);
}

// --- EulerAngleTable ---------------------------------------------------------------------------

EulerAngleTable::EulerAngleTable(EulerAngleTableConfig config) : config_(std::move(config)) {
  validate_times(config_.times_s, "euler_angle_table.times_s");
  if (config_.angles_rad.size() != config_.times_s.size()) {
    throw InputError("euler_angle_table.angles_rad",
                     fmt::format("expected one angle triple per time ({}), got {}",
                                 config_.times_s.size(), config_.angles_rad.size()));
  }
  for (std::size_t k = 0; k < config_.angles_rad.size(); ++k) {
    require_finite(config_.angles_rad[k], fmt::format("euler_angle_table.angles_rad[{}]", k));
  }
  if (config_.method == interp::Method::linear) {
    return;
  }
  if (config_.times_s.size() < interp::min_points(config_.method)) {
    throw InputError(
        "euler_angle_table.method",
        fmt::format("{} needs at least {} breakpoints, got {}", interp::to_string(config_.method),
                    interp::min_points(config_.method), config_.times_s.size()));
  }
  // The ends policy is applied by locate; the tables only ever see times inside their range.
  const interp::Axis time{"time", "s", config_.times_s, interp::Extrapolation::clamp};
  constexpr const char* k_names[] = {"euler_angle_table.angle0", "euler_angle_table.angle1",
                                     "euler_angle_table.angle2"};
  for (int axis = 0; axis < 3; ++axis) {
    std::vector<double> values;
    for (const Vec3& a : config_.angles_rad) values.push_back(a[axis]);
    tables_.emplace_back(k_names[axis], std::array<interp::Axis, 1>{time}, std::move(values),
                         config_.method, "rad");
  }
}

AttitudeCommand EulerAngleTable::do_command(const GuidanceInput& in) const {
  const auto& t = config_.times_s;
  const auto& a = config_.angles_rad;
  const TablePoint p =
      locate(t, law_time_s(in, config_.time_origin), config_.ends, "euler_angle_table.times_s");
  Vec3 angles_rad;
  Vec3 rates_rad_s;
  if (tables_.empty()) {
    const std::size_t k = p.segment;
    rates_rad_s = (a[k + 1] - a[k]) / (t[k + 1] - t[k]);
    angles_rad = a[k] + rates_rad_s * (p.t_s - t[k]);
  } else {
    for (int axis = 0; axis < 3; ++axis) {
      const interp::Table1D& table = tables_[static_cast<std::size_t>(axis)];
      angles_rad[axis] = table(p.t_s);
      rates_rad_s[axis] = table.derivative(p.t_s);
    }
  }
  if (p.outside) rates_rad_s = Vec3::Zero();
  return euler_command(in, config_.sequence, config_.reference, angles_rad, rates_rad_s);
}

// --- EulerRateTable ----------------------------------------------------------------------------

EulerRateTable::EulerRateTable(EulerRateTableConfig config) : config_(std::move(config)) {
  validate_times(config_.times_s, "euler_rate_table.times_s");
  const std::size_t segments = config_.times_s.size() - 1;
  if (config_.rates_rad_s.size() != segments) {
    throw InputError("euler_rate_table.rates_rad_s",
                     fmt::format("expected one rate triple per segment ({}), got {}", segments,
                                 config_.rates_rad_s.size()));
  }
  for (std::size_t k = 0; k < segments; ++k) {
    require_finite(config_.rates_rad_s[k], fmt::format("euler_rate_table.rates_rad_s[{}]", k));
  }
  if (config_.initial_angles_rad) {
    require_finite(*config_.initial_angles_rad, "euler_rate_table.initial_angles_rad");
  } else if (config_.reference == EulerReference::local_ned) {
    throw InputError("euler_rate_table.initial_angles_rad",
                     "expected initial angles with a local_ned reference (the NED frame of the "
                     "phase start is not known to the law)");
  }
  // Exact integral of the piecewise-constant rates up to each breakpoint.
  increments_rad_.assign(config_.times_s.size(), Vec3::Zero());
  for (std::size_t k = 0; k < segments; ++k) {
    increments_rad_[k + 1] =
        increments_rad_[k] + config_.rates_rad_s[k] * (config_.times_s[k + 1] - config_.times_s[k]);
  }
}

AttitudeCommand EulerRateTable::do_command(const GuidanceInput& in) const {
  const TablePoint p =
      locate(config_.times_s, in.t_phase_s, config_.ends, "euler_rate_table.times_s");
  const std::size_t k = p.segment;
  const Vec3 initial_rad =
      config_.initial_angles_rad
          ? *config_.initial_angles_rad
          : math::euler_from_dcm(config_.sequence, in.dcm_body_from_eci_at_phase_start *
                                                       in.dcm_launch_i_from_eci.transpose());
  const Vec3 angles_rad =
      initial_rad + increments_rad_[k] + config_.rates_rad_s[k] * (p.t_s - config_.times_s[k]);
  const Vec3 rates_rad_s = p.outside ? Vec3::Zero() : config_.rates_rad_s[k];
  return euler_command(in, config_.sequence, config_.reference, angles_rad, rates_rad_s);
}

// --- Spin --------------------------------------------------------------------------------------

Spin::Spin(std::shared_ptr<const SteeringLaw> inner, const SpinConfig& config)
    : inner_(std::move(inner)), config_(config) {
  if (!inner_) {
    throw InputError("spin.inner", "expected a steering law to superimpose the spin on");
  }
  require_finite(config.spin_rate_rad_s, "spin.spin_rate_rad_s");
  require_finite(config.roll_at_phase_start_rad, "spin.roll_at_phase_start_rad");
}

AttitudeCommand Spin::do_command(const GuidanceInput& in) const {
  const AttitudeCommand base = inner_->command(in);
  const double roll_rad = config_.roll_at_phase_start_rad + config_.spin_rate_rad_s * in.t_phase_s;
  const Mat3 spin = math::rot_x(roll_rad);
  AttitudeCommand cmd;
  cmd.dcm_body_from_eci = spin * base.dcm_body_from_eci;
  cmd.omega_body_rad_s = spin * base.omega_body_rad_s + Vec3(config_.spin_rate_rad_s, 0.0, 0.0);
  return cmd;
}

}  // namespace simspace::guidance
