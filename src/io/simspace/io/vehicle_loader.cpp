#include "simspace/io/vehicle_loader.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <array>
#include <string>
#include <utility>

#include "simspace/core/constants.hpp"
#include "simspace/io/dave_ml_vehicle.hpp"
#include "simspace/io/loader_support.hpp"
#include "simspace/io/table_loader.hpp"
#include "simspace/vehicle/scaled_aero.hpp"

namespace simspace::io {
namespace {

constexpr std::array<std::string_view, 3> k_xyz{"x", "y", "z"};
constexpr Dimension k_per_rad = Dim::angle.pow(-1);

/// The misalignment angles of eq. 26, `{xi, eta}`, zero when absent.
std::pair<double, double> read_misalignment(const ConfigNode& motor) {
  const ConfigNode* node = motor.find("misalignment");
  if (node == nullptr) {
    return {0.0, 0.0};
  }
  return {read_in_or(*node, "xi", ranges::k_misalignment_xi, 0.0),
          read_in_or(*node, "eta", ranges::k_misalignment_eta, 0.0)};
}

/// A solid motor's thrust curve from `thrust_shape` (a normalised shape: any positive scale),
/// an optional `burn_time` (the shape's time axis stretched to it) and `vacuum_isp`: the
/// curve k * shape whose vacuum impulse is g0 Isp m_p (eq. 18: I_design = g0 Isp m_p - P_des
/// A_e t_burn), the scale k from the shape's own integral (the motor's, exact for its method).
interp::Table1D thrust_from_shape(const ConfigNode& m, const std::string& name,
                                  double propellant_kg, double design_pressure_pa,
                                  double exit_area_m2) {
  const ConfigNode& node = m.at("thrust_shape", "a normalised thrust shape {time, value}");
  const interp::Table1D shape =
      read_table1d(node, ColumnSpec{"time", Dim::time, &ranges::k_time_since_ignition},
                   ColumnSpec{"value", Dim::dimensionless, &ranges::k_thrust_shape},
                   name + ".thrust_shape", interp::Extrapolation::clamp);
  std::array<interp::Axis, 1> axes = shape.axes();
  std::vector<double>& bp = axes[0].breakpoints;
  if (const ConfigNode* burn = m.find("burn_time")) {
    const double t_b = read_in(*burn, ranges::k_burn_time);
    const double stretch = t_b / bp.back();
    for (double& t : bp) t *= stretch;
    bp.back() = t_b;
  }
  const double isp_s = read_in(m, "vacuum_isp", ranges::k_isp);
  const interp::Table1D unit(name + ".thrust_shape", axes, shape.data(), shape.methods(), "N");
  const vehicle::SolidMotorConfig probe{.name = name, .thrust_N_vs_time_s = unit,
                                        .propellant_mass_kg = propellant_kg};
  const double shape_impulse =
      located(node, [&] { return vehicle::SolidMotor(probe); }).design_total_impulse_Ns();
  const double design_impulse =
      constants::k_g0_m_s2 * isp_s * propellant_kg - design_pressure_pa * exit_area_m2 * bp.back();
  if (!(design_impulse > 0.0)) {
    fail_at(m.at("vacuum_isp"), "the vacuum impulse g0 Isp m_p does not exceed the nozzle's "
                                "pressure term P_des A_e t_burn: no thrust is left");
  }
  std::vector<double> thrust = shape.data();
  for (double& f : thrust) f *= design_impulse / shape_impulse;
  return interp::Table1D(name + ".thrust_curve", axes, std::move(thrust), shape.methods(), "N");
}

interp::Table1D read_thrust_curve(const ConfigNode& m, const std::string& name,
                                  double propellant_kg, double design_pressure_pa,
                                  double exit_area_m2) {
  if (m.has("thrust_shape")) {
    if (m.has("thrust_curve")) {
      fail_at(m.at("thrust_shape"), "give thrust_curve or thrust_shape with vacuum_isp, not both");
    }
    return thrust_from_shape(m, name, propellant_kg, design_pressure_pa, exit_area_m2);
  }
  return read_table1d(
      m.at("thrust_curve", "a thrust curve {time, thrust}, or thrust_shape and vacuum_isp"),
      ColumnSpec{"time", Dim::time, &ranges::k_time_since_ignition},
      ColumnSpec{"thrust", Dim::force, &ranges::k_thrust}, name + ".thrust_curve",
      interp::Extrapolation::clamp);
}

vehicle::SolidMotorConfig read_solid(const ConfigNode& m, std::string name,
                                     const double* default_propellant_kg) {
  const double p_des = read_in_or(m, "design_pressure", ranges::k_design_pressure, 0.0);
  const double a_e = read_in_or(m, "nozzle_exit_area", ranges::k_nozzle_exit_area, 0.0);
  const double propellant_kg = m.has("propellant_mass") || default_propellant_kg == nullptr
                                   ? read_in(m, "propellant_mass", ranges::k_propellant_mass)
                                   : *default_propellant_kg;
  vehicle::SolidMotorConfig c{
      .name = name,
      .thrust_N_vs_time_s = read_thrust_curve(m, name, propellant_kg, p_des, a_e),
      .design_pressure_pa = p_des,
      .nozzle_exit_area_m2 = a_e,
      .propellant_mass_kg = propellant_kg,
  };
  std::tie(c.misalignment_xi_rad, c.misalignment_eta_rad) = read_misalignment(m);
  c.thrust_point_body_m = read_vec3_in_or_zero(m, "thrust_point", k_xyz, ranges::k_body_station);
  c.thrust_scale = read_in_or(m, "thrust_scale", ranges::k_thrust_scale, 1.0);
  return c;
}

vehicle::LiquidMotorConfig read_liquid(const ConfigNode& m, std::string name) {
  vehicle::LiquidMotorConfig c;
  c.name = name;
  c.isp_gravity_m_s2 = read_in_or(m, "isp_gravity", ranges::k_isp_gravity, constants::k_g0_m_s2);
  if (const ConfigNode* dml = m.find("dave_ml")) {
    if (m.has("vacuum_thrust") || m.has("vacuum_isp")) {
      fail_at(*dml, "give either dave_ml or vacuum_thrust and vacuum_isp, not both");
    }
    read_dave_ml_thrust(*dml, c);
  } else {
    c.vacuum_thrust_N = read_in(m, "vacuum_thrust", ranges::k_positive_thrust);
    c.vacuum_isp_s = read_in(m, "vacuum_isp", ranges::k_isp);
  }
  if (m.has("sea_level_thrust")) {
    c.sea_level_thrust_N = read_in(m, "sea_level_thrust", ranges::k_positive_thrust);
  }
  if (m.has("sea_level_isp")) {
    c.sea_level_isp_s = read_in(m, "sea_level_isp", ranges::k_isp);
  }
  c.nozzle_exit_area_m2 = read_in_or(m, "nozzle_exit_area", ranges::k_nozzle_exit_area, 0.0);
  c.sea_level_pressure_pa =
      read_in_or(m, "sea_level_pressure", ranges::k_reference_pressure, constants::us76::k_p0_pa);
  if (const ConfigNode* throttle = m.find("throttle")) {
    c.throttle_vs_time_s =
        read_table1d(*throttle, ColumnSpec{"time", Dim::time, &ranges::k_time_since_ignition},
                     ColumnSpec{"value", Dim::dimensionless, &ranges::k_throttle},
                     name + ".throttle", interp::Extrapolation::clamp);
  }
  c.tank = m.get_or("tank", "");
  std::tie(c.misalignment_xi_rad, c.misalignment_eta_rad) = read_misalignment(m);
  c.thrust_point_body_m = read_vec3_in_or_zero(m, "thrust_point", k_xyz, ranges::k_body_station);
  c.thrust_scale = read_in_or(m, "thrust_scale", ranges::k_thrust_scale, 1.0);
  return c;
}

/// A stage's `mass_table`: columns `consumed` (mass), `cg_x`, `cg_y`, `cg_z` (length), `ixx`,
/// `iyy`, `izz`, `ixy`, `ixz`, `iyz` (inertia), inline or from a CSV file, with an optional
/// `method` (default linear). Inline, the lateral columns (cg_y, cg_z, ixy, ixz, iyz) may be
/// left out (zero). Outside its range a table holds its end values (the vehicle checks that
/// it covers 0 .. capacity; only a propellant overshoot of the event location can leave it).
vehicle::StageMassTable read_mass_table(const ConfigNode& node, const std::string& stage) {
  static constexpr std::array<std::string_view, 9> k_names{"cg_x", "cg_y", "cg_z", "ixx", "iyy",
                                                           "izz",  "ixy",  "ixz",  "iyz"};
  static constexpr std::array<bool, 9> k_optional{false, true, true, false, false,
                                                  false, true, true, true};
  if (!node.is_map()) {
    fail_at(node,
            "expected a mass table {consumed: [...], cg_x: [...], ..., ixx: [...], ...} "
            "or {file: table.csv}");
  }
  std::vector<ColumnSpec> specs{ColumnSpec{"consumed", Dim::mass, &ranges::k_consumed}};
  std::array<int, 9> column_of{};
  for (std::size_t k = 0; k < k_names.size(); ++k) {
    if (k_optional[k] && !node.has("file") && !node.has(k_names[k])) {
      column_of[k] = -1;
      continue;
    }
    column_of[k] = static_cast<int>(specs.size());
    const Range* range =
        k < 3 ? &ranges::k_body_station : (k < 6 ? &ranges::k_moment_of_inertia : nullptr);
    specs.push_back(ColumnSpec{k_names[k], k < 3 ? Dim::length : Dim::inertia, range});
  }
  std::vector<Column> columns = read_columns(node, specs);
  require_strictly_increasing(columns[0], "consumed");
  const interp::Method method = read_method(node, "method", interp::Method::linear);
  const auto table = [&](std::size_t k) {
    std::vector<double> values = column_of[k] < 0
                                     ? std::vector<double>(columns[0].values_si.size(), 0.0)
                                     : columns[static_cast<std::size_t>(column_of[k])].values_si;
    interp::Axis axis{"consumed", "kg", columns[0].values_si, interp::Extrapolation::clamp};
    return located(node, [&] {
      return interp::Table1D(stage + ".mass_table." + std::string(k_names[k]), {std::move(axis)},
                             std::move(values), method, k < 3 ? "m" : "kg m^2");
    });
  };
  return vehicle::StageMassTable{table(0), table(1), table(2), table(3), table(4),
                                 table(5), table(6), table(7), table(8)};
}

/// A stage; `upper_full` are the full mass properties of the stages listed after it (which a
/// DAVE-ML stack model includes).
vehicle::StageConfig read_stage(const ConfigNode& s,
                                std::span<const vehicle::MassProperties> upper_full) {
  vehicle::StageConfig stage;
  stage.name = s.at("name", "the stage name").as_string();
  if (const ConfigNode* dml = s.find("dave_ml")) {
    for (const char* key : {"dry", "propellant", "mass_table"}) {
      if (s.has(key)) {
        fail_at(s.at(key), "a stage whose mass properties come from dave_ml has no " +
                               std::string(key) + " key");
      }
    }
    read_dave_ml_mass(*dml, upper_full, stage);
  } else {
    stage.dry = read_mass_properties(s.at("dry", "the dry mass properties {mass, cg, inertia}"));
    if (const ConfigNode* p = s.find("propellant")) {
      stage.propellant = read_mass_properties(*p);
    }
    if (const ConfigNode* table = s.find("mass_table")) {
      stage.mass_table = read_mass_table(*table, stage.name);
    }
  }
  const ConfigNode* motors = s.find("motors");
  if (motors == nullptr) {
    return stage;
  }
  // A stage's only solid motor burns the whole tank unless told otherwise.
  std::vector<std::string> types;
  for (const ConfigNode& m : motors->items()) {
    types.push_back(m.one_of("type", {"solid", "liquid"}));
  }
  const bool one_solid = std::count(types.begin(), types.end(), "solid") == 1;
  std::size_t k = 0;
  for (const ConfigNode& m : motors->items()) {
    std::string name = m.at("name", "the motor name").as_string();
    if (types[k++] == "solid") {
      const double* whole_tank = one_solid ? &stage.propellant.mass_kg : nullptr;
      stage.motors.emplace_back(read_solid(m, std::move(name), whole_tank));
    } else {
      stage.motors.emplace_back(read_liquid(m, std::move(name)));
    }
    // The motor model checks itself now, so that its errors point at its own entry.
    located(m, [&] {
      (void)vehicle::Motor(stage.motors.back());
      return 0;
    });
  }
  return stage;
}

vehicle::Coefficient coefficient(const ConfigNode& a, std::string_view key, const Dimension& dim,
                                 const std::string& model) {
  const ConfigNode* node = a.find(key);
  if (node == nullptr) {
    return vehicle::Coefficient(0.0);
  }
  return read_coefficient(*node, dim, model + "." + std::string(key));
}

std::shared_ptr<const vehicle::AeroModel> read_aero(const ConfigNode& a) {
  if (a.has("dave_ml")) {
    return read_dave_ml_aero(a);
  }
  const std::string name = a.at("name", "the model name").as_string();
  const std::string type = a.one_of("type", {"body_axis", "rocket"});
  const auto c = [&](std::string_view key, const Dimension& dim = Dim::dimensionless) {
    return coefficient(a, key, dim, name);
  };
  if (type == "body_axis") {
    vehicle::BodyAxisAeroConfig cfg;
    cfg.name = name;
    cfg.reference_area_m2 = read_in(a, "reference_area", ranges::k_reference_area);
    cfg.span_m = read_in(a, "span", ranges::k_reference_length);
    cfg.chord_m = read_in(a, "chord", ranges::k_reference_length);
    cfg.moment_reference_body_m =
        read_vec3_in_or_zero(a, "moment_reference", k_xyz, ranges::k_body_station);
    cfg.lift = c("lift");
    cfg.drag = c("drag");
    cfg.side_force = c("side_force");
    cfg.roll = c("roll");
    cfg.pitch = c("pitch");
    cfg.yaw = c("yaw");
    cfg.clp = c("clp", k_per_rad);
    cfg.clr = c("clr", k_per_rad);
    cfg.cmq = c("cmq", k_per_rad);
    cfg.cnp = c("cnp", k_per_rad);
    cfg.cnr = c("cnr", k_per_rad);
    return located(a, [&] { return std::make_shared<vehicle::BodyAxisAero>(std::move(cfg)); });
  }
  vehicle::RocketAeroConfig cfg;
  cfg.name = name;
  cfg.reference_area_m2 = read_in(a, "reference_area", ranges::k_reference_area);
  cfg.reference_diameter_m = read_in(a, "reference_diameter", ranges::k_reference_length);
  cfg.axial_force = c("axial_force");
  cfg.normal_force_slope_per_rad = c("normal_force_slope", k_per_rad);
  cfg.cp_station_body_m = c("cp_station", Dim::length);
  cfg.c1_roll_per_yaw_incidence_per_rad = c("c1", k_per_rad);
  cfg.c2_roll_damping = c("c2");
  cfg.c3_roll_per_yaw_rate = c("c3");
  cfg.c4_pitch_per_pitch_incidence_per_rad = c("c4", k_per_rad);
  cfg.c5_pitch_damping = c("c5");
  cfg.c6_yaw_per_yaw_incidence_rate = c("c6");
  cfg.c7_yaw_damping = c("c7");
  return located(a, [&] { return std::make_shared<vehicle::RocketAero>(std::move(cfg)); });
}

}  // namespace

std::shared_ptr<const vehicle::AeroModel> VehicleModels::find_aero(std::string_view name) const {
  for (const auto& model : aerodynamics) {
    if (model->name() == name) {
      return model;
    }
  }
  return nullptr;
}

std::string VehicleModels::aero_names() const {
  std::vector<std::string> names;
  for (const auto& model : aerodynamics) {
    names.push_back(model->name());
  }
  return names.empty() ? std::string("none") : fmt::format("{}", fmt::join(names, ", "));
}

vehicle::MassProperties read_mass_properties(const ConfigNode& node) {
  if (!node.is_map()) {
    fail_at(node, "expected mass properties {mass, cg: {x, y, z}, inertia: {xx, yy, zz, ...}}");
  }
  if (const ConfigNode* dml = node.find("dave_ml")) {
    return read_dave_ml_part(*dml);
  }
  vehicle::MassProperties props;
  props.mass_kg = read_in(node, "mass", ranges::k_part_mass);
  props.cg_body_m = read_vec3_in_or_zero(node, "cg", k_xyz, ranges::k_body_station);
  if (const ConfigNode* inertia = node.find("inertia")) {
    const auto moment = [&](std::string_view key) {
      return read_in_or(*inertia, key, ranges::k_moment_of_inertia, 0.0);
    };
    const auto product = [&](std::string_view key) {
      return inertia->quantity_or(key, Dim::inertia, 0.0);
    };
    const double xx = moment("xx"), yy = moment("yy"), zz = moment("zz");
    const double xy = product("xy"), xz = product("xz"), yz = product("yz");
    props.inertia_cg_body_kg_m2 << xx, xy, xz, xy, yy, yz, xz, yz, zz;
  }
  const ConfigNode* inertia = node.find("inertia");
  located(inertia != nullptr ? *inertia : node, [&] {
    vehicle::require_valid(props, node.where().key);
    return 0;
  });
  return props;
}

VehicleModels read_vehicle(const ConfigNode& node) {
  VehicleModels out;
  vehicle::VehicleConfig config;
  const ConfigNode& stages = node.at("stages", "a list of stages");
  if (!stages.is_sequence() || stages.size() == 0) {
    fail_at(stages, "expected a list of at least one stage");
  }
  // Upper stages first: a DAVE-ML stack model of a lower stage removes them.
  std::vector<vehicle::MassProperties> upper_full;
  for (auto s = stages.items().rbegin(); s != stages.items().rend(); ++s) {
    config.stages.push_back(read_stage(*s, upper_full));
    upper_full.push_back(full_stage(config.stages.back()));
  }
  std::reverse(config.stages.begin(), config.stages.end());
  if (const ConfigNode* items = node.find("items")) {
    for (const ConfigNode& i : items->items()) {
      vehicle::ItemConfig item;
      item.name = i.at("name", "the item name").as_string();
      item.mass = read_mass_properties(i);
      config.items.push_back(std::move(item));
    }
  }
  // The vehicle's own checks (unique names, tanks and motors agreeing) are keyed by a part's
  // name: report them at that part's entry.
  std::vector<const ConfigNode*> parts;
  for (const ConfigNode& s : stages.items()) {
    parts.push_back(&s);
  }
  if (const ConfigNode* items = node.find("items")) {
    for (const ConfigNode& i : items->items()) {
      parts.push_back(&i);
    }
  }
  try {
    out.vehicle = std::make_shared<vehicle::Vehicle>(std::move(config));
  } catch (const InputError& e) {
    const ConfigNode* where = &node;
    for (const ConfigNode* part : parts) {
      if (part->at("name").as_string() == e.where().key) {
        where = part;
        break;
      }
    }
    throw InputError(where->where(), e.message() + " [" + e.where().key + "]");
  }
  if (const ConfigNode* aero = node.find("aerodynamics")) {
    for (const ConfigNode& a : aero->items()) {
      std::shared_ptr<const vehicle::AeroModel> model = read_aero(a);
      const double axial = read_in_or(a, "axial_scale", ranges::k_aero_scale, 1.0);
      const double normal = read_in_or(a, "normal_scale", ranges::k_aero_scale, 1.0);
      if (axial != 1.0 || normal != 1.0 || a.has("axial_scale") || a.has("normal_scale")) {
        model = std::make_shared<vehicle::ScaledAero>(std::move(model), axial, normal);
      }
      if (out.find_aero(model->name())) {
        throw InputError(a.at("name").where(),
                         "two aerodynamic models are called '" + model->name() + "'");
      }
      out.aerodynamics.push_back(std::move(model));
    }
  }
  return out;
}

}  // namespace simspace::io
