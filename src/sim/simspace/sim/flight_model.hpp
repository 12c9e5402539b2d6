#pragma once
/// The per-step computation of a flight (paper figure 1) as blocks over one workspace: the
/// variables, the blocks of each phase, the discrete state that changes only at phase
/// transitions, and the ode::System that the integrators step.

#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "simspace/math/types.hpp"
#include "simspace/ode/system.hpp"
#include "simspace/dynamics/earth_position_block.hpp"
#include "simspace/dynamics/flight_variables.hpp"
#include "simspace/flow/block.hpp"
#include "simspace/flow/discrete_state.hpp"
#include "simspace/flow/sequencer.hpp"
#include "simspace/flow/tangent.hpp"
#include "simspace/flow/variables.hpp"
#include "simspace/sim/mission.hpp"
#include "simspace/sim/motion_model.hpp"

namespace simspace::sim {

// The flight's vocabulary and workspace types, by their short names in sim.
using dynamics::FlightVariables;
using flow::Block;
using flow::DiscreteState;
using flow::Sequence;
using flow::VariableRegistry;
using flow::VarId;
using flow::Workspace;

/// The immutable part of a flight: mission, motion model, variables and state layout. One per
/// mission; shared by every run of it.
class FlightModel {
 public:
  explicit FlightModel(std::shared_ptr<const MissionConfig> mission);

  const MissionConfig& mission() const noexcept { return *mission_; }
  const VariableRegistry& registry() const noexcept { return registry_; }
  const FlightVariables& vars() const noexcept { return vars_; }
  const StateLayout& layout() const noexcept { return layout_; }
  /// The integrated variables and where they sit in the state vector.
  const std::vector<StateSlot>& slots() const noexcept { return slots_; }
  /// What differs between a 3-DOF and a 6-DOF flight (motion_model.hpp).
  const MotionModel& motion() const noexcept { return *motion_; }
  bool six_dof() const noexcept { return mission_->simulation.dof == Dof::six; }
  /// The variables with values at the start of every evaluation (integrator state, clock).
  const std::vector<VarId>& initially_known() const noexcept { return initially_known_; }
  /// ECI -> launch-inertial DCM (launch-site NED at t = 0, frozen in inertial space).
  const Mat3& dcm_launch_i_from_eci() const noexcept { return dcm_launch_i_from_eci_; }
  /// The earth's rotation (environment.rotation_rate, rotation_angle_at_epoch).
  const dynamics::EarthRotation& earth_rotation() const noexcept { return earth_rotation_; }
  /// Earth rotation angle at mission time t [rad].
  double rotation_angle_rad(double t_s) const { return earth_rotation_.angle_rad(t_s); }

 private:
  std::shared_ptr<const MissionConfig> mission_;
  std::unique_ptr<const MotionModel> motion_;
  VariableRegistry registry_;
  FlightVariables vars_;
  StateLayout layout_;
  std::vector<StateSlot> slots_;
  std::vector<VarId> initially_known_;
  Mat3 dcm_launch_i_from_eci_ = Mat3::Identity();
  dynamics::EarthRotation earth_rotation_;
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
  BlockList blocks_;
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

  /// f(t, x) into dxdt and its tangents along the m columns of (dt, dx) into d_dxdt (n x m):
  /// f_t dt + f_x dx + f_instants d_instants, through the phase's blocks (flow/tangent.hpp:
  /// exact where a block has an exact tangent, central differences of the block otherwise).
  /// `instants` are the tangents of the discrete state's instants (the phase's start time,
  /// the ignition times, the start attitude; t_phase = t - start).
  void tangent_derivatives(double t, const VecX& x, const RowVecX& dt, const MatX& dx,
                           const flow::DiscreteTangent& instants, VecX& dxdt, MatX& d_dxdt,
                           const flow::TangentOptions& options = {});
  /// Evaluates with `ds` as the discrete state instead of the phase's, and t_phase from its
  /// phase start (until set_phase or use_discrete again; forgets the memo): the phase's
  /// blocks with moved instants.
  void use_discrete(const DiscreteState& ds);
  /// The tangents of every variable at the last tangent_derivatives call (NumericalError
  /// before the first).
  const flow::TangentWorkspace& tangent() const;

  /// Runs the current phase's sequence at (t, x); the workspace then holds every variable.
  /// When (t, x) equals the pair of the previous evaluation, bit for bit, and the discrete
  /// state has the same version (DiscreteState::version), the workspace already holds its
  /// values and the sequence is not run again (a per-run memo: the one-step methods
  /// evaluate f at the end of each step and the event functions then ask for the same point).
  /// The sequence has no previous-step values in a flight (`simspace plan`: loops none), so a
  /// second run at the same (t, x) would give the same values. Throws NumericalError when no
  /// phase is set and InputError when x does not have dimension() components.
  void evaluate(double t, const VecX& x);
  /// Computes `outputs` only at (t, x): runs the blocks they need (Sequence::blocks_for) and
  /// checks what each wrote as check_finite does (require_finite_outputs). The outputs then
  /// hold evaluate's values, bit for bit; other variables may be stale, so the memo is
  /// forgotten (unless it already held (t, x), when nothing runs). A block that throws is
  /// diagnosed as evaluate does. For samples that read a few variables between the
  /// integrator's points (an optimiser's dynamic pressure on the output grid).
  void evaluate_outputs(double t, const VecX& x, std::span<const VarId> outputs);
  /// Sets the phase whose sequence evaluate runs; forgets the memo.
  void set_phase(const PhaseComputation* phase, double phase_start_s);
  const Workspace& workspace() const noexcept { return ws_; }
  const FlightModel& model() const noexcept { return model_; }

  /// Checks every variable the current phase's blocks wrote at the last evaluation (those not
  /// marked VariableRegistry::allow_undefined) and throws NumericalError naming the first
  /// non-finite one, the block that wrote it (the first in evaluation order: its inputs were
  /// finite), the mission keys that configure that block (flight_diagnosis.hpp) and the time
  /// `t_s`. evaluate checks the derivatives on every call and calls this when one is not
  /// finite; the trajectory calls it at every output row.
  void check_finite(double t_s) const;

 private:
  void load(double t, const VecX& x);
  /// Whether the workspace holds the evaluation at (t, x) and the current discrete state.
  bool memo_holds(double t, const VecX& x) const;
  /// evaluate and check_finite at (t, x): where a block of evaluate_outputs threw.
  void full_sample(double t, const VecX& x);
  /// The slow path of check_finite: finds and reports the first non-finite value.
  [[noreturn]] void report_non_finite(double t_s) const;
  /// The slow path of a block that threw (a NaN reaching a model that checks its inputs, a
  /// table out of range): runs the evaluation at (t, x) again block by block, checking each
  /// block's outputs as soon as it has run, and throws NumericalError at the first non-finite
  /// state or output, or at the first block that throws (its message, with the block and its
  /// keys). Returns only if nothing fails the second time.
  void diagnose(double t_s, const VecX& x);
  /// `block` threw `what` in diagnose: throws NumericalError naming the block, and, if one of
  /// its inputs is not finite (a NaN that reached a model checking its inputs), where that
  /// value came from: the block that wrote it from finite inputs (origin).
  [[noreturn]] void report_failed_block(const Block& block, const char* what, double t_s) const;
  /// The first block, following the writers of the non-finite reads of `block` back, that wrote
  /// a non-finite value from finite inputs; sets `var` to that value's variable. Null when the
  /// reads of `block` are finite (or come from the state).
  const Block* origin(const Block& block, VarId& var) const;
  /// Throws NumericalError if a variable `block` writes is not finite (report_non_finite).
  void require_finite_outputs(const Block& block, double t_s) const;
  /// "block 'atmosphere' (configured by environment.atmosphere (us76))".
  std::string describe(const Block& block) const;
  const FlightModel& model_;
  Workspace ws_;
  std::optional<flow::TangentWorkspace> tangent_;  ///< sized at the first tangent evaluation
  std::size_t derivatives_offset_;  // first workspace slot of the derivatives (to the end)
  std::size_t t_phase_offset_;
  /// One integrated variable's workspace slots (state, derivative) and state-vector range.
  struct StateCopy {
    std::size_t state;
    std::size_t derivative;
    int x_offset;
    int size;
  };
  std::vector<StateCopy> copies_;  // from FlightModel::slots(), resolved once
  const PhaseComputation* phase_ = nullptr;
  /// (offset, size) of the workspace slots check_finite scans, set with the phase.
  std::vector<std::pair<std::size_t, std::size_t>> finite_slots_;
  /// evaluate_outputs' last subset: the outputs it was asked for and their blocks, in the
  /// current phase (set_phase forgets it: a later phase may even be made at the address of
  /// the one destroyed).
  struct OutputBlocks {
    std::vector<VarId> outputs;
    std::vector<const Block*> blocks;
  };
  OutputBlocks output_blocks_;
  double phase_start_s_ = 0.0;
  bool memo_valid_ = false;  // ws_ holds the values at (memo_t_s_, memo_x_)
  double memo_t_s_ = 0.0;
  std::uint64_t memo_version_ = 0;  // DiscreteState::version of the memo (ws_.discrete())
  VecX memo_x_;  // sized once, at construction
};

/// Initial integrator state from the mission's initial conditions (at mission time 0).
VecX initial_state(const FlightModel& model);

}  // namespace simspace::sim
