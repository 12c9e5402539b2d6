#include "simspace/env/table_atmosphere.hpp"

#include <fmt/format.h>

#include <cmath>

#include "simspace/core/constants.hpp"
#include "simspace/core/error.hpp"

namespace simspace::env {

namespace {
namespace us76 = simspace::constants::us76;

const std::vector<double>& checked_altitudes(const std::vector<double>& altitudes_m,
                                             std::size_t n_t, std::size_t n_p, std::size_t n_rho) {
  if (altitudes_m.size() < 2) {
    throw InputError("atmosphere.table.altitude",
                     fmt::format("expected at least 2 rows, got {}", altitudes_m.size()));
  }
  if (n_t != altitudes_m.size() || n_p != altitudes_m.size() || n_rho != altitudes_m.size()) {
    throw InputError("atmosphere.table",
                     fmt::format("expected columns of equal length, got {} altitudes, {} "
                                 "temperatures, {} pressures, {} densities",
                                 altitudes_m.size(), n_t, n_p, n_rho));
  }
  return altitudes_m;
}

/// The column (or its logarithm) as a table over altitude; values must be finite and > 0.
interp::Table1D column_table(const std::vector<double>& altitudes_m,
                             const std::vector<double>& values, const char* key, bool take_log,
                             const char* unit, interp::Method method) {
  std::vector<double> data(values.size());
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!(values[i] > 0.0) || !std::isfinite(values[i])) {
      throw InputError(fmt::format("{}[{}]", key, i),
                       fmt::format("expected a finite value > 0, got {}", values[i]));
    }
    data[i] = take_log ? std::log(values[i]) : values[i];
  }
  interp::Axis axis{"altitude", "m", altitudes_m, interp::Extrapolation::error};
  return interp::Table1D(key, {axis}, std::move(data), method, unit);
}
}  // namespace

TableAtmosphere::TableAtmosphere(std::vector<double> altitudes_m,
                                 const std::vector<double>& temperatures_k,
                                 const std::vector<double>& pressures_pa,
                                 const std::vector<double>& densities_kg_m3, interp::Method method,
                                 bool vacuum_above_top)
    : Atmosphere(checked_altitudes(altitudes_m, temperatures_k.size(), pressures_pa.size(),
                                   densities_kg_m3.size())
                     .front(),
                 altitudes_m.back(), vacuum_above_top),
      temperature_k_(column_table(altitudes_m, temperatures_k, "atmosphere.table.temperature",
                                  false, "K", method)),
      ln_pressure_(column_table(altitudes_m, pressures_pa, "atmosphere.table.pressure", true,
                                "ln(Pa)", method)),
      ln_density_(column_table(altitudes_m, densities_kg_m3, "atmosphere.table.density", true,
                               "ln(kg/m^3)", method)) {}

AtmosphereSample TableAtmosphere::do_at(double alt_geometric_m) const {
  const double t = temperature_k_(alt_geometric_m);
  const double p = std::exp(ln_pressure_(alt_geometric_m));
  const double rho = std::exp(ln_density_(alt_geometric_m));
  return {t, p, rho, ideal_gas_speed_of_sound_m_s(t, us76::k_m0),
          rho * us76::k_r_star * t / p};
}

}  // namespace simspace::env
