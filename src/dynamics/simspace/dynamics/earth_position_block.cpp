#include "simspace/dynamics/earth_position_block.hpp"

#include "simspace/dynamics/air_data.hpp"
#include "simspace/flow/access.hpp"
#include "simspace/math/frames.hpp"

namespace simspace::dynamics {

using flow::get3;
using flow::put3;
using flow::put33;

double EarthRotation::angle_rad(double t_s) const {
  return math::earth_rotation_angle_rad(t_s, rate_rad_s, angle_at_epoch_rad);
}

EarthPositionBlock::EarthPositionBlock(const FlightVariables& v, EarthRotation rotation,
                                       math::Ellipsoid shape)
    : Block("earth_position"), v_(v), rotation_(rotation), shape_(shape) {
  for (VarId id : {v.r_eci, v.v_eci}) declare_read(id);
  for (VarId id : {v.r_ecef, v.v_ecef, v.latitude, v.longitude, v.altitude, v.dcm_ned_from_eci,
                   v.v_ned}) {
    declare_write(id);
  }
}

void EarthPositionBlock::do_evaluate(double t_s, flow::Workspace& ws) const {
  const Mat3 c_ecef_eci = math::dcm_ecef_from_eci(rotation_.angle_rad(t_s));
  const Vec3 r = get3(ws, v_.r_eci);
  const Vec3 r_ecef = c_ecef_eci * r;
  const Vec3 v_ecef =
      c_ecef_eci * earth_relative_velocity_eci(r, get3(ws, v_.v_eci), rotation_.rate_rad_s);
  const math::GeodeticFrame frame = math::geodetic_frame_from_ecef(r_ecef, shape_);
  const math::Geodetic& g = frame.position;
  const Mat3 c_ned_ecef =
      math::dcm_ned_from_ecef(frame.sin_lat, frame.cos_lat, frame.sin_lon, frame.cos_lon);
  put3(ws, v_.r_ecef) = r_ecef;
  put3(ws, v_.v_ecef) = v_ecef;
  ws.scalar(v_.latitude) = g.lat_rad;
  ws.scalar(v_.longitude) = g.lon_rad;
  ws.scalar(v_.altitude) = g.alt_m;
  put33(ws, v_.dcm_ned_from_eci) = c_ned_ecef * c_ecef_eci;
  put3(ws, v_.v_ned) = c_ned_ecef * v_ecef;
}

}  // namespace simspace::dynamics
