#pragma once
/// An aerodynamic coefficient: a constant, or a 1-D or 2-D table over named flight variables.

#include <array>
#include <string_view>
#include <variant>

#include "simspace/math/interp/table.hpp"
#include "simspace/vehicle/aero_input.hpp"

namespace simspace::vehicle {

/// The flight variables a coefficient table may be tabulated against.
enum class FlightVariable { mach, alpha, beta, alpha_total, alpha_p, alpha_y, altitude };

/// Parses an axis name: "mach", "alpha", "beta", "alpha_total", "alpha_p", "alpha_y",
/// "altitude". Throws InputError(key, ...) listing the names otherwise.
FlightVariable flight_variable_from_name(std::string_view name, std::string_view key);

/// The value of `variable` in `input` (SI: angles in rad, altitude in m).
double flight_variable_value(FlightVariable variable, const AeroInput& input);

/// A coefficient (dimensionless, or per radian for a slope, or metres for a centre of
/// pressure: the owner says which). A table's axis names say which flight variables it reads;
/// angle axes must be in "rad" (or unitless ""), altitude in "m" (or ""), Mach unitless.
class Coefficient {
 public:
  /// A constant coefficient (implicit, so that `Coefficient c = 0.3;` reads naturally).
  Coefficient(double value = 0.0);  // NOLINT(google-explicit-constructor)
  /// A 1-D table over a flight variable named by its axis. InputError (keyed by the table
  /// name) for an unknown axis name or unit.
  explicit Coefficient(interp::Table1D table);
  /// A 2-D table over two flight variables named by its axes.
  explicit Coefficient(interp::Table2D table);

  /// The coefficient at the flight condition `input`. Throws interp::OutOfRange when a table's
  /// extrapolation policy is 'error' and the condition is outside it.
  double operator()(const AeroInput& input) const;

  /// Whether the coefficient is a constant.
  bool is_constant() const noexcept { return std::holds_alternative<double>(source_); }
  /// The value of a constant coefficient (nullptr when tabulated).
  const double* constant() const noexcept { return std::get_if<double>(&source_); }
  /// The table of a coefficient over one flight variable (nullptr otherwise).
  const interp::Table1D* table1d() const noexcept { return std::get_if<interp::Table1D>(&source_); }
  /// The table of a coefficient over two flight variables (nullptr otherwise).
  const interp::Table2D* table2d() const noexcept { return std::get_if<interp::Table2D>(&source_); }
  /// The flight variables of a table's axes, in axis order (unused entries for a constant).
  const std::array<FlightVariable, 2>& variables() const noexcept { return variables_; }

 private:
  std::variant<double, interp::Table1D, interp::Table2D> source_;
  std::array<FlightVariable, 2> variables_{};
};

}  // namespace simspace::vehicle
