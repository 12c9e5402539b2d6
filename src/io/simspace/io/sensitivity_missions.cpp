#include "simspace/io/sensitivity_missions.hpp"

#include <string>

#include "simspace/core/error.hpp"

namespace simspace::io {

SensitivityMissions sensitivity_missions(
    const std::function<std::shared_ptr<const sim::MissionConfig>(const std::vector<double>&)>&
        build,
    std::span<const double> values_si, std::span<const double> steps_si,
    std::span<const long> only_phase) {
  const std::size_t n = values_si.size();
  if (steps_si.size() != n || only_phase.size() != n) {
    throw InputError("design_variables", "expected " + std::to_string(n) +
                                             " steps and phases, one per value");
  }
  SensitivityMissions out;
  std::vector<double> v(values_si.begin(), values_si.end());
  for (std::size_t i = 0; i < n; ++i) {
    if (!(steps_si[i] > 0.0)) {
      throw InputError("design_variables", "expected a difference step > 0");
    }
    for (const double sign : {1.0, -1.0}) {
      v[i] = values_si[i] + sign * steps_si[i];
      out.moved.push_back(std::make_unique<sim::FlightModel>(build(v)));
    }
    v[i] = values_si[i];
  }
  out.nominal = std::make_unique<sim::FlightModel>(build(v));
  for (std::size_t i = 0; i < n; ++i) {
    sim::ParameterModels p;
    p.plus = out.moved[2 * i].get();
    p.minus = out.moved[2 * i + 1].get();
    p.step = steps_si[i];
    if (only_phase[i] >= 0) p.only_phase = static_cast<std::size_t>(only_phase[i]);
    out.parameters.push_back(p);
  }
  return out;
}

SensitivityMissions sensitivity_missions(MissionParameters& handles,
                                         std::span<const double> values_si,
                                         std::span<const double> steps_si) {
  const std::size_t n = handles.size();
  if (values_si.size() != n || steps_si.size() != n) {
    throw InputError("design_variables", "expected " + std::to_string(n) +
                                             " values and steps, one per key");
  }
  std::vector<long> phases;
  for (std::size_t i = 0; i < n; ++i) phases.push_back(handles.phase_of(i));
  return sensitivity_missions(
      [&handles](const std::vector<double>& v) { return handles.apply(v); }, values_si, steps_si,
      phases);
}

}  // namespace simspace::io
