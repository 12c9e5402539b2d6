#include "simspace/env/atmosphere.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>

#include "simspace/core/constants.hpp"
#include "simspace/core/error.hpp"
#include "simspace/env/us76_atmosphere.hpp"

namespace simspace::env {

namespace {
constexpr double k_nan = std::numeric_limits<double>::quiet_NaN();
namespace us76 = simspace::constants::us76;

std::string out_of_range_message(std::string_view model, double alt_m, double lo, double hi) {
  return fmt::format("{} atmosphere: altitude {} m is outside its range [{}, {}] m", model, alt_m,
                     lo, hi);
}

void require_positive(double value, const char* key) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw InputError(key, fmt::format("expected a finite value > 0, got {}", value));
  }
}
}  // namespace

OutOfRange::OutOfRange(std::string_view model, double alt_m, double min_alt_m, double max_alt_m)
    : std::out_of_range(out_of_range_message(model, alt_m, min_alt_m, max_alt_m)), alt_m_(alt_m) {}

Atmosphere::Atmosphere(double min_alt_m, double max_alt_m, bool vacuum_above_top)
    : min_alt_m_(min_alt_m), max_alt_m_(max_alt_m), vacuum_above_top_(vacuum_above_top) {
  if (!(min_alt_m < max_alt_m)) {
    throw InputError("atmosphere.altitude_range",
                     fmt::format("expected min < max, got [{}, {}] m", min_alt_m, max_alt_m));
  }
}

Atmosphere::~Atmosphere() = default;

double ideal_gas_speed_of_sound_m_s(double temperature_k, double molecular_weight_kg_kmol) {
  if (!(temperature_k > 0.0) || !(molecular_weight_kg_kmol > 0.0)) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  return std::sqrt(us76::k_gamma * us76::k_r_star * temperature_k / molecular_weight_kg_kmol);
}

AtmosphereSample Atmosphere::at(double alt_geometric_m) const {
  if (std::isnan(alt_geometric_m)) {
    throw NumericalError(fmt::format("{} atmosphere: altitude is NaN", name()));
  }
  if (alt_geometric_m > max_alt_m_ && vacuum_above_top_) {
    return {k_nan, 0.0, 0.0, k_nan, k_nan};
  }
  if (alt_geometric_m < min_alt_m_ || alt_geometric_m > max_alt_m_) {
    throw OutOfRange(name(), alt_geometric_m, min_alt_m_, max_alt_m_);
  }
  return do_at(alt_geometric_m);
}

ExponentialAtmosphere::ExponentialAtmosphere(double rho0_kg_m3, double scale_height_m,
                                             double temperature_k)
    : Atmosphere(-5000.0, std::numeric_limits<double>::infinity(), false),
      rho0_kg_m3_(rho0_kg_m3),
      scale_height_m_(scale_height_m),
      temperature_k_(temperature_k),
      pressure_per_density_(us76::k_r_star * temperature_k / us76::k_m0),
      speed_of_sound_m_s_(ideal_gas_speed_of_sound_m_s(temperature_k, us76::k_m0)) {
  require_positive(rho0_kg_m3, "exponential.rho0");
  require_positive(scale_height_m, "exponential.scale_height");
  require_positive(temperature_k, "exponential.temperature");
}

AtmosphereSample ExponentialAtmosphere::do_at(double alt_geometric_m) const {
  const double rho = rho0_kg_m3_ * std::exp(-alt_geometric_m / scale_height_m_);
  return {temperature_k_, rho * pressure_per_density_, rho, speed_of_sound_m_s_, us76::k_m0};
}

std::unique_ptr<Atmosphere> make_atmosphere(std::string_view name) {
  if (name == "us76") {
    return std::make_unique<Us76Atmosphere>();
  }
  if (name == "exponential") {
    return std::make_unique<ExponentialAtmosphere>(1.225, 7200.0, 288.15);
  }
  throw InputError("atmosphere", fmt::format("unknown atmosphere model '{}'; expected one of: "
                                             "us76, exponential (a table atmosphere is built "
                                             "from its columns, not by name)",
                                             name));
}

}  // namespace simspace::env
