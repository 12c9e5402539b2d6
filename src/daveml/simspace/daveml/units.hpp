#pragma once
/// The `units` attributes of DAVE-ML files (AIAA S-119 unit abbreviations: "ft_s", "slugft2",
/// "_rad", "nd"), each with its factor to SI and the SI unit it measures. Unknown units are
/// not guessed: a caller that needs the factor of one reports it as an input error.

#include <optional>
#include <string_view>

namespace simspace::daveml {

/// A known DAVE-ML unit: value_si = factor * value_in_unit, in the SI unit `si`.
struct Unit {
  double factor = 1.0;  ///< multiplier to SI
  /// The SI unit: "" (dimensionless), "rad", "1/rad", "rad/s", "m", "m^2", "m/s", "m/s^2",
  /// "kg", "kg m^2", "N", "N m", "s", "kg/s", "Pa", "kg/m^3" or "K".
  std::string_view si;
};

/// The unit written `units` in a DAVE-ML file ("nd", "deg", "ft2", ...; case-sensitive, as
/// in the files), or nullopt when simspace does not know it.
std::optional<Unit> find_unit(std::string_view units);

/// The DAVE-ML spelling simspace writes for an SI unit (the inverse of find_unit for factor 1):
/// "nd" for "", "m2" for "m^2", "kgm2" for "kg m^2", ... ; nullopt for an SI unit not listed.
std::optional<std::string_view> dml_spelling(std::string_view si);

}  // namespace simspace::daveml
