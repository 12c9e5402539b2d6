#pragma once
/// The `dave_ml:` entries of a vehicle file (docs/dave-ml.md): an aerodynamic model, a stage's
/// mass properties or a liquid engine's thrust and flow given by a DAVE-ML file, with a map from
/// the model's input varIDs to simspace's flight quantities (or constants) and from simspace's
/// coefficients to the model's output varIDs. Units are converted from each variable's `units`
/// attribute; a unit simspace does not know is an error at the variableDef that declares it.

#include <memory>
#include <span>

#include "simspace/io/config_node.hpp"
#include "simspace/vehicle/aerodynamics.hpp"
#include "simspace/vehicle/motor.hpp"
#include "simspace/vehicle/stage.hpp"

namespace simspace::io {

/// An aerodynamics entry `{name, dave_ml: FILE, inputs: {varID: quantity | number},
/// outputs: {lift, drag, side_force, roll, pitch, yaw: varID | number, reference_area, span,
/// chord: varID}, reference_area/span/chord: quantity (instead of the outputs),
/// moment_reference: {x, y, z}}`: a vehicle::DaveMlAero. The quantities are those of
/// vehicle::aero_quantity_from_name. Throws InputError (at the entry, or at the DAVE-ML file's
/// line) for an unknown varID or quantity, a unit that does not match, a model input left
/// unmapped, or a reference length that depends on the flight.
std::shared_ptr<const vehicle::AeroModel> read_dave_ml_aero(const ConfigNode& entry);

/// A stage's `dave_ml: {file, inputs: {varID: consumed | number}, outputs: {mass, cg_x, cg_y,
/// cg_z, ixx, iyy, izz, ixy, ixz, iyz: varID | number}, reference_point: {x, y, z},
/// propellant: mass, step: mass | consumed: [masses], method, stack: bool}`: the stage's dry
/// mass, its propellant capacity and (with propellant) its mass table, sampled from the model
/// every `step` of propellant consumed or at the listed `consumed` masses (from 0 to the
/// capacity). With `stack: true` the model gives this stage together with the stages
/// listed after it (full), whose mass properties `upper_full` are removed. Sets stage.dry,
/// stage.propellant and stage.mass_table.
void read_dave_ml_mass(const ConfigNode& node, std::span<const vehicle::MassProperties> upper_full,
                       vehicle::StageConfig& stage);

/// The mass properties of one rigid part (a stage's `dry` or `propellant`, an item) from a
/// DAVE-ML model: `{dave_ml: {file, inputs: {varID: number}, outputs: {...}, reference_point}}`
/// with the outputs of read_dave_ml_mass, evaluated once.
vehicle::MassProperties read_dave_ml_part(const ConfigNode& node);

/// A liquid engine's `dave_ml: {file, inputs: {varID: number}, outputs: {thrust, mass_flow:
/// varID}}`: the vacuum thrust, and the vacuum Isp that gives the model's flow with
/// isp_gravity = g0. The inputs are constants (the engine's firing flags).
void read_dave_ml_thrust(const ConfigNode& node, vehicle::LiquidMotorConfig& motor);

/// The mass properties of a stage at full load (what a stage below it carries).
vehicle::MassProperties full_stage(const vehicle::StageConfig& stage);

}  // namespace simspace::io
