#include "simspace/design/vehicle_text.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "simspace/core/constants.hpp"

namespace simspace::design {
namespace {

constexpr double k_g0 = constants::k_g0_m_s2;
constexpr double k_p0 = constants::us76::k_p0_pa;

/// Where a stage lies on the body axis [m].
struct StageGeometry {
  double base_m = 0.0;
  double length_m = 0.0;
  double propellant_length_m = 0.0;
};

std::vector<StageGeometry> layout(const DesignRequirements& req,
                                  const std::vector<StageMasses>& stages) {
  std::vector<StageGeometry> g;
  double x = 0.0;
  for (std::size_t i = 0; i < stages.size(); ++i) {
    const StageRequirement& s = req.stages[i];
    const double r = 0.5 * s.diameter_m;
    StageGeometry sg;
    sg.base_m = x;
    sg.propellant_length_m =
        stages[i].propellant_kg / (s.propellant_density_kg_m3 * std::numbers::pi * r * r);
    sg.length_m = 1.15 * sg.propellant_length_m + 0.4 * s.diameter_m;
    x += sg.length_m;
    g.push_back(sg);
  }
  return g;
}

double top_of(const std::vector<StageGeometry>& g) { return g.back().base_m + g.back().length_m; }

std::string num(double v) { return fmt::format("{:.6g}", v); }

std::string mass_block(const char* what, double m, double cg, double ixx, double iyy) {
  return fmt::format("{}: {{mass: {} kg, cg: {{x: {} m}},\n             inertia: {{xx: {} kg*m^2, "
                     "yy: {} kg*m^2, zz: {} kg*m^2}}}}",
                     what, num(m), num(cg), num(ixx), num(iyy), num(iyy));
}

/// The trapezoidal mean of a thrust shape over its normalised time.
double shape_mean(const std::vector<double>& shape) {
  const std::size_t n = shape.size();
  double mean = 0.0;
  for (std::size_t k = 0; k + 1 < n; ++k) {
    mean += 0.5 * (shape[k] + shape[k + 1]) / static_cast<double>(n - 1);
  }
  return mean;
}

/// A solid's burn time for its thrust-to-weight at ignition: thrust0 = T/W g0 m0 is the
/// shape's first value, the impulse g0 Isp mp its integral.
double solid_burn_time_s(const StageRequirement& s, double propellant_kg, double m0_kg) {
  const double scale = s.thrust_to_weight * k_g0 * m0_kg / std::max(s.thrust_shape[0], 1e-3);
  return k_g0 * s.isp_vacuum_s * propellant_kg / (scale * shape_mean(s.thrust_shape));
}

std::string solid_motor(const StageRequirement& s, const StageMasses& m, double m0_kg,
                        double base_m) {
  const std::vector<double>& shape = s.thrust_shape;
  const std::size_t n = shape.size();
  const double burn_s = m.burn_time_s > 0.0 ? m.burn_time_s : solid_burn_time_s(s, m.propellant_kg, m0_kg);
  const double thrust0 = k_g0 * s.isp_vacuum_s * m.propellant_kg / (burn_s * shape_mean(shape)) * shape[0];
  const double exit_area = k_g0 * (s.isp_vacuum_s - s.isp_sea_level_s) * m.propellant_kg / burn_s / k_p0;
  std::string times, values;
  for (std::size_t k = 0; k < n; ++k) {
    if (k > 0) {
      times += ", ";
      values += ", ";
    }
    times += num(static_cast<double>(k) / static_cast<double>(n - 1));
    values += num(shape[k]);
  }
  return fmt::format(
      "        - name: {}\n          type: solid\n          vacuum_isp: {} s\n"
      "          burn_time: {} s                 # thrust at ignition {} kN (T/W {:.4g})\n"
      "          thrust_shape: {{time: {{values: [{}], unit: s}}, value: [{}]}}\n"
      "          nozzle_exit_area: {} m^2\n          thrust_point: {{x: {} m}}\n",
      motor_name(s), num(s.isp_vacuum_s), num(burn_s), num(thrust0 / 1e3), thrust0 / (k_g0 * m0_kg),
      times, values, num(exit_area), num(base_m));
}

std::string liquid_motor(const StageRequirement& s, const StageMasses& m, double m0_kg, double base_m) {
  const double thrust = m.vacuum_thrust_n > 0.0 ? m.vacuum_thrust_n : s.thrust_to_weight * k_g0 * m0_kg;
  return fmt::format(
      "        - name: {}\n          type: liquid\n          vacuum_thrust: {} kN\n"
      "          vacuum_isp: {} s\n          sea_level_isp: {} s\n          thrust_point: {{x: {} m}}\n",
      motor_name(s), num(thrust / 1e3), num(s.isp_vacuum_s), num(s.isp_sea_level_s), num(base_m));
}

std::string stage_text(const DesignRequirements& req, const std::vector<StageMasses>& stages,
                       const std::vector<StageGeometry>& g, std::size_t i, double payload_kg) {
  const StageRequirement& s = req.stages[i];
  const StageMasses& m = stages[i];
  const double r = 0.5 * s.diameter_m, L = g[i].length_m, Lp = g[i].propellant_length_m;
  const double m0 = ignition_mass_kg(stages, i, req, payload_kg);
  std::string t = fmt::format("    - name: {}\n", s.name);
  t += "      " + mass_block("dry", m.structure_kg, g[i].base_m + 0.5 * L, m.structure_kg * r * r,
                             m.structure_kg * (0.5 * r * r + L * L / 12.0)) + "\n";
  t += "      " + mass_block("propellant", m.propellant_kg, g[i].base_m + 0.1 * L + 0.5 * Lp,
                             0.5 * m.propellant_kg * r * r,
                             m.propellant_kg * (0.25 * r * r + Lp * Lp / 12.0)) + "\n";
  t += "      motors:\n";
  t += s.solid ? solid_motor(s, m, m0, g[i].base_m) : liquid_motor(s, m, m0, g[i].base_m);
  return t;
}

/// Inert parts: the payload first (items[0], the key level 3 moves), then the others; on the
/// body the items stack above the top stage and the payload above them.
std::string items_text(const DesignRequirements& req, double top_m, double payload_kg) {
  const double r = 0.5 * req.stages.back().diameter_m;
  auto item = [&](const std::string& name, double m, double base, double len) {
    return fmt::format("    - {{name: {}, mass: {} kg, cg: {{x: {} m}},\n       inertia: {{xx: {} "
                       "kg*m^2, yy: {} kg*m^2, zz: {} kg*m^2}}}}\n",
                       name, num(m), num(base + 0.5 * len), num(0.5 * m * r * r),
                       num(m * (0.25 * r * r + len * len / 12.0)),
                       num(m * (0.25 * r * r + len * len / 12.0)));
  };
  std::string others;
  double x = top_m;
  for (const ItemRequirement& it : req.items) {
    others += item(it.name, it.mass_kg, x, it.length_m);
    x += it.length_m;
  }
  return "  items:\n" + item("payload", payload_kg, x, 1.0) + others;
}

double widest_diameter_m(const DesignRequirements& req) {
  double d = 0.0;
  for (const StageRequirement& s : req.stages) d = std::max(d, s.diameter_m);
  return d;
}

std::string aero_text(const DesignRequirements& req, const std::vector<StageGeometry>& g,
                      double nose_m) {
  const double d_max = widest_diameter_m(req);
  const double area = reference_area_m2(req);
  std::string t = "  aerodynamics:\n";
  for (std::size_t k = 0; k < g.size(); ++k) {
    const double base = g[k].base_m;
    t += fmt::format(
        "    - name: stack{}                     # stages {}..{} and what is above them\n"
        "      type: rocket\n      reference_area: {} m^2\n      reference_diameter: {} m\n"
        "      axial_force:\n        table:\n"
        "          axes: [{{variable: mach, breakpoints: [0, 0.5, 0.8, 0.95, 1.05, 1.2, 1.5, 2, 3, 4, 6, 10]}}]\n"
        "          values: [0.30, 0.30, 0.32, 0.45, 0.62, 0.64, 0.58, 0.50, 0.40, 0.34, 0.28, 0.24]\n"
        "          extrapolation: clamp\n"
        "      normal_force_slope: 2.5 rad^-1\n      cp_station: {} m\n      c5: -20\n      c7: -20\n",
        k + 1, k + 1, g.size(), num(area), num(d_max), num(base + 0.7 * (nose_m - base)));
  }
  return t;
}

}  // namespace

double reference_area_m2(const DesignRequirements& req) {
  const double d = widest_diameter_m(req);
  return 0.25 * std::numbers::pi * d * d;
}

std::vector<StageMasses> with_fixed_motors(const DesignRequirements& req,
                                           std::vector<StageMasses> stages, double payload_kg) {
  for (std::size_t i = 0; i < stages.size(); ++i) {
    const StageRequirement& s = req.stages[i];
    const double m0 = ignition_mass_kg(stages, i, req, payload_kg);
    if (s.solid) {
      stages[i].burn_time_s = solid_burn_time_s(s, stages[i].propellant_kg, m0);
    } else {
      stages[i].vacuum_thrust_n = s.thrust_to_weight * k_g0 * m0;
    }
  }
  return stages;
}

double ignition_mass_kg(const std::vector<StageMasses>& stages, std::size_t i,
                        const DesignRequirements& req, double payload_kg) {
  double m = payload_kg;
  for (const ItemRequirement& it : req.items) {
    // An item jettisoned with a lower stage is gone by stage i's ignition.
    if (it.jettisoned_with < 0 || it.jettisoned_with >= static_cast<int>(i)) m += it.mass_kg;
  }
  for (std::size_t k = i; k < stages.size(); ++k) m += stages[k].propellant_kg + stages[k].structure_kg;
  return m;
}

std::string vehicle_text(const DesignRequirements& req, const std::vector<StageMasses>& stages,
                         double payload_kg, const std::string& level) {
  const std::vector<StageGeometry> g = layout(req, stages);
  double nose = top_of(g) + 1.0;
  for (const ItemRequirement& it : req.items) nose += it.length_m;
  std::string t = fmt::format(
      "# The vehicle of {} as {} sized it (simspace design, docs/design.md): {} stages, lift-off\n"
      "# mass {} kg with {} kg of payload. Layout, inertias and aerodynamics are ESTIMATED from the\n"
      "# requirements by the rules of docs/design.md, \"The written vehicle\". Body x forward from\n"
      "# the first stage's nozzle exit plane.\nvehicle:\n  stages:\n",
      req.file.filename().string(), level, stages.size(),
      num(ignition_mass_kg(stages, 0, req, payload_kg)), num(payload_kg));
  for (std::size_t i = 0; i < stages.size(); ++i) t += stage_text(req, stages, g, i, payload_kg);
  t += items_text(req, top_of(g), payload_kg);
  t += aero_text(req, g, nose);
  return t;
}

}  // namespace simspace::design
