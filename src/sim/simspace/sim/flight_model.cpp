#include "simspace/sim/flight_model.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "simspace/core/error.hpp"
#include "simspace/dynamics/aerodynamics_block.hpp"
#include "simspace/dynamics/air_data_block.hpp"
#include "simspace/dynamics/atmosphere_block.hpp"
#include "simspace/dynamics/earth_position_block.hpp"
#include "simspace/dynamics/equations_of_motion.hpp"
#include "simspace/dynamics/gravity_block.hpp"
#include "simspace/dynamics/incidence_block.hpp"
#include "simspace/dynamics/incidence_rates_block.hpp"
#include "simspace/dynamics/mass_properties_block.hpp"
#include "simspace/dynamics/propulsion_block.hpp"
#include "simspace/dynamics/wind_block.hpp"
#include "simspace/env/atmosphere.hpp"
#include "simspace/math/frames.hpp"
#include "simspace/math/rotations.hpp"
#include "simspace/sim/flight_diagnosis.hpp"

namespace simspace::sim {

FlightModel::FlightModel(std::shared_ptr<const MissionConfig> mission)
    : mission_(std::move(mission)) {
  if (!mission_) throw InputError("mission", "no mission");
  if (!mission_->vehicle) throw InputError("vehicle", "the mission has no vehicle");
  if (!mission_->environment.gravity) throw InputError("environment.gravity", "missing");
  motion_ = make_motion_model(mission_->simulation.dof);
  earth_rotation_ = {mission_->environment.rotation_rate_rad_s,
                     mission_->environment.rotation_angle_at_epoch_rad};
  const int tanks = std::max(static_cast<int>(mission_->vehicle->tank_count()), 1);
  // The derivatives are declared last: FlightSystem checks them as one contiguous range.
  vars_ = dynamics::declare_flight_variables(registry_, tanks);
  motion_->declare_state(registry_, vars_);
  dynamics::declare_derivatives(registry_, vars_);
  motion_->declare_derivatives(registry_, vars_);
  layout_ = motion_->layout(tanks);
  slots_ = {{vars_.r_eci, vars_.d_r, layout_.r},
            {vars_.v_eci, vars_.d_v, layout_.v},
            {vars_.propellant, vars_.d_propellant, layout_.propellant}};
  for (const StateSlot& s : motion_->extra_slots(vars_, layout_)) slots_.push_back(s);
  initially_known_ = {vars_.t_phase};
  for (const StateSlot& s : slots_) initially_known_.push_back(s.state);
  const auto& site = mission_->launch.site;
  dcm_launch_i_from_eci_ = math::dcm_ned_from_ecef(site.lat_rad, site.lon_rad) *
                           math::dcm_ecef_from_eci(rotation_angle_rad(0.0));
}

// ---------------------------------------------------------------------------------------------

PhaseComputation::PhaseComputation(const FlightModel& model, const PhaseConfig& phase,
                                   const DiscreteState& discrete)
    : discrete_(&discrete) {
  const MissionConfig& m = model.mission();
  const FlightVariables& v = model.vars();
  const EnvironmentConfig& env = m.environment;
  const vehicle::Vehicle& veh = *m.vehicle;
  const MotionModel& motion = model.motion();
  // Parts are jettisoned only at phase transitions: the phase's attached configuration is
  // fixed, and its mass model precomputed.
  const PhaseSetup setup{model, phase,
                         std::make_shared<const vehicle::AttachedMassModel>(veh, discrete.attached())};
  auto add = [this](std::unique_ptr<Block> block) { blocks_.push_back(std::move(block)); };
  add(std::make_unique<dynamics::EarthPositionBlock>(v, model.earth_rotation(), env.shape));
  add(std::make_unique<dynamics::AtmosphereBlock>(v, env.atmosphere));
  add(std::make_unique<dynamics::WindBlock>(v, env.wind));
  add(std::make_unique<dynamics::AirDataBlock>(v));
  add(std::make_unique<dynamics::IncidenceBlock>(v));
  add(std::make_unique<dynamics::MassPropertiesBlock>(v, setup.mass_model, veh.tank_count()));
  add(std::make_unique<dynamics::PropulsionBlock>(v, veh));
  const dynamics::AeroWiring wiring = motion.aero_wiring(phase);
  add(std::make_unique<dynamics::AerodynamicsBlock>(v, phase.aero, wiring));
  if (wiring.incidence_rate_terms) {
    add(std::make_unique<dynamics::IncidenceRatesBlock>(v, env.wind, env.rotation_rate_rad_s));
    add(std::make_unique<dynamics::AeroMomentBlock>(v));
  }
  add(std::make_unique<dynamics::GravityBlock>(v, env.gravity));
  add(std::make_unique<dynamics::TranslationalMotion>(v, motion.forces(v)));
  motion.add_blocks(setup, blocks_);
  std::vector<const Block*> ptrs;
  for (const auto& b : blocks_) ptrs.push_back(b.get());
  sequence_ = std::make_unique<Sequence>(ptrs, model.registry(), model.initially_known());
}

PhaseComputation::~PhaseComputation() = default;

// ---------------------------------------------------------------------------------------------

FlightSystem::FlightSystem(const FlightModel& model)
    : model_(model),
      ws_(model.registry()),
      // The derivatives are the last variables declared: one contiguous range (declare()).
      derivatives_offset_(model.registry().offset(model.vars().d_r)),
      t_phase_offset_(model.registry().offset(model.vars().t_phase)),
      memo_x_(VecX::Zero(model.layout().size)) {
  const VariableRegistry& reg = model.registry();
  for (const StateSlot& s : model.slots()) {
    copies_.push_back({reg.offset(s.state), reg.offset(s.derivative), s.offset,
                       static_cast<int>(reg.size(s.state))});
  }
}

void FlightSystem::set_phase(const PhaseComputation* phase, double phase_start_s) {
  phase_ = phase;
  if (phase) ws_.set_discrete(phase->discrete());
  phase_start_s_ = phase_start_s;
  memo_valid_ = false;
  output_blocks_ = OutputBlocks{};  // its blocks belong to the phase before
  // The slots check_finite scans: what the phase's blocks write, less the variables that may
  // be undefined, adjacent slots merged.
  finite_slots_.clear();
  if (!phase) return;
  const VariableRegistry& reg = model_.registry();
  for (const Block* block : phase->sequence().blocks()) {
    for (VarId id : block->writes()) {
      if (reg.may_be_undefined(id)) continue;
      const std::size_t offset = reg.offset(id);
      const std::size_t size = reg.size(id);
      if (!finite_slots_.empty() &&
          finite_slots_.back().first + finite_slots_.back().second == offset) {
        finite_slots_.back().second += size;
      } else {
        finite_slots_.emplace_back(offset, size);
      }
    }
  }
}

void FlightSystem::load(double t, const VecX& x) {
  double* values = ws_.values().data();
  values[t_phase_offset_] = t - phase_start_s_;
  for (const StateCopy& c : copies_) std::copy_n(x.data() + c.x_offset, c.size, values + c.state);
}

void FlightSystem::evaluate(double t, const VecX& x) {
  if (!phase_) throw NumericalError("flight system evaluated before a phase was set");
  if (x.size() != memo_x_.size()) {
    throw InputError("x", "expected a state of " + std::to_string(memo_x_.size()) +
                              " components, got " + std::to_string(x.size()));
  }
  if (memo_holds(t, x)) return;
  memo_valid_ = false;  // stays so if the sequence throws part-way
  load(t, x);
  try {
    phase_->sequence().run(t, ws_);
  } catch (const NumericalError&) {
    diagnose(t, x);
    throw;
  } catch (const env::OutOfRange&) {
    diagnose(t, x);
    throw;
  }
  const std::span<const double> values = ws_.values();
  for (std::size_t i = derivatives_offset_; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) [[unlikely]] {
      check_finite(t);
      throw NumericalError(fmt::format("non-finite derivative at t = {} s", t));
    }
  }
  memo_t_s_ = t;
  memo_version_ = ws_.discrete().version();
  memo_x_ = x;  // same size: no allocation
  memo_valid_ = true;
}

void FlightSystem::evaluate_outputs(double t, const VecX& x, std::span<const VarId> outputs) {
  if (!phase_) throw NumericalError("flight system evaluated before a phase was set");
  if (memo_holds(t, x)) return;
  OutputBlocks& ob = output_blocks_;
  if (!std::equal(ob.outputs.begin(), ob.outputs.end(), outputs.begin(), outputs.end())) {
    ob.outputs.assign(outputs.begin(), outputs.end());
    ob.blocks = phase_->sequence().blocks_for(outputs);
  }
  memo_valid_ = false;
  load(t, x);
  for (const Block* block : ob.blocks) {
    try {
      block->evaluate(t, ws_);
    } catch (const NumericalError&) {
      full_sample(t, x);
      return;
    } catch (const env::OutOfRange&) {
      full_sample(t, x);
      return;
    }
    require_finite_outputs(*block, t);
  }
}

bool FlightSystem::memo_holds(double t, const VecX& x) const {
  return memo_valid_ && t == memo_t_s_ && ws_.discrete().version() == memo_version_ &&
         x == memo_x_;
}

void FlightSystem::full_sample(double t, const VecX& x) {
  // The whole sequence: its diagnosis throws naming the variable, the block and its keys.
  evaluate(t, x);
  check_finite(t);
}

void FlightSystem::check_finite(double t_s) const {
  if (!phase_) return;
  const double* values = ws_.values().data();
  bool finite = true;
  for (const auto& [offset, size] : finite_slots_) {
    for (std::size_t i = 0; i < size; ++i) finite = finite && std::isfinite(values[offset + i]);
  }
  if (!finite) report_non_finite(t_s);
}

std::string FlightSystem::describe(const Block& block) const {
  const DiscreteState& ds = ws_.discrete();
  const std::string keys = block_input_keys(model_.mission(), ds.phase(), ds, block.name());
  return keys.empty() ? fmt::format("block '{}'", block.name())
                      : fmt::format("block '{}' (configured by {})", block.name(), keys);
}

void FlightSystem::require_finite_outputs(const Block& block, double t_s) const {
  const VariableRegistry& reg = model_.registry();
  for (VarId id : block.writes()) {
    if (reg.may_be_undefined(id)) continue;
    const auto values = ws_.view(id);
    for (std::size_t i = 0; i < values.size(); ++i) {
      if (std::isfinite(values[i])) continue;
      throw NumericalError(fmt::format(
          "non-finite value {} in flight variable '{}'{} written by {} from finite inputs at "
          "t = {} s",
          values[i], reg.name(id), values.size() > 1 ? fmt::format("[{}]", i) : "", describe(block),
          t_s));
    }
  }
}

void FlightSystem::report_non_finite(double t_s) const {
  for (const Block* block : phase_->sequence().blocks()) require_finite_outputs(*block, t_s);
  throw NumericalError(fmt::format("non-finite value in the flight variables at t = {} s", t_s));
}

void FlightSystem::diagnose(double t_s, const VecX& x) {
  const VariableRegistry& reg = model_.registry();
  for (const StateSlot& s : model_.slots()) {
    for (std::size_t i = 0; i < reg.size(s.state); ++i) {
      const double v = x[s.offset + static_cast<int>(i)];
      if (std::isfinite(v)) continue;
      throw NumericalError(fmt::format(
          "non-finite state {} in '{}'[{}] at t = {} s: the integrator's last step overflowed", v,
          reg.name(s.state), i, t_s));
    }
  }
  load(t_s, x);
  for (const Block* block : phase_->sequence().blocks()) {
    try {
      block->evaluate(t_s, ws_);
    } catch (const NumericalError& e) {
      report_failed_block(*block, e.what(), t_s);
    } catch (const env::OutOfRange& e) {
      report_failed_block(*block, e.what(), t_s);
    }
    require_finite_outputs(*block, t_s);
  }
}

const Block* FlightSystem::origin(const Block& block, VarId& var) const {
  for (VarId id : block.reads()) {
    const auto values = ws_.view(id);
    if (std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); })) {
      continue;
    }
    for (const Block* writer : phase_->sequence().blocks()) {
      const auto& writes = writer->writes();
      if (writer == &block || std::find(writes.begin(), writes.end(), id) == writes.end()) {
        continue;
      }
      var = id;
      const Block* deeper = origin(*writer, var);
      if (deeper == nullptr) var = id;
      return deeper != nullptr ? deeper : writer;
    }
  }
  return nullptr;
}

void FlightSystem::report_failed_block(const Block& block, const char* what, double t_s) const {
  VarId var;
  const Block* source = origin(block, var);
  if (source == nullptr) {
    throw NumericalError(fmt::format("{}, in {} at t = {} s", what, describe(block), t_s));
  }
  const auto values = ws_.view(var);
  const double bad =
      *std::find_if(values.begin(), values.end(), [](double v) { return !std::isfinite(v); });
  throw NumericalError(fmt::format(
      "non-finite value {} in flight variable '{}' written by {} from finite inputs at t = {} s; "
      "it reached block '{}', which failed: {}",
      bad, model_.registry().name(var), describe(*source), t_s, block.name(), what));
}

void FlightSystem::derivatives(double t, const VecX& x, VecX& dxdt) {
  evaluate(t, x);
  const double* values = ws_.values().data();
  for (const StateCopy& c : copies_) {
    std::copy_n(values + c.derivative, c.size, dxdt.data() + c.x_offset);
  }
}

void FlightSystem::tangent_derivatives(double t, const VecX& x, const RowVecX& dt, const MatX& dx,
                                       const flow::DiscreteTangent& instants, VecX& dxdt,
                                       MatX& d_dxdt, const flow::TangentOptions& options) {
  const Eigen::Index m = dt.size();
  if (dx.rows() != x.size() || dx.cols() != m || instants.phase_start.size() != m) {
    throw InputError("dx", "expected tangents of " + std::to_string(x.size()) + " x " +
                               std::to_string(m) + " and a phase-start tangent of " +
                               std::to_string(m));
  }
  derivatives(t, x, dxdt);  // the nominal evaluation, left in the workspace
  if (!tangent_ || tangent_->directions() != m) {
    tangent_.emplace(model_.registry(), static_cast<int>(m));
  }
  MatX& d = tangent_->all();
  tangent_->discrete() = instants;
  d.row(static_cast<Eigen::Index>(t_phase_offset_)) = dt - instants.phase_start;
  for (const StateCopy& c : copies_) {
    d.middleRows(static_cast<Eigen::Index>(c.state), c.size) = dx.middleRows(c.x_offset, c.size);
  }
  flow::run_tangent(phase_->sequence(), t, dt, ws_, *tangent_, options);
  for (const StateCopy& c : copies_) {
    d_dxdt.middleRows(c.x_offset, c.size) =
        d.middleRows(static_cast<Eigen::Index>(c.derivative), c.size);
  }
}

void FlightSystem::use_discrete(const DiscreteState& ds) {
  ws_.set_discrete(ds);
  phase_start_s_ = ds.phase_start_s();  // t_phase follows the moved start
  memo_valid_ = false;
}

const flow::TangentWorkspace& FlightSystem::tangent() const {
  if (!tangent_) throw NumericalError("no tangent evaluated yet");
  return *tangent_;
}

// ---------------------------------------------------------------------------------------------

VecX initial_state(const FlightModel& model) {
  const MissionConfig& m = model.mission();
  const InitialStateConfig& ic = m.initial;
  const StateLayout& l = model.layout();
  const Mat3 c_ned_ecef = math::dcm_ned_from_ecef(ic.position.lat_rad, ic.position.lon_rad);
  const Mat3 c_body_ned =
      math::dcm_from_euler321(ic.euler_ned_rad[0], ic.euler_ned_rad[1], ic.euler_ned_rad[2]);
  const Mat3 c_body_eci = initial_attitude(model);  // c_body_ned c_ned_ecef c_ecef_eci
  const Vec3 v_rel_ecef = c_ned_ecef.transpose() *
                          (ic.velocity_ned_m_s + c_body_ned.transpose() * ic.velocity_body_m_s);
  const Vec3 r_ecef = math::ecef_from_geodetic(ic.position, m.environment.shape);
  const math::PosVel eci = math::eci_from_ecef(math::PosVel{r_ecef, v_rel_ecef},
                                               model.rotation_angle_rad(0.0),
                                               m.environment.rotation_rate_rad_s);
  VecX x = VecX::Zero(l.size);
  x.segment<3>(l.r) = eci.r_m;
  x.segment<3>(l.v) = eci.v_m_s;
  model.motion().set_initial_rotation(model, c_body_eci, x);
  const auto capacity = m.vehicle->tank_capacity_kg();
  for (std::size_t i = 0; i < capacity.size(); ++i)
    x[l.propellant + static_cast<int>(i)] = capacity[i];
  return x;
}

}  // namespace simspace::sim
