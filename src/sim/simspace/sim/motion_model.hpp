#pragma once
/// The kind of motion a flight integrates: translational only (3-DOF, the attitude is the
/// guidance command) or translational and rotational (6-DOF). Everything that differs between
/// the two lives in one MotionModel implementation each, chosen once per mission
/// (make_motion_model): the rotational state and its variables, the blocks only a rotating body
/// has (attitude, control, jet damping, the rotational equation), the forces the translational
/// equation sums and the attitude a phase starts from. The effects themselves do not know.

#include <memory>
#include <vector>

#include "simspace/dynamics/aerodynamics_block.hpp"
#include "simspace/dynamics/flight_variables.hpp"
#include "simspace/flow/block.hpp"
#include "simspace/flow/variables.hpp"
#include "simspace/math/types.hpp"
#include "simspace/sim/mission.hpp"
#include "simspace/vehicle/attached_mass_model.hpp"

namespace simspace::sim {

class FlightModel;

/// Layout of the integrator state vector (docs/conventions.md).
struct StateLayout {
  int r = 0, v = 3, q = -1, omega = -1, propellant = 6;
  int tanks = 0;
  int gimbal = -1;  ///< 6-DOF: gimbal pitch and yaw angles [rad] of the thrust-vector actuator
  int size = 6;
};

/// One integrated variable: its flight variable, that of its derivative, and its first
/// component in the state vector.
struct StateSlot {
  flow::VarId state;
  flow::VarId derivative;
  int offset = 0;
};

/// The blocks of one phase, in the order they were added (the sequencer orders them).
using BlockList = std::vector<std::unique_ptr<flow::Block>>;

/// What the blocks of one phase are built from.
struct PhaseSetup {
  const FlightModel& model;
  const PhaseConfig& phase;
  /// The mass model of the parts attached while the phase flies.
  std::shared_ptr<const vehicle::AttachedMassModel> mass_model;
};

/// Interface of the two kinds of motion (header comment).
class MotionModel {
 public:
  virtual ~MotionModel();
  /// Declares the variables of the rotational state (none for 3-DOF).
  virtual void declare_state(flow::VariableRegistry& reg, dynamics::FlightVariables& v) const = 0;
  /// Declares the derivatives of that state, after the translational derivatives.
  virtual void declare_derivatives(flow::VariableRegistry& reg,
                                   dynamics::FlightVariables& v) const = 0;
  /// The state layout for `tanks` propellant masses (at least 1).
  virtual StateLayout layout(int tanks) const = 0;
  /// The integrated variables of this motion beyond position, velocity and propellant.
  virtual std::vector<StateSlot> extra_slots(const dynamics::FlightVariables& v,
                                             const StateLayout& layout) const = 0;
  /// The body forces the translational equation sums.
  virtual std::vector<flow::VarId> forces(const dynamics::FlightVariables& v) const = 0;
  /// The body's rate relative to inertial space, body axes [rad/s], after an evaluation into
  /// `ws`: the integrated rate, or zero for a translational flight (the outputs' p, q, r).
  virtual Vec3 body_rate_rad_s(const flow::Workspace& ws,
                               const dynamics::FlightVariables& v) const = 0;
  /// How the aerodynamic block of `phase` is wired (a body rate and incidence-rate terms exist
  /// only for a rotating body).
  virtual dynamics::AeroWiring aero_wiring(const PhaseConfig& phase) const = 0;
  /// Adds the blocks of this motion to a phase: guidance and, for a rotating body, attitude,
  /// air-relative rates, inertia rate, control, jet damping and the rotational equation.
  virtual void add_blocks(const PhaseSetup& setup, BlockList& blocks) const = 0;
  /// Writes the initial rotational state (attitude `dcm_body_from_eci`, the mission's initial
  /// body rates) into x; nothing for 3-DOF.
  virtual void set_initial_rotation(const FlightModel& model, const Mat3& dcm_body_from_eci,
                                    VecX& x) const = 0;
  /// The attitude [ECI -> body] that phase `phase_index` starts from: the integrated attitude
  /// (re-normalised in x) for a rotating body; for 3-DOF the last command, read from `ws` (the
  /// mission's initial attitude for the first phase).
  virtual Mat3 phase_start_attitude(const FlightModel& model, std::size_t phase_index, VecX& x,
                                    const flow::Workspace& ws) const = 0;
};

/// The MotionModel of `dof`.
std::unique_ptr<const MotionModel> make_motion_model(Dof dof);

/// The mission's initial attitude [ECI -> body] (its Euler angles from local NED at t = 0).
Mat3 initial_attitude(const FlightModel& model);

}  // namespace simspace::sim
