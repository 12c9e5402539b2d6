#pragma once
/// The per-step computation of a flight (paper figure 1) as blocks over one workspace: the
/// variables, the blocks of each phase, the discrete state that changes only at phase
/// transitions, and the ode::System that the integrators step.

#include <memory>
#include <vector>

#include "simspace/math/types.hpp"
#include "simspace/ode/system.hpp"
#include "simspace/sim/block.hpp"
#include "simspace/sim/discrete_state.hpp"
#include "simspace/sim/mission.hpp"
#include "simspace/sim/sequencer.hpp"
#include "simspace/sim/variables.hpp"

namespace simspace::vehicle {
class AttachedMassModel;
}  // namespace simspace::vehicle

namespace simspace::sim {

/// Handles of the flight variables. Each is declared with its name, SI unit and a description
/// naming its frame (declare() in flight_model.cpp); `simspace plan` lists what every block
/// reads and writes.
struct FlightVariables {
  // integrator state (known at the start of every evaluation: the set I_0 of §2.6)
  VarId t_phase, r_eci, v_eci, q_body_from_eci, omega_body, propellant, gimbal;
  // earth-relative kinematics
  VarId r_ecef, v_ecef, latitude, longitude, altitude, dcm_ned_from_eci, v_ned;
  // atmosphere, wind, air data
  VarId temperature, pressure, density, speed_of_sound, wind_ned, v_air_ned, airspeed, mach, qbar;
  // attitude and incidence
  VarId dcm_body_from_eci, v_air_body, alpha, beta, alpha_p, alpha_y, alpha_total, omega_air_body;
  // mass and propulsion
  VarId mass, cg_body, inertia_body, inertia_rate_body, thrust_force_body, thrust_moment_body,
      thrust, mass_flow, jet_exit_body, propellant_rate;
  // forces and moments
  VarId aero_force_body, aero_moment_body, aero_moment_rate_free_body, aero_moment_per_rate,
      wind_rate_ned, incidence_rates, gravity_eci, cmd_dcm_body_from_eci, cmd_omega_body,
      control_force_body, control_moment_body, jet_force_body, jet_moment_body;
  // derivatives
  VarId d_r, d_v, d_q, d_omega, d_propellant, d_gimbal;
};

/// Layout of the integrator state vector (docs/conventions.md).
struct StateLayout {
  int r = 0, v = 3, q = -1, omega = -1, propellant = 6;
  int tanks = 0;
  int gimbal = -1;  ///< 6-DOF: gimbal pitch and yaw angles [rad] of the thrust-vector actuator
  int size = 6;
};

/// The immutable part of a flight: mission, variables and state layout. One per mission;
/// shared by every run of it.
class FlightModel {
 public:
  explicit FlightModel(std::shared_ptr<const MissionConfig> mission);

  const MissionConfig& mission() const noexcept { return *mission_; }
  const VariableRegistry& registry() const noexcept { return registry_; }
  const FlightVariables& vars() const noexcept { return vars_; }
  const StateLayout& layout() const noexcept { return layout_; }
  bool six_dof() const noexcept { return mission_->simulation.dof == Dof::six; }
  /// The variables with values at the start of every evaluation (integrator state, clock).
  const std::vector<VarId>& initially_known() const noexcept { return initially_known_; }
  /// ECI -> launch-inertial DCM (launch-site NED at t = 0, frozen in inertial space).
  const Mat3& dcm_launch_i_from_eci() const noexcept { return dcm_launch_i_from_eci_; }
  /// Earth rotation angle at mission time t [rad].
  double rotation_angle_rad(double t_s) const;

 private:
  std::shared_ptr<const MissionConfig> mission_;
  VariableRegistry registry_;
  FlightVariables vars_;
  StateLayout layout_;
  std::vector<VarId> initially_known_;
  Mat3 dcm_launch_i_from_eci_ = Mat3::Identity();
};

/// The blocks of one phase and their order (computed once, at phase start).
class PhaseComputation {
 public:
  PhaseComputation(const FlightModel& model, const PhaseConfig& phase,
                   const DiscreteState& discrete);
  ~PhaseComputation();
  const Sequence& sequence() const noexcept { return *sequence_; }
  /// The discrete state the blocks read (not owned; outlives the computation).
  const DiscreteState& discrete() const noexcept { return *discrete_; }

 private:
  const DiscreteState* discrete_;
  std::unique_ptr<vehicle::AttachedMassModel> mass_model_;  ///< of the phase's attached parts
  std::vector<std::unique_ptr<Block>> blocks_;
  std::unique_ptr<Sequence> sequence_;
};

/// The ode::System of a run: copies the state into the workspace, runs the phase's sequence
/// and returns the derivatives. One per run (it owns the mutable workspace).
class FlightSystem final : public ode::System {
 public:
  explicit FlightSystem(const FlightModel& model);
  int dimension() const override { return model_.layout().size; }
  int second_order_size() const override { return 3; }
  void derivatives(double t, const VecX& x, VecX& dxdt) override;

  /// Runs the current phase's sequence at (t, x); the workspace then holds every variable.
  /// When (t, x) equals the pair of the previous evaluation, bit for bit, and the discrete
  /// state has the same version (DiscreteState::version), the workspace already holds its
  /// values and the sequence is not run again (a per-run memo: the one-step methods
  /// evaluate f at the end of each step and the event functions then ask for the same point).
  /// The sequence has no previous-step values in a flight (`simspace plan`: loops none), so a
  /// second run at the same (t, x) would give the same values. Throws NumericalError when no
  /// phase is set and InputError when x does not have dimension() components.
  void evaluate(double t, const VecX& x);
  /// Sets the phase whose sequence evaluate runs; forgets the memo.
  void set_phase(const PhaseComputation* phase, double phase_start_s);
  const Workspace& workspace() const noexcept { return ws_; }
  const FlightModel& model() const noexcept { return model_; }

  /// Checks every variable the current phase's blocks wrote at the last evaluation (those not
  /// marked VariableRegistry::allow_undefined) and throws NumericalError naming the first
  /// non-finite one, the block that wrote it (the first in evaluation order: its inputs were
  /// finite) and the time `t_s`. evaluate checks the derivatives on every call and calls this
  /// when one is not finite; the trajectory calls it at every output row.
  void check_finite(double t_s) const;

 private:
  void load(double t, const VecX& x);
  const FlightModel& model_;
  Workspace ws_;
  std::size_t derivatives_offset_;  // first workspace slot of the derivatives (to the end)
  const PhaseComputation* phase_ = nullptr;
  double phase_start_s_ = 0.0;
  bool memo_valid_ = false;  // ws_ holds the values at (memo_t_s_, memo_x_)
  double memo_t_s_ = 0.0;
  std::uint64_t memo_version_ = 0;  // DiscreteState::version of the memo
  VecX memo_x_;  // sized once, at construction
};

/// Initial integrator state from the mission's initial conditions (at mission time 0).
VecX initial_state(const FlightModel& model);

}  // namespace simspace::sim
