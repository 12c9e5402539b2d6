#include "simspace/io/dave_ml_vehicle.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "simspace/core/constants.hpp"
#include "simspace/daveml/model.hpp"
#include "simspace/daveml/units.hpp"
#include "simspace/io/loader_support.hpp"
#include "simspace/io/quantity.hpp"
#include "simspace/io/table_loader.hpp"
#include "simspace/vehicle/dave_ml_aero.hpp"

namespace simspace::io {
namespace {

using Constants = std::vector<std::pair<std::uint32_t, double>>;

constexpr std::array<std::string_view, 3> k_xyz{"x", "y", "z"};
/// Relative tolerance on a model's mass falling by exactly the propellant consumed.
constexpr double k_mass_balance_rel = 1e-9;

daveml::Model load_model(const ConfigNode& node) {
  if (!node.is_map()) fail_at(node, "expected a map {file: model.dml, inputs: ..., outputs: ...}");
  const ConfigNode& file = node.at("file", "the DAVE-ML file");
  return daveml::Model::load(file.as_path(), file.where());
}

/// The unit of a variable; an unknown one is an error at its variableDef.
daveml::Unit unit_of(const daveml::Variable& v) {
  const std::optional<daveml::Unit> unit = daveml::find_unit(v.units);
  if (!unit) {
    throw InputError(v.where, "unknown units '" + v.units +
                                  "' (docs/dave-ml.md lists the known "
                                  "ones)");
  }
  return *unit;
}

const daveml::Variable& variable_at(const daveml::Model& model, const ConfigNode& value) {
  const std::string& id = value.as_string();
  const daveml::Variable* v = model.find(id);
  if (v == nullptr)
    fail_at(value, "the DAVE-ML model " + model.file() + " has no varID '" + id + "'");
  return *v;
}

/// The unit of `v`, which must measure `si` (an SI unit as daveml::Unit::si writes it).
daveml::Unit unit_measuring(const daveml::Variable& v, std::string_view si, const ConfigNode& at) {
  const daveml::Unit unit = unit_of(v);
  if (unit.si != si) {
    fail_at(at, fmt::format("'{}' is in '{}' ({}), expected a value in {}", v.var_id, v.units,
                            unit.si.empty() ? "dimensionless" : unit.si,
                            si.empty() ? "a dimensionless unit" : std::string(si)));
  }
  return unit;
}

bool is_number(const ConfigNode& node) {
  return node.is_scalar() && parse_number(node.as_string()).has_value();
}

/// Reads an `inputs:` map; a number is a constant in the variable's own units, a name is handed
/// to `flight` (which returns false for a name it does not know). Checks that every input the
/// model leaves free is mapped.
template <typename Flight>
Constants read_inputs(const daveml::Model& model, const ConfigNode& parent, Flight&& flight) {
  Constants constants;
  std::vector<std::uint32_t> mapped;
  if (const ConfigNode* inputs = parent.find("inputs")) {
    for (const ConfigNode& entry : inputs->entries()) {
      const daveml::Variable* v = model.find(entry.name());
      if (v == nullptr) fail_at(entry, "the DAVE-ML model has no varID '" + entry.name() + "'");
      if (v->computed) {
        fail_at(entry, "'" + entry.name() + "' is computed by the DAVE-ML model, not an input");
      }
      if (is_number(entry)) {
        constants.emplace_back(v->slot, entry.as_double());
      } else if (!flight(*v, entry)) {
        fail_at(entry, "'" + entry.as_string() + "' is not a flight quantity this model can read");
      }
      mapped.push_back(v->slot);
    }
  }
  for (const daveml::Variable& v : model.variables()) {
    if (v.free_input && std::find(mapped.begin(), mapped.end(), v.slot) == mapped.end()) {
      fail_at(parent, "the DAVE-ML input '" + v.var_id + "' (" + model.file() +
                          ") is not mapped under inputs:");
    }
  }
  return constants;
}

/// One output: a variable's slot and its factor to SI, or a constant (SI).
struct Output {
  std::optional<std::uint32_t> slot;
  double factor = 1.0;
  double constant_si = 0.0;
  double value(const std::vector<double>& slots) const {
    return slot ? factor * slots[*slot] : constant_si;
  }
};

Output read_output(const daveml::Model& model, const ConfigNode& outputs, std::string_view key,
                   std::string_view si, bool required) {
  const ConfigNode* node = required ? &outputs.at(key, "a varID of the model") : outputs.find(key);
  if (node == nullptr) return Output{};
  Output out;
  if (is_number(*node)) {
    out.constant_si = node->as_double();
    return out;
  }
  const daveml::Variable& v = variable_at(model, *node);
  out.slot = v.slot;
  out.factor = unit_measuring(v, si, *node).factor;
  return out;
}

// ---- Aerodynamics ---------------------------------------------------------------------------

/// S, b or c: a quantity beside the outputs, or a model variable that must not depend on the
/// flight (the same at two different flight conditions).
double reference_value(const daveml::Model& model, const ConfigNode& d, std::string_view key,
                       const Dimension& dim, std::string_view si,
                       const vehicle::DaveMlAeroConfig& cfg) {
  if (d.has(key)) return read_non_negative(d, key, dim, false);
  const ConfigNode& outputs = d.at("outputs", "the outputs map");
  const ConfigNode& node = outputs.at(key, "a varID of the model or a quantity beside outputs");
  const Output out = read_output(model, outputs, key, si, true);
  const auto at = [&](double flight) {
    Constants inputs = cfg.constants;
    for (const vehicle::DaveMlAeroInput& i : cfg.inputs) inputs.emplace_back(i.slot, flight);
    return out.value(model.evaluate(inputs));
  };
  const double value = at(0.0);
  if (!(std::isfinite(value) && value > 0.0 && value == at(1.0))) {
    fail_at(node,
            fmt::format("{} is {}: it must be > 0 and not depend on flight inputs", key, value));
  }
  return value;
}

}  // namespace

std::shared_ptr<const vehicle::AeroModel> read_dave_ml_aero(const ConfigNode& entry) {
  const ConfigNode& d = entry.at("dave_ml", "the DAVE-ML model {file, inputs, outputs}");
  const daveml::Model model = load_model(d);
  vehicle::DaveMlAeroConfig cfg;
  cfg.name = entry.at("name", "the model name").as_string();
  cfg.constants = read_inputs(model, d, [&](const daveml::Variable& v, const ConfigNode& value) {
    const auto q = vehicle::aero_quantity_from_name(value.as_string());
    if (!q) return false;
    const daveml::Unit unit = unit_measuring(v, vehicle::si_unit(*q), value);
    cfg.inputs.push_back(vehicle::DaveMlAeroInput{*q, v.slot, 1.0 / unit.factor});
    return true;
  });
  auto program = std::make_shared<daveml::Program>(model.program());
  const ConfigNode& outputs = d.at("outputs", "the outputs map");
  constexpr std::array<std::string_view, 6> k_coefficients{"lift", "drag",  "side_force",
                                                           "roll", "pitch", "yaw"};
  for (std::size_t k = 0; k < k_coefficients.size(); ++k) {
    const Output out = read_output(model, outputs, k_coefficients[k], "", true);
    if (out.slot && out.factor != 1.0) {
      fail_at(outputs.at(k_coefficients[k]), "a coefficient must be in nd");
    }
    cfg.coefficient_slots[k] = out.slot ? *out.slot : program->add_slot(out.constant_si);
  }
  cfg.geometry.reference_area_m2 =
      reference_value(model, d, "reference_area", Dim::area, "m^2", cfg);
  cfg.geometry.span_m = reference_value(model, d, "span", Dim::length, "m", cfg);
  cfg.geometry.chord_m = reference_value(model, d, "chord", Dim::length, "m", cfg);
  cfg.geometry.moment_reference_body_m =
      read_vec3_in_or_zero(d, "moment_reference", k_xyz, ranges::k_body_station);
  cfg.program = std::move(program);
  return located(entry, [&] { return std::make_shared<vehicle::DaveMlAero>(std::move(cfg)); });
}

// ---- Mass properties ------------------------------------------------------------------------

namespace {

/// The inertia model of a stage: mass properties as a function of its propellant consumed.
class MassModel {
 public:
  MassModel(const ConfigNode& node, std::span<const vehicle::MassProperties> upper_full)
      : model_(load_model(node)), upper_(upper_full) {
    constants_ = read_inputs(model_, node, [&](const daveml::Variable& v, const ConfigNode& value) {
      if (value.as_string() != "consumed") return false;
      consumed_slot_ = v.slot;
      consumed_scale_ = 1.0 / unit_measuring(v, "kg", value).factor;
      return true;
    });
    const ConfigNode& outputs = node.at("outputs", "the outputs map");
    constexpr std::array<std::string_view, 10> k_keys{"mass", "cg_x", "cg_y", "cg_z", "ixx",
                                                      "iyy",  "izz",  "ixy",  "ixz",  "iyz"};
    for (std::size_t k = 0; k < k_keys.size(); ++k) {
      const std::string_view si = k == 0 ? "kg" : k < 4 ? "m" : "kg m^2";
      outputs_[k] = read_output(model_, outputs, k_keys[k], si, k < 7);
    }
    reference_ = read_vec3_in_or_zero(node, "reference_point", k_xyz, ranges::k_body_station);
    stack_ = node.get_or("stack", false);
  }

  bool has_consumed() const { return consumed_slot_.has_value(); }

  /// The stage's mass properties with `consumed_kg` burned (the stages above removed for a
  /// stack model). Products of inertia in DAVE-ML are the integrals of x y dm (AIAA): the
  /// tensor element is their negative.
  vehicle::MassProperties at(double consumed_kg) const {
    Constants inputs = constants_;
    if (consumed_slot_) inputs.emplace_back(*consumed_slot_, consumed_kg * consumed_scale_);
    const std::vector<double> s = model_.evaluate(inputs);
    const auto o = [&](std::size_t k) { return outputs_[k].value(s); };
    vehicle::MassProperties p;
    p.mass_kg = o(0);
    p.cg_body_m = reference_ + Vec3(o(1), o(2), o(3));
    p.inertia_cg_body_kg_m2 << o(4), -o(7), -o(8), -o(7), o(5), -o(9), -o(8), -o(9), o(6);
    return stack_ ? remove_upper(p) : p;
  }

 private:
  vehicle::MassProperties remove_upper(const vehicle::MassProperties& whole) const {
    double m = whole.mass_kg;
    Vec3 moment = whole.mass_kg * whole.cg_body_m;
    Mat3 j =
        whole.inertia_cg_body_kg_m2 + vehicle::parallel_axis_term(whole.mass_kg, whole.cg_body_m);
    for (const vehicle::MassProperties& u : upper_) {
      m -= u.mass_kg;
      moment -= u.mass_kg * u.cg_body_m;
      j -= u.inertia_cg_body_kg_m2 + vehicle::parallel_axis_term(u.mass_kg, u.cg_body_m);
    }
    vehicle::MassProperties p;
    p.mass_kg = m;
    p.cg_body_m = m > 0.0 ? Vec3(moment / m) : Vec3::Zero();
    p.inertia_cg_body_kg_m2 = j - vehicle::parallel_axis_term(m, p.cg_body_m);
    return p;
  }

  daveml::Model model_;
  std::span<const vehicle::MassProperties> upper_;
  Constants constants_;
  std::optional<std::uint32_t> consumed_slot_;
  double consumed_scale_ = 1.0;
  std::array<Output, 10> outputs_{};
  Vec3 reference_ = Vec3::Zero();
  bool stack_ = false;
};

std::vector<double> consumed_grid(double capacity_kg, double step_kg) {
  std::vector<double> grid;
  const auto n = static_cast<std::size_t>(std::ceil(capacity_kg / step_kg - 1e-9));
  for (std::size_t k = 0; k < n; ++k) grid.push_back(static_cast<double>(k) * step_kg);
  grid.push_back(capacity_kg);
  return grid;
}

/// The propellant consumed at which a stage model is sampled: `consumed: [...]` (from 0 to the
/// capacity, increasing) or every `step` (default: the capacity).
std::vector<double> sample_grid(const ConfigNode& node, double capacity_kg) {
  if (const ConfigNode* list = node.find("consumed")) {
    std::vector<double> grid = list->quantity_vector(Dim::mass);
    bool increasing = grid.size() >= 2;
    for (std::size_t k = 1; k < grid.size(); ++k) increasing = increasing && grid[k] > grid[k - 1];
    if (!increasing || grid.front() != 0.0 ||
        std::abs(grid.back() - capacity_kg) > k_mass_balance_rel * capacity_kg) {
      fail_at(*list, "expected increasing masses from 0 to the propellant capacity");
    }
    grid.back() = capacity_kg;
    return grid;
  }
  const double step_kg = read_non_negative_or(node, "step", Dim::mass, capacity_kg, false);
  return consumed_grid(capacity_kg, step_kg);
}

vehicle::StageMassTable tabulate(const std::vector<double>& grid,
                                 const std::vector<vehicle::MassProperties>& samples,
                                 interp::Method method, const std::string& stage) {
  constexpr std::array<std::string_view, 9> k_names{"cg_x", "cg_y", "cg_z", "ixx", "iyy",
                                                    "izz",  "ixy",  "ixz",  "iyz"};
  constexpr std::array<std::pair<int, int>, 6> k_inertia{
      {{0, 0}, {1, 1}, {2, 2}, {0, 1}, {0, 2}, {1, 2}}};
  const auto column = [&](std::size_t k) {
    std::vector<double> values;
    for (const vehicle::MassProperties& p : samples) {
      const auto [i, j] = k < 3 ? std::pair<int, int>{0, 0} : k_inertia[k - 3];
      values.push_back(k < 3 ? p.cg_body_m[static_cast<Eigen::Index>(k)]
                             : p.inertia_cg_body_kg_m2(i, j));
    }
    return interp::Table1D(stage + ".mass_table." + std::string(k_names[k]),
                           {interp::Axis{"consumed", "kg", grid, interp::Extrapolation::clamp}},
                           std::move(values), method, k < 3 ? "m" : "kg m^2");
  };
  return vehicle::StageMassTable{column(0), column(1), column(2), column(3), column(4),
                                 column(5), column(6), column(7), column(8)};
}

}  // namespace

void read_dave_ml_mass(const ConfigNode& node, std::span<const vehicle::MassProperties> upper_full,
                       vehicle::StageConfig& stage) {
  const MassModel model(node, upper_full);
  const double capacity_kg = read_non_negative_or(node, "propellant", Dim::mass, 0.0);
  if ((capacity_kg > 0.0) != model.has_consumed()) {
    fail_at(node, "a stage with propellant maps one input to 'consumed', and only such a stage");
  }
  const auto valid = [&](const vehicle::MassProperties& p) {
    located(node, [&] {
      vehicle::require_valid(p, stage.name);
      return 0;
    });
    return p;
  };
  if (capacity_kg == 0.0) {
    stage.dry = valid(model.at(0.0));
    return;
  }
  const std::vector<double> grid = sample_grid(node, capacity_kg);
  std::vector<vehicle::MassProperties> samples;
  for (const double c : grid) samples.push_back(valid(model.at(c)));
  const double full_kg = samples.front().mass_kg;
  for (std::size_t k = 0; k < grid.size(); ++k) {
    if (std::abs(samples[k].mass_kg - (full_kg - grid[k])) > k_mass_balance_rel * full_kg) {
      fail_at(node, fmt::format("the model's mass with {} kg consumed is {} kg, not the {} kg "
                                "of its full mass less the propellant burned",
                                grid[k], samples[k].mass_kg, full_kg - grid[k]));
    }
  }
  stage.dry = vehicle::MassProperties{full_kg - capacity_kg};
  stage.propellant = vehicle::MassProperties{capacity_kg};
  const interp::Method method = read_method(node, "method", interp::Method::linear);
  stage.mass_table = located(node, [&] { return tabulate(grid, samples, method, stage.name); });
}

vehicle::MassProperties read_dave_ml_part(const ConfigNode& node) {
  const MassModel model(node, {});
  if (model.has_consumed()) {
    fail_at(node, "a rigid part's mass properties are constants: no input may be 'consumed'");
  }
  const vehicle::MassProperties p = model.at(0.0);
  located(node, [&] {
    vehicle::require_valid(p, node.where().key);
    return 0;
  });
  return p;
}

vehicle::MassProperties full_stage(const vehicle::StageConfig& stage) {
  const double mass_kg = stage.dry.mass_kg + stage.propellant.mass_kg;
  if (stage.mass_table) return vehicle::stage_table_at(*stage.mass_table, 0.0, mass_kg);
  const std::array<vehicle::MassProperties, 2> parts{stage.dry, stage.propellant};
  return vehicle::combine(parts);
}

// ---- Propulsion -----------------------------------------------------------------------------

void read_dave_ml_thrust(const ConfigNode& node, vehicle::LiquidMotorConfig& motor) {
  const daveml::Model model = load_model(node);
  const Constants constants =
      read_inputs(model, node, [](const daveml::Variable&, const ConfigNode&) { return false; });
  const ConfigNode& outputs = node.at("outputs", "the outputs map");
  const std::vector<double> slots = model.evaluate(constants);
  const double thrust_N = read_output(model, outputs, "thrust", "N", true).value(slots);
  const double flow_kg_s = read_output(model, outputs, "mass_flow", "kg/s", true).value(slots);
  if (!(std::isfinite(thrust_N) && thrust_N > 0.0 && std::isfinite(flow_kg_s) && flow_kg_s > 0.0)) {
    fail_at(outputs, fmt::format("the model gives a thrust of {} N and a flow of {} kg/s with "
                                 "these inputs; both must be > 0",
                                 thrust_N, flow_kg_s));
  }
  motor.vacuum_thrust_N = thrust_N;
  motor.vacuum_isp_s = thrust_N / (flow_kg_s * motor.isp_gravity_m_s2);
}

}  // namespace simspace::io
