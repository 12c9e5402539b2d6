#include "simspace/safety/ballistic_flight.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "simspace/math/frames.hpp"
#include "simspace/ode/dopri5_tableau.hpp"

namespace simspace::safety {
namespace {

using Vec6 = Eigen::Matrix<double, 6, 1>;

/// The Dormand-Prince 5(4) pair and its continuous extension (ode/dopri5_tableau.hpp).
namespace dp = ode::dopri5_tableau;

/// The right-hand side and its counter.
struct Rhs {
  const BallisticEnvironment& env;
  const DragModel* drag;
  double mass_kg;
  int evaluations = 0;

  Vec6 operator()(double t, const Vec6& y) {
    ++evaluations;
    Vec6 f;
    f.head<3>() = y.tail<3>();
    f.tail<3>() = ballistic_acceleration(env, drag, mass_kg, t, y.head<3>(), y.tail<3>());
    return f;
  }
};

/// One Dormand-Prince step of size h from (t, y) with f0 = f(t, y): the new state, its
/// derivative (FSAL), the scaled error norm and the stages the continuous extension needs.
struct Step {
  Vec6 y;
  Vec6 f;
  double error = 0.0;
  Vec6 k3, k4, k5, k6;
};

Step dp_step(Rhs& rhs, double t, const Vec6& y, const Vec6& f0, double h,
             const BallisticOptions& o) {
  using namespace dp;
  Step s;
  const Vec6 k2 = rhs(t + c2 * h, y + h * a21 * f0);
  s.k3 = rhs(t + c3 * h, y + h * (a31 * f0 + a32 * k2));
  s.k4 = rhs(t + c4 * h, y + h * (a41 * f0 + a42 * k2 + a43 * s.k3));
  s.k5 = rhs(t + c5 * h, y + h * (a51 * f0 + a52 * k2 + a53 * s.k3 + a54 * s.k4));
  s.k6 = rhs(t + h, y + h * (a61 * f0 + a62 * k2 + a63 * s.k3 + a64 * s.k4 + a65 * s.k5));
  s.y = y + h * (b1 * f0 + b3 * s.k3 + b4 * s.k4 + b5 * s.k5 + b6 * s.k6);
  s.f = rhs(t + h, s.y);
  const Vec6 err = h * (e1 * f0 + e3 * s.k3 + e4 * s.k4 + e5 * s.k5 + e6 * s.k6 + e7 * s.f);
  Vec6 abs_tol;
  abs_tol << Eigen::Vector3d::Constant(o.abs_tol_m), Eigen::Vector3d::Constant(o.abs_tol_m * 1e-2);
  const Vec6 scale = abs_tol + o.rel_tol * y.cwiseAbs().cwiseMax(s.y.cwiseAbs());
  s.error = (err.cwiseAbs().array() / scale.array()).maxCoeff();
  return s;
}

/// The continuous extension (fourth order) of a Dormand-Prince step from (y0, f0) to `s` of
/// size h: y(theta) = y0 + theta (q1 + (1 - theta) (q2 + theta (q3 + (1 - theta) q4))),
/// q1 = y1 - y0, q2 = h f0 - q1, q3 = q1 - h f1 - q2, q4 = h sum d_i k_i.
struct DenseOutput {
  Vec6 y0, q1, q2, q3, q4;

  DenseOutput(const Vec6& y0_in, const Vec6& f0, const Step& s, double h) : y0(y0_in) {
    using namespace dp;
    q1 = s.y - y0;
    q2 = h * f0 - q1;
    q3 = q1 - h * s.f - q2;
    q4 = h * (d1 * f0 + d3 * s.k3 + d4 * s.k4 + d5 * s.k5 + d6 * s.k6 + d7 * s.f);
  }
  Vec6 state(double theta) const {
    const double u = 1.0 - theta;
    return y0 + theta * (q1 + u * (q2 + theta * (q3 + u * q4)));
  }
  Vec3 position(double theta) const {
    const double u = 1.0 - theta;
    return y0.head<3>() +
           theta * (q1.head<3>() + u * (q2.head<3>() + theta * (q3.head<3>() + u * q4.head<3>())));
  }
};

/// G below this is the surface (G ~ 2 h / a: 3e-8 m).
constexpr double k_surface_g = 1e-14;

/// theta in [0, 1] where G of the continuous extension crosses zero (G(0) > 0 >= G(1)), by
/// the Illinois variant of regula falsi.
double crossing_fraction(const DenseOutput& dense, double g_start, double g_end,
                         const math::Ellipsoid& shape) {
  double lo = 0.0, hi = 1.0, g_lo = g_start, g_hi = g_end;
  int side = 0;
  double theta = 1.0;
  for (int i = 0; i < 60 && hi - lo > 1e-12; ++i) {
    theta = (lo * g_hi - hi * g_lo) / (g_hi - g_lo);
    const double g = ellipsoid_function(dense.position(theta), shape);
    if (std::abs(g) < k_surface_g) break;
    if (g > 0) {
      lo = theta, g_lo = g;
      if (side == -1) g_hi *= 0.5;
      side = -1;
    } else {
      hi = theta, g_hi = g;
      if (side == 1) g_lo *= 0.5;
      side = 1;
    }
  }
  return theta;
}

/// Newton steps on G(r + v dt + a dt^2 / 2) = 0 from a state close to the crossing; returns the
/// state at the root.
BallisticState newton_to_surface(const BallisticState& s, const Vec3& a,
                                 const math::Ellipsoid& shape) {
  const double a2 = shape.a_m * shape.a_m, b2 = shape.b_m() * shape.b_m();
  double dt = 0.0;
  for (int i = 0; i < 4; ++i) {
    const Vec3 r = s.r_eci_m + s.v_eci_m_s * dt + 0.5 * a * dt * dt;
    const Vec3 v = s.v_eci_m_s + a * dt;
    const double g = ellipsoid_function(r, shape);
    const double dg = 2 * (r.x() * v.x() + r.y() * v.y()) / a2 + 2 * r.z() * v.z() / b2;
    if (dg == 0.0) break;
    dt -= g / dg;
  }
  return {s.t_s + dt, s.r_eci_m + s.v_eci_m_s * dt + 0.5 * a * dt * dt, s.v_eci_m_s + a * dt};
}

/// An upper bound for a vacuum step that need not reach far below the surface: descending, 1.5
/// times the time to fall the altitude at the present vertical speed (altitude ~ a G / 2 for
/// small G), at least 1 s; infinity when climbing. A step ending deep inside the earth would
/// spend accuracy (and rejected steps) on an arc that is never used. Not for flights with drag,
/// whose descent slows: there it would only shorten the steps.
double time_to_surface_bound_s(const Vec6& y, const math::Ellipsoid& shape) {
  const Vec3 r = y.head<3>(), v = y.tail<3>();
  const double radial_speed = r.dot(v) / r.norm();
  if (radial_speed >= 0) return std::numeric_limits<double>::infinity();
  const double alt_m = 0.5 * shape.a_m * ellipsoid_function(r, shape);
  return std::max(1.0, 1.5 * alt_m / -radial_speed);
}

BallisticState to_state(double t, const Vec6& y) {
  return {t, y.head<3>(), y.tail<3>()};
}

/// The crossing inside the accepted step (t0, y0, f0) -> (t0 + h, s): the root of G on the
/// continuous extension, then Newton on the local Taylor expansion from there.
BallisticState locate_crossing(Rhs& rhs, double t0, const Vec6& y0, const Vec6& f0, const Step& s,
                               double h) {
  const DenseOutput dense(y0, f0, s, h);
  const math::Ellipsoid& shape = rhs.env.shape;
  const double theta = crossing_fraction(dense, ellipsoid_function(y0.head<3>(), shape),
                                         ellipsoid_function(s.y.head<3>(), shape), shape);
  const double t = t0 + theta * h;
  const Vec6 y = dense.state(theta);
  return newton_to_surface(to_state(t, y), rhs(t, y).tail<3>(), shape);
}

}  // namespace

DragModel::~DragModel() = default;

double ellipsoid_function(const Vec3& r, const math::Ellipsoid& shape) {
  const double a = shape.a_m, b = shape.b_m();
  return (r.x() * r.x() + r.y() * r.y()) / (a * a) + r.z() * r.z() / (b * b) - 1.0;
}

Vec3 ballistic_acceleration(const BallisticEnvironment& env, const DragModel* drag, double mass_kg,
                            double t_s, const Vec3& r, const Vec3& v) {
  Vec3 acc = env.gravity->acceleration(r);
  if (drag == nullptr || env.atmosphere == nullptr || mass_kg <= 0) return acc;
  // Altitude and latitude do not depend on the rotation about z: the geodetic frame of the
  // ECI position is the local frame turned by the rotation angle, which the wind needs.
  const math::GeodeticFrame frame = math::geodetic_frame_from_ecef(r, env.shape);
  const double alt = frame.position.alt_m;
  const env::Atmosphere& atm = *env.atmosphere;
  if (alt > atm.max_altitude_m() && !atm.vacuum_above_top()) return acc;
  const env::AtmosphereSample air = atm.at(std::max(alt, atm.min_altitude_m()));
  if (!(air.density_kg_m3 > 0)) return acc;
  Vec3 v_air = v - Vec3(0, 0, env.rotation_rate_rad_s).cross(r);
  if (env.wind != nullptr) {
    const Mat3 c_ned_eci =
        math::dcm_ned_from_ecef(frame.sin_lat, frame.cos_lat, frame.sin_lon, frame.cos_lon);
    v_air -= c_ned_eci.transpose() * env.wind->velocity_ned_m_s(alt, t_s);
  }
  const double speed = v_air.norm();
  if (speed == 0.0) return acc;
  double sound = air.speed_of_sound_m_s;
  if (!std::isfinite(sound)) {
    sound = env::ideal_gas_speed_of_sound_m_s(air.temperature_k, air.molecular_weight_kg_kmol);
  }
  AirState state;
  state.airspeed_m_s = speed;
  state.qbar_pa = 0.5 * air.density_kg_m3 * speed * speed;
  state.mach = std::isfinite(sound) && sound > 0 ? speed / sound : 0.0;
  state.altitude_m = alt;
  const double drag_n = state.qbar_pa * drag->drag_area_m2(state);
  return acc - (drag_n / (mass_kg * speed)) * v_air;
}

GroundCrossing fly_to_ground(const BallisticEnvironment& env, const BallisticState& start,
                             double mass_kg, const DragModel* drag, const BallisticOptions& o,
                             std::vector<BallisticState>* track) {
  Rhs rhs{env, drag, mass_kg};
  GroundCrossing out;
  double t = start.t_s;
  Vec6 y;
  y << start.r_eci_m, start.v_eci_m_s;
  if (track != nullptr) track->push_back(start);
  if (ellipsoid_function(start.r_eci_m, env.shape) <= 0.0) {
    out.reached = true;
    out.state = start;
    return out;
  }
  Vec6 f = rhs(t, y);
  double h = o.first_step_s;
  const double t_end = start.t_s + o.max_duration_s;
  while (t < t_end) {
    h = std::min({h, o.max_step_s, t_end - t});
    if (drag == nullptr) h = std::min(h, time_to_surface_bound_s(y, env.shape));
    const Step s = dp_step(rhs, t, y, f, h, o);
    // The step factor 0.9 err^(-1/4): the fifth-order controller's exponent 1/5 rounded to
    // 1/4, which two square roots give (cheaper than pow; a little more cautious when growing).
    const double grow = s.error > 0 ? 0.9 / std::sqrt(std::sqrt(s.error)) : 5.0;
    if (s.error > 1.0 && h > 1e-6) {
      h *= std::max(0.2, grow);
      continue;
    }
    if (out.steps++ == 0) out.first_step_s = h;
    if (ellipsoid_function(s.y.head<3>(), env.shape) <= 0.0) {
      out.reached = true;
      out.state = locate_crossing(rhs, t, y, f, s, h);
      if (track != nullptr) track->push_back(out.state);
      out.evaluations = rhs.evaluations;
      return out;
    }
    t += h;
    y = s.y;
    f = s.f;
    if (track != nullptr) track->push_back(to_state(t, y));
    h *= std::clamp(grow, 0.2, 2.0);
  }
  out.state = to_state(t, y);
  out.evaluations = rhs.evaluations;
  return out;
}

}  // namespace simspace::safety
