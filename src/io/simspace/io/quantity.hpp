#pragma once
/// Physical quantities written in input files: "30000 ft", "55.22 deg", "1.225 kg/m^3".
/// A quantity is a number followed by an optional unit expression; it is converted to SI (angles
/// to radians) and its dimension is checked against what the reader expects. The grammar and the
/// accepted units are listed in docs/units.md. Conversion factors are exact (NIST SP 811, 2008,
/// appendix B; simspace/core/units.hpp).

#include <optional>
#include <string>
#include <string_view>

#include "simspace/core/error.hpp"

namespace simspace::io {

/// The dimension of a quantity: integer exponents of the base dimensions length (m), mass (kg),
/// time (s), absolute temperature (K) and plane angle (rad). Angle is a base dimension of its own
/// so that "deg/s" (an angular rate) cannot be confused with "Hz" (a frequency).
struct Dimension {
  int length = 0;       ///< exponent of length [m]
  int mass = 0;         ///< exponent of mass [kg]
  int time = 0;         ///< exponent of time [s]
  int temperature = 0;  ///< exponent of absolute temperature [K]
  int angle = 0;        ///< exponent of plane angle [rad]

  /// Dimensions are equal when every exponent is.
  friend constexpr bool operator==(const Dimension&, const Dimension&) = default;

  /// Dimension of a product of two quantities (exponents add).
  friend constexpr Dimension operator*(const Dimension& a, const Dimension& b) {
    return {a.length + b.length, a.mass + b.mass, a.time + b.time, a.temperature + b.temperature,
            a.angle + b.angle};
  }
  /// Dimension of a quotient of two quantities (exponents subtract).
  friend constexpr Dimension operator/(const Dimension& a, const Dimension& b) {
    return {a.length - b.length, a.mass - b.mass, a.time - b.time, a.temperature - b.temperature,
            a.angle - b.angle};
  }
  /// Dimension of a quantity raised to the integer power `p`.
  constexpr Dimension pow(int p) const {
    return {length * p, mass * p, time * p, temperature * p, angle * p};
  }
};

/// Named dimensions, as readers of input files ask for them: `quantity("azimuth", Dim::angle)`.
struct Dim {
  static constexpr Dimension dimensionless{};                   ///< a plain number [-]
  static constexpr Dimension length{1, 0, 0, 0, 0};             ///< [m]
  static constexpr Dimension mass{0, 1, 0, 0, 0};               ///< [kg]
  static constexpr Dimension time{0, 0, 1, 0, 0};               ///< [s], also specific impulse
  static constexpr Dimension temperature{0, 0, 0, 1, 0};        ///< absolute temperature [K]
  static constexpr Dimension angle{0, 0, 0, 0, 1};              ///< plane angle [rad]
  static constexpr Dimension area = length.pow(2);              ///< [m^2]
  static constexpr Dimension volume = length.pow(3);            ///< [m^3]
  static constexpr Dimension speed = length / time;             ///< [m/s]
  static constexpr Dimension acceleration = speed / time;       ///< [m/s^2]
  static constexpr Dimension frequency = dimensionless / time;  ///< [Hz = 1/s]
  static constexpr Dimension angular_rate = angle / time;       ///< [rad/s]
  static constexpr Dimension angular_acceleration = angular_rate / time;  ///< [rad/s^2]
  static constexpr Dimension force = mass * acceleration;                 ///< [N]
  static constexpr Dimension pressure = force / area;                     ///< [Pa], also stress
  static constexpr Dimension density = mass / volume;                     ///< [kg/m^3]
  static constexpr Dimension mass_flow = mass / time;                     ///< [kg/s]
  static constexpr Dimension inertia = mass * area;    ///< moment of inertia [kg*m^2]
  static constexpr Dimension energy = force * length;  ///< [J]
  static constexpr Dimension moment = force * length;  ///< torque [N*m], as energy
  static constexpr Dimension power = energy / time;    ///< [W]
  static constexpr Dimension impulse = force * time;   ///< [N*s]
  static constexpr Dimension gravitational_parameter = length.pow(3) / time.pow(2);  ///< [m^3/s^2]
};

/// A unit expression resolved to SI: one of it equals `factor_to_si` of the SI unit of `dim`.
struct Unit {
  double factor_to_si = 1.0;  ///< SI value of one unit, e.g. 0.3048 for "ft"
  Dimension dim;              ///< dimension of the unit
};

/// A parsed quantity: its value in SI units (radians for angles) and its dimension.
struct Quantity {
  double value_si = 0.0;  ///< value in the SI unit of `dim`
  Dimension dim;          ///< dimension given by the unit (dimensionless for a plain number)
  bool has_unit = false;  ///< false for a plain number, which is taken as SI
};

/// The SI unit of a dimension, spelled as the grammar reads it: "m/s^2", "kg*m^2", "rad/s", "-".
std::string si_unit(const Dimension& dim);

/// A phrase naming a dimension for error messages: "a speed (m/s)", "an angle (rad)"; dimensions
/// without a name read "a quantity in kg*m/s".
std::string describe(const Dimension& dim);

/// Parses a unit expression such as "ft/s", "slug*ft^2", "kg/m^3", "deg/s". Grammar:
/// `unit := factor (('*' | '/') factor)*`, `factor := symbol ['^' integer]`, evaluated left to
/// right ("kg/m/s" is kg/(m*s)). Throws InputError at `where` for an unknown symbol, a dangling
/// operator, a missing exponent or two symbols without an operator between them.
Unit parse_unit(std::string_view text, const SourceLocation& where = {});

/// `text` without leading and trailing white space (which the grammar ignores).
std::string_view trim(std::string_view text);

/// The whole of `text` (surrounding spaces aside) read as a finite plain number such as "3",
/// "+2.5", "-1.5e3"; nullopt if it is anything else (a unit, trailing text, inf, nan, empty).
std::optional<double> parse_number(std::string_view text);

/// Parses "number [unit]" (e.g. "30000 ft", "1.5e3 N", "-2", "10km"); a plain number has no
/// unit and is taken as SI. The number must be finite. Throws InputError at `where` naming the
/// text and what was expected.
Quantity parse_quantity(std::string_view text, const SourceLocation& where = {});

/// The unit expression of a quantity's text as written: "deg/s" for "-0.5 deg/s", "" for a
/// plain number. Throws InputError at `where` as parse_quantity does for a malformed number
/// (the unit itself is not checked: parse_unit does that).
std::string unit_text(std::string_view text, const SourceLocation& where = {});

/// Parses a quantity and checks that it has dimension `expected`; returns the SI value
/// (radians for angles), checked by `checked_si`. A plain number is taken as SI, except where
/// `needs_unit(expected)` (an angle, an angular rate): there only a plain 0 is accepted. A unit
/// of another dimension throws InputError "expected a speed (m/s), got '3 kg' (a mass)".
double parse_quantity(std::string_view text, const Dimension& expected,
                      const SourceLocation& where = {});

/// The unit in which an SI value replacing the quantity written `text` reads back exactly, with
/// the dimension `text` has: the SI unit of that dimension as the grammar spells it ("rad",
/// "kg*m^2", "Hz" for 1/s), or "" when `text` is a plain number or the SI unit has no
/// spelling (1/rad: then a plain number, which such a dimension accepts). For programs that
/// write values into a mission tree (the optimiser's design keys).
std::string exact_si_unit(std::string_view text, const SourceLocation& where = {});

/// `value_si` at full precision ("{:.17g}") followed by " unit" unless `unit` is empty.
std::string exact_text(double value_si, std::string_view unit);

/// The text of an SI value of dimension `dim` in a mission file when no unit was written for
/// it: angles in degrees, other quantities in SI. Full precision ({} is the shortest decimal
/// that reads back as the same double).
std::string quantity_text(double value_si, const Dimension& dim);

/// The text of an SI value in `unit` (a unit expression the file used), at full precision;
/// quantity_text(value, dim) when `unit` is "".
std::string quantity_text(double value_si, const Dimension& dim, const std::string& unit);

/// Whether a plain number is refused for a quantity of dimension `dim` (docs/units.md, "The
/// default-SI rule"): dimensions with a plane angle in the numerator (angle, angular rate,
/// angular acceleration), where degrees and radians are both common and a wrong guess is off by
/// a factor of 57. A zero means the same in every unit and is accepted.
bool needs_unit(const Dimension& dim);

/// The largest magnitude accepted for a quantity of dimension `dim`, in SI (docs/units.md,
/// "Largest values"): far beyond anything a launch vehicle, its trajectory or its planet can
/// have, so that only a mistake (a wrong unit, a stray exponent) reaches it. Dimensions
/// without a name share one bound.
double largest_accepted_si(const Dimension& dim);

/// `value_si`, the SI value of the quantity written `written` (its text in the user's units),
/// of dimension `dim`, when it is finite and its magnitude at most largest_accepted_si(dim).
/// Throws InputError at `where` otherwise: "'1e308 km' is not a finite length in SI (m)",
/// "'2e7 km' exceeds the largest length accepted, 1e+10 m". Every value read from input
/// (quantities, lists, CSV columns) passes through here after its unit conversion.
double checked_si(double value_si, const Dimension& dim, std::string_view written,
                  const SourceLocation& where);

/// A plain number `value`, written `written`, of a list whose one unit is `unit`: its SI value
/// `value * unit.factor_to_si`, checked by `checked_si`.
double in_unit_si(double value, const Unit& unit, std::string_view written,
                  const SourceLocation& where);

}  // namespace simspace::io
