#pragma once
/// Lists with units, 1-D tables (thrust curves, throttle schedules, wind and atmosphere
/// profiles) and aerodynamic coefficient tables as written in mission files
/// (docs/mission-format.md, "Lists with units" and "Tables"). Every number is converted to SI
/// here; every entry keeps the file and line it was written at, so that a breakpoint out of
/// order is reported where it is.

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "simspace/core/error.hpp"
#include "simspace/io/config_node.hpp"
#include "simspace/io/input_ranges.hpp"
#include "simspace/io/quantity.hpp"
#include "simspace/math/interp/method.hpp"
#include "simspace/math/interp/table.hpp"
#include "simspace/vehicle/aero_coefficient.hpp"

namespace simspace::io {

/// A list of numbers in SI with the location each entry was written at.
struct Column {
  std::vector<double> values_si;      ///< converted values
  std::vector<SourceLocation> where;  ///< one location per value
  std::vector<std::string> units;     ///< the unit each value was written in ("" for SI)
};

/// A list of quantities of dimension `dim`, in one of the two forms of the format:
/// - a YAML sequence of quantities, each with its own unit or none (SI): `[0 s, 1.5 s, 60 s]`;
/// - a map `{values: [0, 1.5, 60], unit: s}`: plain numbers in the one unit given.
/// Throws InputError at the offending entry for a wrong unit ("expected a time (s), got '3 ft'")
/// or a non-number, and at the node when it is neither form or the list is empty.
Column read_quantity_list(const ConfigNode& node, const Dimension& dim);

/// Throws InputError at the first entry of `column` that is not larger than the one before,
/// saying that `what` must be strictly increasing.
void require_strictly_increasing(const Column& column, std::string_view what);

/// Throws InputError at the first entry of `column` outside `range`, naming the value in the
/// unit it was written in and the range in that unit.
void require_in_range(const Column& column, const Range& range);

/// A named column of a table and the dimension of its values.
struct ColumnSpec {
  std::string_view name;         ///< key in the mission file, column name in a CSV file
  Dimension dim;                 ///< dimension of the values
  const Range* range = nullptr;  ///< the accepted values (input_ranges.hpp), if limited
};

/// Columns of a table, read either inline (`{time: [...], thrust: [...]}`, each a list with
/// units) or from a CSV file (`{file: curve.csv}`, columns named as `specs` with their units in
/// the header, docs/units.md). All columns must have the same length (>= 1), and each value must
/// be inside its spec's range. Only the keys of the specs and `file` are read; the caller reads
/// the rest (method, extrapolation).
std::vector<Column> read_columns(const ConfigNode& node, std::span<const ColumnSpec> specs);

/// The interpolation method under `key` of `parent` (a name of interp::method_from_name), or
/// `fallback` when absent. Throws InputError at the key listing the methods.
interp::Method read_method(const ConfigNode& parent, std::string_view key, interp::Method fallback);

/// The extrapolation policy under `key` of `parent` (clamp | linear | error), or `fallback`.
interp::Extrapolation read_extrapolation(const ConfigNode& parent, std::string_view key,
                                         interp::Extrapolation fallback);

/// A 1-D table y(x) from the columns `x` and `y` of `node` (inline or file), with the optional
/// keys `method` (default linear) and `extrapolation` (default `fallback`). The x breakpoints
/// must be strictly increasing. `name` names the table in later run-time errors.
interp::Table1D read_table1d(const ConfigNode& node, const ColumnSpec& x, const ColumnSpec& y,
                             std::string name, interp::Extrapolation fallback);

/// An aerodynamic coefficient whose values have dimension `dim` (dimensionless, 1/rad or a
/// length): a plain quantity (a constant), or `{table: {axes: [...], values: [...], unit,
/// method, extrapolation}}` with one or two axes, each `{variable, breakpoints, unit,
/// extrapolation}` (variable one of mach, alpha, beta, alpha_total, alpha_p, alpha_y,
/// altitude; angle axes converted to rad and altitude to m). `values` are nested lists, the
/// last axis fastest. Extrapolation defaults to `error`. `name` names the table.
vehicle::Coefficient read_coefficient(const ConfigNode& node, const Dimension& dim,
                                      std::string name);

}  // namespace simspace::io
