#pragma once
/// The drag of a jettisoned part flown ballistically to the ground (docs/range-safety.md): a
/// reference area and a drag coefficient, constant or tabulated against Mach, as the `debris:`
/// key of a stage or item of the vehicle file gives them, and the tumbling default used when the
/// key is absent.

#include <optional>
#include <string>

#include "simspace/math/interp/table.hpp"

namespace simspace::safety {

/// Drag coefficient of a part with no `debris:` key [-]: a tumbling body averages its drag over
/// every orientation; for the cylinders and shells of spent stages and fairings that average is
/// of order 1 referred to the body's cross-section (an engineering default, not data of any
/// vehicle; docs/range-safety.md).
inline constexpr double k_tumbling_drag_coefficient = 1.0;

/// Reference area of a part with no area of its own and no aerodynamic model to take one from
/// [m^2] (docs/range-safety.md, "Defaults").
inline constexpr double k_fallback_reference_area_m2 = 1.0;

/// A part's drag, D = 0.5 rho |v_rel|^2 C_D(M) S, along -v_rel (air-relative velocity).
struct DebrisConfig {
  /// S [m^2], > 0; absent: the reference area of the aerodynamic model the vehicle flew in the
  /// phase before the separation (a rocket or body-axis model), else
  /// k_fallback_reference_area_m2.
  std::optional<double> reference_area_m2;
  /// A constant C_D [-], >= 0; used when drag_table is absent (absent too: the tumbling default).
  std::optional<double> drag_coefficient;
  /// C_D [-] against Mach [-]; takes precedence over drag_coefficient.
  std::optional<interp::Table1D> drag_table;
  /// Its casualty area A_c [m^2] (docs/range-safety.md, "Casualty expectation"); absent:
  /// casualty_area_m2(S) of the reference area it is flown with.
  std::optional<double> casualty_area_m2;
  /// Where the `debris:` key was written ("" when absent), for reports.
  std::string source;

  /// C_D at Mach `mach` [-] (the table, the constant, or the tumbling default).
  double drag_coefficient_at(double mach) const;
};

}  // namespace simspace::safety
