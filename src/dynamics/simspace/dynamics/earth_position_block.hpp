#pragma once
/// Earth-relative kinematics (paper §2.1, figure 1 frames): ECEF position and velocity,
/// geodetic latitude, longitude and altitude, and the local NED frame at the sub-vehicle point.

#include "simspace/dynamics/flight_variables.hpp"
#include "simspace/flow/block.hpp"
#include "simspace/math/geodetic.hpp"

namespace simspace::dynamics {

/// The earth's rotation: rate and the ECEF-from-ECI angle at t = 0.
struct EarthRotation {
  double rate_rad_s = 0.0;            ///< omega_e about the z axis
  double angle_at_epoch_rad = 0.0;    ///< ECEF x from ECI x at t = 0
  /// The rotation angle at mission time t [rad] (math::earth_rotation_angle_rad).
  double angle_rad(double t_s) const;
};

/// Block "earth_position": reads r_eci, v_eci; writes r_ecef, v_ecef (= C (v - w_e x r), the
/// paper's eq. 4-6), latitude, longitude, altitude above `shape` (math::geodetic_from_ecef),
/// dcm_ned_from_eci and v_ned.
class EarthPositionBlock final : public flow::Block {
 public:
  EarthPositionBlock(const FlightVariables& v, EarthRotation rotation, math::Ellipsoid shape);

 private:
  bool uses_instants() const noexcept override { return false; }  // the time alone
  void do_evaluate(double t_s, flow::Workspace& ws) const override;
  FlightVariables v_;
  EarthRotation rotation_;
  math::Ellipsoid shape_;
};

}  // namespace simspace::dynamics
