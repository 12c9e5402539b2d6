#include "simspace/design/requirements.hpp"

#include <fmt/core.h>

#include <set>

#include "simspace/core/constants.hpp"
#include "simspace/io/config_loader.hpp"
#include "simspace/io/input_ranges.hpp"
#include "simspace/io/loader_support.hpp"
#include "simspace/io/quantity.hpp"

namespace simspace::design {
namespace {

using io::ConfigNode;
using io::Dim;
using io::fail_at;
using io::read_in;
using io::read_in_or;
namespace r = io::ranges;

constexpr double k_deg = constants::k_deg;

/// The default thrust shape of a solid: a short ignition rise, a slow regressive burn and a
/// tail-off over the last tenth (a star grain's shape).
const std::vector<double> k_solid_shape{1.0, 1.02, 1.0, 0.97, 0.94, 0.91, 0.88, 0.84, 0.78, 0.5, 0.0};

StageRequirement read_stage(const ConfigNode& n, std::size_t i) {
  StageRequirement s;
  s.where = n.where();
  s.name = n.get_or("name", fmt::format("stage{}", i + 1));
  s.solid = n.one_of("propulsion", {"solid", "liquid"}) == "solid";
  s.isp_vacuum_s = read_in(n, "isp_vacuum", r::positive("a vacuum Isp", Dim::time, 1000.0));
  s.isp_sea_level_s = read_in_or(n, "isp_sea_level",
                                 r::positive("a sea-level Isp", Dim::time, s.isp_vacuum_s),
                                 s.isp_vacuum_s);
  s.thrust_to_weight =
      read_in(n, "thrust_to_weight", r::positive("a thrust-to-weight ratio", Dim::dimensionless, 100.0));
  s.structural_ratio = read_in(n, "structural_ratio",
                               io::Range{"a structural ratio", Dim::dimensionless, 0.0, 1.0, true, true});
  s.diameter_m = read_in(n, "diameter", r::positive("a diameter", Dim::length, 50.0));
  s.propellant_density_kg_m3 =
      read_in_or(n, "propellant_density", r::positive("a density", Dim::density, 3000.0),
                 s.solid ? 1750.0 : 1000.0);
  s.drag_coefficient =
      read_in_or(n, "drag_coefficient", r::non_negative("a drag coefficient", Dim::dimensionless, 10.0), 0.3);
  if (const ConfigNode* shape = n.find("thrust_shape")) {
    if (!s.solid) fail_at(*shape, "a liquid engine has no thrust shape (its thrust is constant)");
    s.thrust_shape = shape->as_vector_double();
    if (s.thrust_shape.size() < 2) fail_at(*shape, "expected at least two relative thrusts");
    for (double v : s.thrust_shape) {
      if (!(v >= 0.0)) fail_at(*shape, "expected relative thrusts >= 0");
    }
  } else if (s.solid) {
    s.thrust_shape = k_solid_shape;
  }
  return s;
}

ItemRequirement read_item(const ConfigNode& n, const std::vector<StageRequirement>& stages) {
  ItemRequirement it;
  if (const ConfigNode* with = n.find("jettisoned_with")) {
    for (std::size_t j = 0; j < stages.size(); ++j) {
      if (stages[j].name == with->as_string()) it.jettisoned_with = static_cast<int>(j);
    }
    if (it.jettisoned_with < 0) fail_at(*with, "no stage is named '" + with->as_string() + "'");
  }
  it.name = n.at("name", "the item's name").as_string();
  it.mass_kg = read_in(n, "mass", r::positive("a mass", Dim::mass));
  it.length_m = read_in_or(n, "length", r::positive("a length", Dim::length, 100.0), 1.0);
  return it;
}

/// A bound or scale as written, checked to be a quantity.
std::string quantity_text(const ConfigNode& n, std::string_view key, io::Quantity& q) {
  const ConfigNode& v = n.at(key, "a quantity");
  q = io::parse_quantity(v.as_string(), v.where());
  return v.as_string();
}

TrajectoryVariable read_variable(const ConfigNode& n) {
  TrajectoryVariable v;
  v.where = n.where();
  v.name = n.at("name", "the variable's name").as_string();
  v.key = n.at("key", "a key of the mission template").as_string();
  io::Quantity lo, hi, sc;
  v.lower = quantity_text(n, "lower", lo);
  v.upper = quantity_text(n, "upper", hi);
  if (!(lo.dim == hi.dim)) fail_at(n.at("upper"), "the bounds have different dimensions");
  if (!(lo.value_si < hi.value_si)) {
    fail_at(n.at("upper"), fmt::format("the bounds are reversed or equal: lower {}, upper {}",
                                       v.lower, v.upper));
  }
  if (n.has("scale")) {
    v.scale = quantity_text(n, "scale", sc);
    if (!(sc.value_si > 0.0)) fail_at(n.at("scale"), "expected a scale > 0");
  }
  return v;
}

void read_target(const ConfigNode& n, TargetOrbit& t) {
  if (n.has("speed")) {
    for (const char* k : {"perigee_altitude", "apogee_altitude", "inclination"}) {
      if (n.has(k)) fail_at(n.at(k), "give a speed or an orbit, not both");
    }
    t.speed_m_s = read_in(n, "speed", r::positive("a speed", Dim::speed, 1e5));
    t.speed_tolerance_m_s = read_in_or(n, "tolerance", r::positive("a tolerance", Dim::speed),
                                       t.speed_tolerance_m_s);
    return;
  }
  const io::Range alt = r::positive("an orbit altitude", Dim::length, 1e9);
  t.perigee_altitude_m = read_in(n, "perigee_altitude", alt);
  t.apogee_altitude_m = read_in(n, "apogee_altitude", alt);
  if (t.apogee_altitude_m < t.perigee_altitude_m) {
    fail_at(n.at("apogee_altitude"), "the apogee is below the perigee");
  }
  t.inclination_rad = read_in(n, "inclination", r::closed("an inclination", Dim::angle, 0.0, 180.0 * k_deg));
  t.tolerance_m = read_in_or(n, "tolerance", r::positive("a tolerance", Dim::length), t.tolerance_m);
  t.inclination_tolerance_rad = read_in_or(n, "inclination_tolerance",
                                           r::positive("a tolerance", Dim::angle),
                                           t.inclination_tolerance_rad);
}

void read_limits(const ConfigNode& n, FlightLimits& l) {
  auto opt = [&](std::string_view key, const io::Range& range, std::optional<double>& out) {
    if (n.has(key)) out = read_in(n, key, range);
  };
  opt("max_dynamic_pressure", r::positive("a pressure", Dim::pressure), l.max_dynamic_pressure_pa);
  opt("max_axial_load_factor", r::positive("a load factor in g0", Dim::dimensionless),
      l.max_axial_load_factor);
  opt("max_q_alpha", r::positive("a q-alpha", Dim::pressure * Dim::angle), l.max_q_alpha_pa_rad);
  opt("propellant_reserve", r::non_negative("a mass", Dim::mass), l.min_propellant_reserve_kg);
}

void read_hste(const ConfigNode& n, HsteRequirement& h) {
  h.vertical_rise_s = read_in_or(n, "vertical_rise", r::non_negative("a time", Dim::time), h.vertical_rise_s);
  h.pitch_over_s = read_in_or(n, "pitch_over", r::non_negative("a time", Dim::time), h.pitch_over_s);
  h.kick_rad = read_in_or(n, "kick", r::closed("a kick angle", Dim::angle, 0.0, 44.0 * k_deg), h.kick_rad);
  h.first_ideal_velocity_m_s = read_in_or(n, "ideal_velocity", r::positive("a speed", Dim::speed),
                                          h.first_ideal_velocity_m_s);
  if (n.has("injection_altitude")) {
    h.injection_altitude_m = read_in(n, "injection_altitude", r::positive("an altitude", Dim::length, 1e8));
  }
}

/// A YAML flow text of `n` (scalars as written, quoted when they would not read back).
std::string flow_text(const ConfigNode& n) {
  if (n.is_scalar()) {
    const std::string& t = n.as_string();
    if (t.find_first_of(":{}[],#&*!|>'\"%@`") == std::string::npos && !t.empty()) return t;
    std::string q = "\"";
    for (char c : t) q += (c == '"' || c == '\\') ? std::string{'\\', c} : std::string{c};
    return q + "\"";
  }
  std::string out = n.is_map() ? "{" : "[";
  const auto children = n.is_map() ? n.entries() : n.items();
  for (std::size_t i = 0; i < children.size(); ++i) {
    if (i > 0) out += ", ";
    if (n.is_map()) out += children[i].name() + ": ";
    out += flow_text(children[i]);
  }
  return out + (n.is_map() ? "}" : "]");
}

Level3Pass read_pass(const ConfigNode& n) {
  Level3Pass p;
  p.dof = n.at("dof", "3 or 6").as_int();
  if (p.dof != 3 && p.dof != 6) fail_at(n.at("dof"), "expected 3 or 6");
  p.max_runs = n.get_or<int>("max_runs", p.max_runs);
  if (p.max_runs < 1) fail_at(n.at("max_runs"), "expected a run budget >= 1");
  auto entries = [&](std::string_view key, std::vector<std::pair<std::string, std::string>>& out) {
    if (const ConfigNode* map = n.find(key)) {
      for (const ConfigNode& e : map->entries()) {
        out.emplace_back(e.name(), flow_text(e));
        e.mark_used();
      }
    }
  };
  entries("set", p.set);
  entries("solver", p.solver);
  return p;
}

void read_objective(const ConfigNode& root, DesignRequirements& d) {
  const std::string objective = root.one_of("objective", {"min_liftoff_mass", "max_payload"});
  d.objective = objective == "min_liftoff_mass" ? DesignObjective::min_liftoff_mass
                                                : DesignObjective::max_payload;
  d.payload_kg = read_in(root, "payload", r::positive("a payload mass", Dim::mass));
  if (d.objective == DesignObjective::max_payload) {
    d.liftoff_mass_kg = read_in(root, "liftoff_mass", r::positive("a lift-off mass", Dim::mass));
    if (d.liftoff_mass_kg <= d.payload_kg) fail_at(root.at("liftoff_mass"), "not above the payload");
  } else if (root.has("liftoff_mass")) {
    fail_at(root.at("liftoff_mass"), "a lift-off mass is given only with 'objective: max_payload'");
  }
  d.payload_lower_kg = 0.25 * d.payload_kg;
  d.payload_upper_kg = 4.0 * d.payload_kg;
}

void read_stages(const ConfigNode& root, DesignRequirements& d) {
  const ConfigNode& stages = root.at("stages", "a list of stages, bottom first");
  if (stages.size() < 2) fail_at(stages, "expected at least two stages");
  std::set<std::string> names;
  for (std::size_t i = 0; i < stages.size(); ++i) {
    d.stages.push_back(read_stage(stages.element(i), i));
    if (!names.insert(d.stages.back().name).second) {
      fail_at(stages.element(i), "two stages named '" + d.stages.back().name + "'");
    }
  }
  if (const ConfigNode* items = root.find("items")) {
    for (const ConfigNode& it : items->items()) {
      d.items.push_back(read_item(it, d.stages));
      if (!names.insert(d.items.back().name).second || d.items.back().name == "payload") {
        fail_at(it, "the name '" + d.items.back().name + "' is taken");
      }
    }
  }
}

}  // namespace

std::string motor_name(const StageRequirement& s) { return s.name + "_motor"; }

DesignRequirements read_requirements(const std::filesystem::path& file) {
  return read_requirements(io::load_config(file), file);
}

DesignRequirements read_requirements(const ConfigNode& root, const std::filesystem::path& file) {
  DesignRequirements d;
  d.file = file;
  d.name = root.get_or("name", file.stem().string());
  root.ignore("description");
  read_objective(root, d);
  read_target(root.at("target", "the target orbit"), d.target);
  d.target_where = root.at("target").where();
  d.stages_where = root.at("stages").where();
  read_stages(root, d);
  const ConfigNode& mission = root.at("mission", "the mission template (a mission file)");
  d.mission_template = std::filesystem::absolute(mission.as_path());
  std::set<std::string> names{"payload"};
  for (const ConfigNode& v : root.at("trajectory", "level 3's free trajectory values").items()) {
    d.trajectory.push_back(read_variable(v));
    if (!names.insert(d.trajectory.back().name).second) {
      fail_at(v.at("name"), "two free values named '" + d.trajectory.back().name + "'");
    }
  }
  if (const ConfigNode* limits = root.find("limits")) read_limits(*limits, d.limits);
  if (const ConfigNode* l1 = root.find("level1")) read_hste(*l1, d.hste);
  for (const ConfigNode& p : root.at("level3", "the passes of level 3 (dof, set)").items()) {
    d.level3.push_back(read_pass(p));
  }
  if (const ConfigNode* c = root.find("cycles")) {
    d.max_cycles = c->get_or<int>("max", d.max_cycles);
    if (d.max_cycles < 1) fail_at(c->at("max"), "expected at least one cycle");
    d.full_rounds = c->get_or<int>("full_rounds", d.full_rounds);
    d.joint = c->get_or<bool>("joint", d.joint);
    if (d.full_rounds < 1 || d.full_rounds > 10) fail_at(c->at("full_rounds"), "expected 1 to 10 rounds");
    d.mass_tolerance_kg = read_in_or(*c, "mass_tolerance", r::positive("a mass", Dim::mass),
                                     d.mass_tolerance_kg);
    d.payload_tolerance_kg = read_in_or(*c, "payload_tolerance", r::positive("a mass", Dim::mass),
                                        d.payload_tolerance_kg);
    d.profile_step = read_in_or(*c, "profile_step",
                                io::Range{"a fraction", Dim::dimensionless, 0.0, 0.9, true, false},
                                d.profile_step);
  }
  root.require_all_used();
  if (!std::filesystem::exists(d.mission_template)) {
    fail_at(mission, "no such file: " + d.mission_template.string());
  }
  return d;
}

}  // namespace simspace::design
