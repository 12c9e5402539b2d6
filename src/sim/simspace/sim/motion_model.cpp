#include "simspace/sim/motion_model.hpp"

#include "simspace/math/frames.hpp"
#include "simspace/math/rotations.hpp"
#include "simspace/sim/flight_model.hpp"

namespace simspace::sim {

MotionModel::~MotionModel() = default;

std::unique_ptr<const MotionModel> make_three_dof_motion();
std::unique_ptr<const MotionModel> make_six_dof_motion();

std::unique_ptr<const MotionModel> make_motion_model(Dof dof) {
  return dof == Dof::six ? make_six_dof_motion() : make_three_dof_motion();
}

Mat3 initial_attitude(const FlightModel& model) {
  const InitialStateConfig& ic = model.mission().initial;
  const Mat3 c_body_ned =
      math::dcm_from_euler321(ic.euler_ned_rad[0], ic.euler_ned_rad[1], ic.euler_ned_rad[2]);
  return c_body_ned * math::dcm_ned_from_ecef(ic.position.lat_rad, ic.position.lon_rad) *
         math::dcm_ecef_from_eci(model.rotation_angle_rad(0.0));
}

}  // namespace simspace::sim
