/// The translational and rotational (6-DOF) motion: the state adds the attitude quaternion,
/// the body rate and the gimbal angles; the phase adds the attitude kinematics, the control law
/// and its actuator, jet damping, the inertia rate and the rotational equation.

#include <memory>

#include "simspace/dynamics/attitude_block.hpp"
#include "simspace/dynamics/equations_of_motion.hpp"
#include "simspace/dynamics/jet_damping_block.hpp"
#include "simspace/dynamics/mass_properties_block.hpp"
#include "simspace/flow/access.hpp"
#include "simspace/guidance/control_block.hpp"
#include "simspace/guidance/steering_block.hpp"
#include "simspace/math/rotations.hpp"
#include "simspace/sim/flight_model.hpp"
#include "simspace/sim/motion_model.hpp"

namespace simspace::sim {
namespace {

class SixDofMotion final : public MotionModel {
 public:
  void declare_state(flow::VariableRegistry& reg, dynamics::FlightVariables& v) const override {
    dynamics::declare_rotational_state(reg, v);
  }
  void declare_derivatives(flow::VariableRegistry& reg,
                           dynamics::FlightVariables& v) const override {
    dynamics::declare_rotational_derivatives(reg, v);
  }

  StateLayout layout(int tanks) const override {
    StateLayout l;
    l.q = 6;
    l.omega = 10;
    l.propellant = 13;
    l.tanks = tanks;
    l.gimbal = l.propellant + tanks;
    l.size = l.gimbal + 2;
    return l;
  }

  std::vector<StateSlot> extra_slots(const dynamics::FlightVariables& v,
                                     const StateLayout& l) const override {
    return {{v.q_body_from_eci, v.d_q, l.q}, {v.omega_body, v.d_omega, l.omega},
            {v.gimbal, v.d_gimbal, l.gimbal}};
  }

  std::vector<flow::VarId> forces(const dynamics::FlightVariables& v) const override {
    return {v.thrust_force_body, v.aero_force_body, v.control_force_body, v.jet_force_body};
  }

  Vec3 body_rate_rad_s(const flow::Workspace& ws,
                       const dynamics::FlightVariables& v) const override {
    return flow::get3(ws, v.omega_body);
  }

  dynamics::AeroWiring aero_wiring(const PhaseConfig& phase) const override {
    return {.body_rate = true,
            .incidence_rate_terms = phase.aero && phase.aero->uses_incidence_rates()};
  }

  void add_blocks(const PhaseSetup& setup, BlockList& blocks) const override;

  void set_initial_rotation(const FlightModel& model, const Mat3& dcm_body_from_eci,
                            VecX& x) const override {
    const StateLayout& l = model.layout();
    const InitialStateConfig& ic = model.mission().initial;
    const Quat q = math::quat_from_dcm(dcm_body_from_eci);
    x.segment<4>(l.q) << q.w(), q.x(), q.y(), q.z();
    Vec3 omega = ic.omega_body_rad_s;
    if (ic.omega_relative_to_earth) {
      omega += dcm_body_from_eci * Vec3(0, 0, model.mission().environment.rotation_rate_rad_s);
    }
    x.segment<3>(l.omega) = omega;
  }

  Mat3 phase_start_attitude(const FlightModel& model, std::size_t, VecX& x,
                            const flow::Workspace&) const override {
    const int q0 = model.layout().q;
    x.segment<4>(q0).normalize();
    return math::dcm_from_quat(Quat(x[q0], x[q0 + 1], x[q0 + 2], x[q0 + 3]));
  }
};

void SixDofMotion::add_blocks(const PhaseSetup& setup, BlockList& blocks) const {
  const FlightModel& model = setup.model;
  const PhaseConfig& phase = setup.phase;
  const dynamics::FlightVariables& v = model.vars();
  const MissionConfig& m = model.mission();
  const double omega_e = m.environment.rotation_rate_rad_s;
  blocks.push_back(std::make_unique<dynamics::AttitudeBlock>(v));
  blocks.push_back(std::make_unique<dynamics::AirRelativeRatesBlock>(v, omega_e));
  blocks.push_back(std::make_unique<guidance::SteeringCommandBlock>(
      v, guidance::SteeringSetup{phase.steering, model.dcm_launch_i_from_eci(), omega_e}));
  blocks.push_back(std::make_unique<guidance::ControlBlock>(
      v, phase.control, m.simulation.actuator_time_constant_s));
  blocks.push_back(std::make_unique<dynamics::JetDampingBlock>(v, phase.jet_damping));
  const bool inertia_rate_term = m.simulation.inertia_rate_term;
  if (inertia_rate_term) {
    blocks.push_back(std::make_unique<dynamics::InertiaRateBlock>(v, setup.mass_model,
                                                                  m.vehicle->tank_count()));
  }
  blocks.push_back(std::make_unique<dynamics::RotationalMotion>(
      v,
      std::vector<flow::VarId>{v.thrust_moment_body, v.aero_moment_body, v.control_moment_body,
                               v.jet_moment_body},
      inertia_rate_term));
}

}  // namespace

std::unique_ptr<const MotionModel> make_six_dof_motion() {
  return std::make_unique<SixDofMotion>();
}

}  // namespace simspace::sim
