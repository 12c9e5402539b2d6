#pragma once
/// The time history of a run (paper §2.5 outputs, every frame of figure 1): one row per output
/// instant with a fixed set of named columns, each with its unit.

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "simspace/math/types.hpp"
#include "simspace/sim/flight_model.hpp"

namespace simspace::sim {

/// A column of the trajectory: name, the SI unit of the stored values, the unit the writers
/// (trajectory.csv, summary.json) print it in, and meaning. Values are stored in SI (angles in
/// rad); only the writers apply `written_unit`.
struct ColumnInfo {
  std::string_view name;
  std::string_view unit;          ///< SI unit of the stored values ("rad", "m/s", "1" ...)
  std::string_view written_unit;  ///< unit of the written files ("deg" for angles)
  /// One written unit in SI (k_deg for deg, 1 where the written unit is the SI one): a value
  /// is written as stored / written_unit_si.
  double written_unit_si = 1.0;
  std::string_view description;

  /// A stored (SI) value of this column in its written unit.
  constexpr double written(double value_si) const { return value_si / written_unit_si; }
};

/// The columns, in order (documented in docs/outputs.md).
std::span<const ColumnInfo> trajectory_columns();

/// Index of the column called `name`; throws InputError listing the names if unknown.
std::size_t column_index(std::string_view name);

/// Rows of samples; values are in SI, in each column's `unit` (angles in radians).
struct Trajectory {
  std::vector<std::vector<double>> rows;
  std::vector<std::size_t> phase_of_row;  ///< index into the mission's phases
  std::vector<std::string> phase_names;
  /// The column `name` as a vector over the rows, in SI.
  std::vector<double> column(std::string_view name) const;
};

/// One sample of every column at (t, x): evaluates the system there (the workspace then holds
/// every flight variable) and derives the output frames.
std::vector<double> sample_trajectory(FlightSystem& system, const DiscreteState& discrete,
                                      double t_s, const VecX& x);

/// A row of the full width holding only `t` and the columns `columns` (indices into
/// trajectory_columns()), NaN elsewhere: the cheap row of a run that reads a few columns
/// between its events (an optimiser's path constraints). Columns that are flight variables
/// (altitude, Mach, qbar, incidences, thrust, mass, the atmosphere) are computed by the blocks
/// they need alone (FlightSystem::evaluate_outputs: the dynamic pressure needs neither the
/// steering nor the propulsion), with the values of a whole evaluation, and what those blocks
/// wrote is checked finite; any other column computes the whole sample.
std::vector<double> sample_columns(FlightSystem& system, const DiscreteState& discrete,
                                   double t_s, const VecX& x,
                                   std::span<const std::size_t> columns);

}  // namespace simspace::sim
