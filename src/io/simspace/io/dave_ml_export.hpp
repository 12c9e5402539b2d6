#pragma once
/// `simspace export-dml`: a vehicle's aerodynamic models and mass properties written as DAVE-ML
/// files, with a vehicle file that maps them back (docs/dave-ml.md, "Export"). Reading that
/// vehicle file gives the same models up to rounding: the same tables on the same breakpoints,
/// the same constants written to full precision.

#include <filesystem>

#include "simspace/io/vehicle_loader.hpp"

namespace simspace::io {

/// Writes into `dir` (created if missing) one DAVE-ML file per rigid part (`<stage>_dry.dml`,
/// `<stage>_propellant.dml`, `<item>.dml`), per stage with a mass table
/// (`<stage>_inertia.dml`, the nine columns over propellant consumed) and per aerodynamic model
/// (`<model>_aero.dml`), and `vehicle.yaml`: the vehicle with those files under `dave_ml:` and
/// its motors as written in a mission file. Body-axis models are written as they are; rocket
/// models (eq. 13, 16) as the body-axis coefficients that give the same force and moment
/// (a MathML calculation from alpha, beta, alpha_p, alpha_y and the body rates). Throws
/// InputError for what DAVE-ML cannot say as simspace means it: a table interpolated by a
/// Lagrange or Akima method or with extrapolation 'error', a rocket model with an
/// incidence-rate term (C6), a model that is itself a DAVE-ML model, a mass table that does not
/// span 0 .. the tank's capacity on one set of breakpoints.
void export_dave_ml(const VehicleModels& models, const std::filesystem::path& dir);

}  // namespace simspace::io
