#pragma once
/// An aerodynamic model computed by a compiled DAVE-ML program (docs/dave-ml.md): the flight
/// condition is written into the program's input slots (converted from SI to the file's units),
/// the program runs once, and its lift, drag, side-force and moment coefficients give the force
/// and moment of the body/wind-axis convention (body_axis_output, as BodyAxisAero).

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "simspace/daveml/program.hpp"
#include "simspace/vehicle/aerodynamics.hpp"

namespace simspace::vehicle {

/// A flight quantity a DAVE-ML aerodynamic model can read (AeroInput, SI).
enum class AeroQuantity {
  mach,         ///< Mach number [-]
  alpha,        ///< angle of attack [rad]
  beta,         ///< sideslip [rad]
  alpha_total,  ///< total incidence [rad]
  alpha_p,      ///< pitch incidence [rad]
  alpha_y,      ///< yaw incidence [rad]
  altitude,     ///< geometric altitude [m]
  airspeed,     ///< airspeed [m/s]
  qbar,         ///< dynamic pressure [Pa]
  p,            ///< body roll rate relative to the air [rad/s]
  q,            ///< body pitch rate relative to the air [rad/s]
  r,            ///< body yaw rate relative to the air [rad/s]
};

/// Parses "mach", "alpha", "beta", "alpha_total", "alpha_p", "alpha_y", "altitude",
/// "airspeed", "qbar", "p", "q", "r"; nullopt otherwise.
std::optional<AeroQuantity> aero_quantity_from_name(std::string_view name);
/// The SI unit of a quantity as daveml::Unit::si writes it ("", "rad", "m", "m/s", "Pa",
/// "rad/s").
std::string_view si_unit(AeroQuantity quantity);
/// The value of `quantity` in `input` [SI].
double aero_quantity_value(AeroQuantity quantity, const AeroInput& input);

/// One program input fed by a flight quantity: slot = quantity_SI * scale.
struct DaveMlAeroInput {
  AeroQuantity quantity = AeroQuantity::mach;
  std::uint32_t slot = 0;  ///< the input variable's slot
  double scale = 1.0;      ///< SI to the file's units (1 / the unit's SI factor)
};

/// What a DaveMlAero needs; io builds it from a `dave_ml:` aerodynamics entry.
struct DaveMlAeroConfig {
  std::string name;                                ///< model name, key of its errors
  std::shared_ptr<const daveml::Program> program;  ///< the compiled model (non-null)
  std::vector<DaveMlAeroInput> inputs;             ///< flight quantities fed in
  /// Inputs held constant: (slot, value in the file's units).
  std::vector<std::pair<std::uint32_t, double>> constants;
  /// Slots of the dimensionless coefficients lift, drag, side force, roll, pitch, yaw (the
  /// order of BodyAxisCoefficients).
  std::array<std::uint32_t, 6> coefficient_slots{};
  BodyAxisGeometry geometry;  ///< S, b, c > 0 [SI] and the moment reference point
};

/// See the file comment. Immutable; evaluate keeps the program's slots on the stack (models of
/// up to k_max_slots slots), so it allocates nothing and is thread-safe.
class DaveMlAero final : public AeroModel {
 public:
  /// Slots a program may use (variables, constants and intermediate results).
  static constexpr std::size_t k_max_slots = 2048;

  /// Validates the program (non-null, at most k_max_slots slots, every slot named exists) and
  /// the geometry (InputError keyed by the model name).
  explicit DaveMlAero(DaveMlAeroConfig config);
  const DaveMlAeroConfig& config() const noexcept { return config_; }  ///< the input

  /// The coefficients at `input` (for tests and the export; evaluate uses them).
  BodyAxisCoefficients coefficients(const AeroInput& input) const;

 private:
  AeroOutput do_evaluate(const AeroInput& input) const override;
  DaveMlAeroConfig config_;
};

}  // namespace simspace::vehicle
