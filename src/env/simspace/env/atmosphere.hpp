#pragma once
/// Atmosphere models (paper §2.1: density and speed of sound feed the relative wind, Mach number
/// and dynamic pressure of eq. 10; pressure feeds the thrust correction of §2.4).
///
/// Every model is an immutable object: `at()` is const, thread-safe and allocation-free.
/// Altitudes are GEOMETRIC heights above the reference surface [m]; outputs are SI.

#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>

namespace simspace::env {

/// The state of the air at one altitude. A field is NaN where the model does not define it
/// (e.g. the U.S. Standard Atmosphere 1976 defines no speed of sound above 86 km).
struct AtmosphereSample {
  double temperature_k;             ///< kinetic temperature [K]
  double pressure_pa;               ///< total pressure [Pa]
  double density_kg_m3;             ///< mass density [kg/m^3]
  double speed_of_sound_m_s;        ///< speed of sound [m/s], NaN where undefined
  double molecular_weight_kg_kmol;  ///< mean molecular weight [kg/kmol]
};

/// Speed of sound of an ideal gas [m/s]: a = sqrt(gamma R* T / M), with the U.S. Standard
/// Atmosphere 1976 values of gamma (1.4) and R* (8314.32 J/(kmol K)) (NOAA-S/T 76-1562, eq. 50),
/// at kinetic temperature `temperature_k` [K] and mean molecular weight `molecular_weight_kg_kmol`
/// [kg/kmol] (M0 = 28.9644 below 86 km). NaN unless both are > 0. The one formula every model
/// and the flight use.
double ideal_gas_speed_of_sound_m_s(double temperature_k, double molecular_weight_kg_kmol);

/// Thrown when an atmosphere is asked for an altitude outside its range. `what()` names the
/// model, the altitude asked for and the valid range.
class OutOfRange : public std::out_of_range {
 public:
  OutOfRange(std::string_view model, double alt_m, double min_alt_m, double max_alt_m);

  double altitude_m() const noexcept { return alt_m_; }  ///< the altitude asked for [m]

 private:
  double alt_m_;
};

/// Base of all atmosphere models. The public `at()` checks the altitude once for every model and
/// calls the private `do_at()`, which may assume min_altitude_m() <= alt <= max_altitude_m().
class Atmosphere {
 public:
  virtual ~Atmosphere();
  Atmosphere(const Atmosphere&) = delete;
  Atmosphere& operator=(const Atmosphere&) = delete;

  /// The air at geometric altitude `alt_geometric_m` [m].
  /// Throws OutOfRange below min_altitude_m(), and above max_altitude_m() unless the model was
  /// built to return vacuum there (then density and pressure are 0 and the other fields NaN).
  /// Throws simspace::NumericalError for a NaN altitude (a trajectory that has blown up).
  AtmosphereSample at(double alt_geometric_m) const;

  /// Short model name, as accepted by make_atmosphere() ("us76", "exponential", "table").
  virtual std::string_view name() const = 0;

  double min_altitude_m() const noexcept { return min_alt_m_; }  ///< lowest valid altitude [m]
  double max_altitude_m() const noexcept { return max_alt_m_; }  ///< highest valid altitude [m]
  /// True if altitudes above max_altitude_m() return vacuum instead of throwing.
  bool vacuum_above_top() const noexcept { return vacuum_above_top_; }

 protected:
  /// `min_alt_m` < `max_alt_m` [m]; `vacuum_above_top` as described at at().
  Atmosphere(double min_alt_m, double max_alt_m, bool vacuum_above_top);

 private:
  virtual AtmosphereSample do_at(double alt_geometric_m) const = 0;

  double min_alt_m_;
  double max_alt_m_;
  bool vacuum_above_top_;
};

/// Isothermal exponential atmosphere: rho = rho0 exp(-h/H), T = const, p = rho R* T / M0,
/// a = sqrt(gamma R* T / M0), with the U.S. Standard Atmosphere 1976 values of R*, M0 and gamma.
/// Valid from -5 km upward without limit (density simply decays). A quick model for tests and
/// the reduced trajectory models of §3 (HSTE), not a physical standard.
class ExponentialAtmosphere final : public Atmosphere {
 public:
  /// `rho0_kg_m3` > 0 sea-level density, `scale_height_m` > 0, `temperature_k` > 0.
  /// Throws InputError naming the bad argument.
  ExponentialAtmosphere(double rho0_kg_m3, double scale_height_m, double temperature_k = 288.15);

  std::string_view name() const override { return "exponential"; }
  double rho0_kg_m3() const noexcept { return rho0_kg_m3_; }          ///< density at h = 0
  double scale_height_m() const noexcept { return scale_height_m_; }  ///< density e-fold [m]

 private:
  AtmosphereSample do_at(double alt_geometric_m) const override;

  double rho0_kg_m3_;
  double scale_height_m_;
  double temperature_k_;
  double pressure_per_density_;  // R* T / M0 [J/kg]
  double speed_of_sound_m_s_;
};

/// Builds an atmosphere by name: "us76" (the full U.S. Standard Atmosphere 1976, -5 to 1000 km,
/// throwing above) or "exponential" (rho0 = 1.225 kg/m^3, H = 7200 m, T = 288.15 K).
/// Throws InputError (key "atmosphere") listing the known names for any other name.
std::unique_ptr<Atmosphere> make_atmosphere(std::string_view name);

}  // namespace simspace::env
