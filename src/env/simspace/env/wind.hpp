#pragma once
/// Wind models (paper §2.1, eqs. 7-9): the velocity of the air relative to the earth, in the
/// local north-east-down (NED) frame [m/s], as a function of geometric altitude [m] and time [s].
///
/// Direction convention: meteorological. A wind is given by its speed V_w >= 0 and the
/// direction it blows FROM, theta_w, measured clockwise from true north [rad] (a "west wind",
/// theta_w = 3 pi / 2, blows towards the east). The air therefore moves along theta_w + pi:
///   v_ned = (-V_w cos theta_w, -V_w sin theta_w, 0).
/// Relation to the paper's eq. 7, v_w = -V_w Gamma with Gamma = (cos(beta - theta_w),
/// sin(beta - theta_w), 0): the paper writes the same vector in its topocentric frame, whose
/// X1 axis points along the launch azimuth beta, X3 up and X2 = X3 x X1 (to the left of the
/// azimuth). Projecting our v_ned on X1 (azimuth beta) gives -V_w cos(theta_w - beta) and on X2
/// (azimuth beta - pi/2) gives -V_w sin(beta - theta_w): eq. 7 exactly. The minus sign in eq. 7
/// is the "from" convention.

#include <vector>

#include "simspace/math/interp/table.hpp"
#include "simspace/math/types.hpp"

namespace simspace::env {

/// The NED velocity [m/s] of a wind of speed `speed_m_s` blowing FROM `from_direction_rad`
/// (clockwise from north).
Vec3 wind_from_direction(double speed_m_s, double from_direction_rad);

/// Base of the wind models. Evaluation is const, thread-safe and allocation-free.
class Wind {
 public:
  virtual ~Wind();
  /// Air velocity relative to the earth in local NED [m/s] at geometric altitude
  /// `alt_geometric_m` [m] and time `t_s` [s].
  virtual Vec3 velocity_ned_m_s(double alt_geometric_m, double t_s) const = 0;
  /// Rate of change [m/s^2] of the NED wind seen by a vehicle climbing at `climb_rate_m_s`
  /// [m/s] through `alt_geometric_m` at `t_s`: dw/dt = dw/dh h' + dw/dt. The default is the
  /// central difference of velocity_ned_m_s along the path over +-k_rate_interval_s (exact for
  /// winds linear in altitude and time over that interval; for an interpolated table it is the
  /// slope of the segment, averaged across a breakpoint within the interval).
  virtual Vec3 rate_ned_m_s2(double alt_geometric_m, double climb_rate_m_s, double t_s) const;

  /// Half-interval of the default rate's central difference [s].
  static constexpr double k_rate_interval_s = 1e-3;
};

/// Still air.
class NoWind final : public Wind {
 public:
  Vec3 velocity_ned_m_s(double alt_geometric_m, double t_s) const override;
  Vec3 rate_ned_m_s2(double alt_geometric_m, double climb_rate_m_s, double t_s) const override;
};

/// The same wind at every altitude and time.
class ConstantWind final : public Wind {
 public:
  /// `speed_m_s` >= 0 [m/s], `from_direction_rad` finite [rad, clockwise from north].
  /// Throws InputError naming the bad argument.
  ConstantWind(double speed_m_s, double from_direction_rad);
  Vec3 velocity_ned_m_s(double alt_geometric_m, double t_s) const override;
  Vec3 rate_ned_m_s2(double alt_geometric_m, double climb_rate_m_s, double t_s) const override;

 private:
  Vec3 v_ned_m_s_;
};

/// A linear shear: the north and east components vary linearly between (alt1, wind 1) and
/// (alt2, wind 2) and hold their end values below alt1 and above alt2. Interpolating the
/// components, not speed and angle, keeps the wind continuous when the direction turns.
class LinearShearWind final : public Wind {
 public:
  /// `alt1_m` < `alt2_m` [m]; speeds >= 0 [m/s]; directions [rad, from, clockwise from north].
  /// Throws InputError naming the bad argument.
  LinearShearWind(double alt1_m, double speed1_m_s, double from_dir1_rad, double alt2_m,
                  double speed2_m_s, double from_dir2_rad);
  Vec3 velocity_ned_m_s(double alt_geometric_m, double t_s) const override;

 private:
  double alt1_m_, alt2_m_;
  Vec3 v1_ned_m_s_, v2_ned_m_s_;
};

/// A wind profile tabulated against altitude: speed and from-direction per altitude are turned
/// into north and east components, which are interpolated with `method` (interp::Table1D).
/// Outside the altitude range the end values hold (clamp), as for LinearShearWind.
class TableWind final : public Wind {
 public:
  /// Strictly increasing `altitudes_m` [m]; `speeds_m_s` >= 0 [m/s] and `from_directions_rad`
  /// [rad] of the same size; at least interp::min_points(method) rows.
  /// Throws InputError naming the bad column.
  TableWind(const std::vector<double>& altitudes_m, const std::vector<double>& speeds_m_s,
            const std::vector<double>& from_directions_rad,
            interp::Method method = interp::Method::linear);
  Vec3 velocity_ned_m_s(double alt_geometric_m, double t_s) const override;

 private:
  interp::Table1D north_m_s_;
  interp::Table1D east_m_s_;
};

}  // namespace simspace::env
