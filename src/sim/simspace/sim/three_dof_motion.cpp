/// The translational (3-DOF) motion: the attitude is the guidance command, so the state is
/// position, velocity and propellant, and the translational equation sums thrust and the
/// aerodynamic force.

#include <memory>

#include "simspace/flow/access.hpp"
#include "simspace/guidance/steering_block.hpp"
#include "simspace/sim/flight_model.hpp"
#include "simspace/sim/motion_model.hpp"

namespace simspace::sim {
namespace {

class ThreeDofMotion final : public MotionModel {
 public:
  void declare_state(flow::VariableRegistry&, dynamics::FlightVariables&) const override {}
  void declare_derivatives(flow::VariableRegistry&, dynamics::FlightVariables&) const override {}

  StateLayout layout(int tanks) const override {
    StateLayout l;
    l.tanks = tanks;
    l.size = l.propellant + tanks;
    return l;
  }

  std::vector<StateSlot> extra_slots(const dynamics::FlightVariables&,
                                     const StateLayout&) const override {
    return {};
  }

  std::vector<flow::VarId> forces(const dynamics::FlightVariables& v) const override {
    return {v.thrust_force_body, v.aero_force_body};
  }

  Vec3 body_rate_rad_s(const flow::Workspace&, const dynamics::FlightVariables&) const override {
    return Vec3::Zero();
  }

  dynamics::AeroWiring aero_wiring(const PhaseConfig&) const override { return {}; }

  void add_blocks(const PhaseSetup& s, BlockList& blocks) const override {
    guidance::SteeringSetup steering{s.phase.steering, s.model.dcm_launch_i_from_eci(),
                                     s.model.mission().environment.rotation_rate_rad_s};
    blocks.push_back(std::make_unique<guidance::AttitudeSteeringBlock>(
        s.model.vars(), std::move(steering), s.phase.name));
  }

  void set_initial_rotation(const FlightModel&, const Mat3&, VecX&) const override {}

  Mat3 phase_start_attitude(const FlightModel& model, std::size_t phase_index, VecX&,
                            const flow::Workspace& ws) const override {
    if (phase_index == 0) return initial_attitude(model);
    return flow::get33(ws, model.vars().dcm_body_from_eci);
  }
};

}  // namespace

std::unique_ptr<const MotionModel> make_three_dof_motion() {
  return std::make_unique<ThreeDofMotion>();
}

}  // namespace simspace::sim
