#pragma once
/// Guidance as blocks of the flight (paper §2.3): a steering law evaluated on the flight
/// variables. In a translational (3-DOF) flight the command is the attitude; in a 6-DOF flight
/// it is the reference of the control law.

#include <memory>

#include "simspace/dynamics/flight_variables.hpp"
#include "simspace/flow/block.hpp"
#include "simspace/guidance/steering.hpp"

namespace simspace::guidance {

/// What both steering blocks need besides the flight variables.
struct SteeringSetup {
  std::shared_ptr<const SteeringLaw> law;  ///< null: hold the current attitude (6-DOF only)
  Mat3 dcm_launch_i_from_eci = Mat3::Identity();
  double earth_rate_rad_s = 0.0;
};

/// Block "guidance" of a 3-DOF flight: reads t_phase, dcm_ned_from_eci, r_eci, v_eci,
/// v_air_ned and the attitude at phase start (discrete state); writes dcm_body_from_eci, the
/// law's command. InputError (key phases.<phase>.guidance) without a law.
class AttitudeSteeringBlock final : public flow::Block {
 public:
  AttitudeSteeringBlock(const dynamics::FlightVariables& v, SteeringSetup setup,
                        const std::string& phase_name);

 private:
  void do_evaluate(double t_s, flow::Workspace& ws) const override;
  dynamics::FlightVariables v_;
  SteeringSetup setup_;
};

/// Block "guidance" of a 6-DOF flight: reads what AttitudeSteeringBlock reads and the attitude,
/// body rate and gravity; writes cmd_dcm_body_from_eci and cmd_omega_body. Without a law the
/// command is the current attitude and rate (no control moment).
class SteeringCommandBlock final : public flow::Block {
 public:
  SteeringCommandBlock(const dynamics::FlightVariables& v, SteeringSetup setup);

 private:
  void do_evaluate(double t_s, flow::Workspace& ws) const override;
  dynamics::FlightVariables v_;
  SteeringSetup setup_;
};

}  // namespace simspace::guidance
