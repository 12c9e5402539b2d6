#include "simspace/io/mission_loader.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <set>
#include <string_view>
#include <utility>
#include <vector>

#include "simspace/core/constants.hpp"
#include "simspace/core/text.hpp"
#include "simspace/io/config_loader.hpp"
#include "simspace/io/environment_loader.hpp"
#include "simspace/io/flight_mass_check.hpp"
#include "simspace/io/guidance_loader.hpp"
#include "simspace/io/loader_support.hpp"
#include "simspace/io/range_safety_loader.hpp"
#include "simspace/io/vehicle_loader.hpp"
#include "simspace/ode/stepper.hpp"
#include "simspace/sim/flight_model.hpp"
#include "simspace/sim/sequence_check.hpp"

namespace simspace::io {
namespace {

using constants::k_deg;

/// A geodetic position {latitude, longitude, altitude}, the altitude inside `altitude`.
math::Geodetic read_geodetic(const ConfigNode& node, const Range& altitude) {
  if (!node.is_map()) {
    fail_at(node, "expected a position {latitude, longitude, altitude}");
  }
  math::Geodetic g;
  g.lat_rad = read_in(node, "latitude", ranges::k_latitude);
  g.lon_rad = read_in(node, "longitude", ranges::k_longitude);
  g.alt_m = read_in_or(node, "altitude", altitude, 0.0);
  return g;
}

sim::LaunchConfig read_launch(const ConfigNode& node) {
  sim::LaunchConfig launch;
  launch.site = read_geodetic(node.at("site", "the launch site {latitude, longitude, altitude}"),
                              ranges::k_site_altitude);
  launch.azimuth_rad = read_in_or(node, "azimuth", ranges::k_azimuth, 0.0);
  const ConfigNode* station = node.find("tracking_station");
  launch.tracking_station =
      station == nullptr ? launch.site : read_geodetic(*station, ranges::k_site_altitude);
  return launch;
}

sim::InitialStateConfig read_initial(const ConfigNode& node, const sim::LaunchConfig& launch) {
  sim::InitialStateConfig ic;
  const ConfigNode* position = node.find("position");
  ic.position = position == nullptr ? launch.site : read_geodetic(*position, ranges::k_altitude);
  ic.velocity_ned_m_s =
      read_vec3_in_or_zero(node, "velocity_ned", {"north", "east", "down"}, ranges::k_velocity);
  ic.velocity_body_m_s =
      read_vec3_in_or_zero(node, "velocity_body", {"x", "y", "z"}, ranges::k_velocity);
  // Default attitude: standing on the pad, nose up, belly (body z) toward downrange.
  ic.euler_ned_rad = Vec3(launch.azimuth_rad, 90.0 * k_deg, 0.0);
  if (const ConfigNode* attitude = node.find("attitude")) {
    ic.euler_ned_rad = read_vec3_in(*attitude, {"yaw", "pitch", "roll"}, ranges::k_attitude_angle);
  }
  if (const ConfigNode* rates = node.find("body_rates")) {
    ic.omega_body_rad_s = read_vec3_in(*rates, {"p", "q", "r"}, ranges::k_body_rate);
    if (const ConfigNode* rel = rates->find("relative_to")) {
      ic.omega_relative_to_earth = rel->as_one_of({"earth", "inertial"}) == "earth";
    }
  }
  return ic;
}

/// The node of `node` to report a fixed-step problem at: its `step` if it has one, else its
/// `method`, else the integrator map itself.
const ConfigNode& step_node(const ConfigNode& node) {
  if (node.has("step")) return node.at("step");
  if (node.has("method")) return node.at("method");
  return node;
}

/// Throws InputError at the integrator `node` when its fixed step is below min_step or would
/// take more than sim::k_max_steps_per_phase steps over `max_time_s`.
void check_fixed_step(const ConfigNode& node, const sim::IntegratorConfig& c, double max_time_s) {
  const double step_s = c.options.step_s;
  if (step_s < c.options.min_step_s) {
    fail_at(step_node(node),
            fmt::format("the fixed step of {} ({} s) is below its min_step ({} s); fixed-step "
                        "methods never shorten it, so a step this small is refused",
                        c.method, step_s, c.options.min_step_s));
  }
  const double steps = std::ceil(max_time_s / step_s);
  if (steps > static_cast<double>(sim::k_max_steps_per_phase)) {
    fail_at(step_node(node),
            fmt::format("a fixed step of {} s over simulation.max_time ({} s) takes {:.3g} "
                        "steps, more than the limit of {} steps per phase "
                        "(k_max_steps_per_phase); raise simulation.integrator.step or lower "
                        "simulation.max_time",
                        step_s, max_time_s, steps, sim::k_max_steps_per_phase));
  }
}

/// Integrator settings: `base` with the keys of `node` laid over it; the method is checked
/// against the integration bank and the options by building a stepper once, and a fixed step
/// against `max_time_s` (check_fixed_step).
sim::IntegratorConfig read_integrator(const ConfigNode& node, sim::IntegratorConfig base,
                                      double max_time_s) {
  if (!node.is_map()) {
    fail_at(node, "expected {method, step, abs_tol, rel_tol, min_step, max_step}");
  }
  if (const ConfigNode* method = node.find("method")) {
    const std::vector<std::string_view> names = ode::stepper_names();
    base.method = method->as_string();
    if (std::find(names.begin(), names.end(), base.method) == names.end()) {
      fail_at(*method, fmt::format("unknown integrator {}; expected one of: {}",
                                   quoted_value(base.method), fmt::join(names, ", ")));
    }
  }
  ode::StepperOptions& o = base.options;
  o.step_s = read_in_or(node, "step", ranges::k_step, o.step_s);
  o.abs_tol = read_in_or(node, "abs_tol", ranges::k_tolerance, o.abs_tol);
  o.rel_tol = read_in_or(node, "rel_tol", ranges::k_tolerance, o.rel_tol);
  o.min_step_s = read_in_or(node, "min_step", ranges::k_step, o.min_step_s);
  o.max_step_s = read_in_or(node, "max_step", ranges::k_max_step, o.max_step_s);
  const bool adaptive =
      located(node, [&] { return ode::make_stepper(base.method, base.options)->adaptive(); });
  if (!adaptive) check_fixed_step(node, base, max_time_s);
  return base;
}

/// Run-wide settings and the default integrator of every phase.
struct SimulationSection {
  sim::SimulationConfig config;
  sim::IntegratorConfig integrator;
};

/// Throws InputError when the output grid of `c` over max_time has more than
/// sim::k_max_output_rows rows; located at `simulation.output.interval`, else at `max_time`.
void check_output_rows(const ConfigNode& node, const sim::SimulationConfig& c) {
  if (c.output_interval_s == 0.0) return;  // events only
  const double rows = c.max_time_s / c.output_interval_s;
  if (!(rows > sim::k_max_output_rows)) return;
  const ConfigNode* output = node.find("output");
  const ConfigNode* at = output != nullptr && output->has("interval") ? &output->at("interval")
                         : node.has("max_time")                       ? &node.at("max_time")
                                                                      : &node;
  fail_at(*at, fmt::format("simulation.output.interval ({} s) over simulation.max_time ({} s) "
                           "gives {:.3g} output rows, more than the limit of {} rows "
                           "(k_max_output_rows); raise the interval, lower max_time, or write "
                           "interval: 0 for the events only",
                           c.output_interval_s, c.max_time_s, rows, sim::k_max_output_rows));
}

SimulationSection read_simulation(const ConfigNode& node) {
  SimulationSection s;
  if (const ConfigNode* dof = node.find("dof")) {
    s.config.dof = dof->as_one_of({"3", "6"}) == "3" ? sim::Dof::three : sim::Dof::six;
  }
  s.config.max_time_s = read_in_or(node, "max_time", ranges::k_max_time, s.config.max_time_s);
  if (const ConfigNode* integrator = node.find("integrator")) {
    s.integrator = read_integrator(*integrator, s.integrator, s.config.max_time_s);
  }
  if (const ConfigNode* output = node.find("output")) {
    s.config.output_interval_s =
        read_in_or(*output, "interval", ranges::k_output_interval, s.config.output_interval_s);
  }
  check_output_rows(node, s.config);
  s.config.event_time_tol_s =
      read_in_or(node, "event_tolerance", ranges::k_event_tolerance, s.config.event_time_tol_s);
  s.config.stop_at_ground_impact =
      node.get_or<bool>("stop_at_ground_impact", s.config.stop_at_ground_impact);
  s.config.inertia_rate_term = node.get_or<bool>("inertia_rate_term", s.config.inertia_rate_term);
  s.config.actuator_time_constant_s =
      read_in_or(node, "actuator_time_constant", ranges::k_actuator_time_constant,
                 s.config.actuator_time_constant_s);
  return s;
}

ode::Direction read_direction(const ConfigNode& node) {
  const std::string d = node.as_one_of({"rising", "falling", "either"});
  return d == "rising" ? ode::Direction::rising
                       : (d == "falling" ? ode::Direction::falling : ode::Direction::either);
}

/// A crossing written as a value, or as {value, direction}; the value inside `range`.
void read_crossing(const ConfigNode& node, const Range& range, sim::EndCondition& c) {
  if (node.is_map()) {
    c.value = read_in(node, "value", range);
    if (const ConfigNode* dir = node.find("direction")) {
      c.direction = read_direction(*dir);
    }
    return;
  }
  c.value = read_in(node, range);
}

struct EndKey {
  std::string_view key;
  sim::EndCondition::Kind kind;
  const Range* range;
};

constexpr std::array<EndKey, 15> k_crossings{{
    {"time", sim::EndCondition::Kind::mission_time, &ranges::k_end_time},
    {"time_in_phase", sim::EndCondition::Kind::phase_time, &ranges::k_end_time},
    {"altitude", sim::EndCondition::Kind::altitude, &ranges::k_altitude},
    {"inertial_speed", sim::EndCondition::Kind::inertial_speed, &ranges::k_end_speed},
    {"relative_speed", sim::EndCondition::Kind::relative_speed, &ranges::k_end_speed},
    {"mach", sim::EndCondition::Kind::mach, &ranges::k_mach},
    {"dynamic_pressure", sim::EndCondition::Kind::dynamic_pressure, &ranges::k_dynamic_pressure},
    {"flight_path_angle", sim::EndCondition::Kind::flight_path_angle, &ranges::k_flight_path_angle},
    {"apogee_altitude", sim::EndCondition::Kind::apogee_altitude, &ranges::k_orbit_altitude},
    {"perigee_altitude", sim::EndCondition::Kind::perigee_altitude, &ranges::k_orbit_altitude},
    {"semi_major_axis", sim::EndCondition::Kind::semi_major_axis, &ranges::k_semi_major_axis},
    {"specific_energy", sim::EndCondition::Kind::specific_energy, &ranges::k_specific_energy},
    {"eccentricity", sim::EndCondition::Kind::eccentricity, &ranges::k_eccentricity},
    {"inclination", sim::EndCondition::Kind::inclination, &ranges::k_inclination},
    {"heat_flux", sim::EndCondition::Kind::heat_flux, &ranges::k_heat_flux},
}};

std::vector<sim::EndCondition> read_end(const ConfigNode& node, const vehicle::Vehicle& veh) {
  if (!node.is_map()) {
    fail_at(node, "expected a map of end conditions, e.g. {time: 30 s}");
  }
  std::vector<sim::EndCondition> out;
  for (const ConfigNode& entry : node.entries()) {
    sim::EndCondition c;
    c.label = "end." + entry.name();
    const auto* crossing = std::find_if(k_crossings.begin(), k_crossings.end(),
                                        [&](const EndKey& k) { return k.key == entry.name(); });
    if (crossing != k_crossings.end()) {
      c.kind = crossing->kind;
      read_crossing(entry, *crossing->range, c);
    } else if (entry.name() == "burnout") {
      c.kind = sim::EndCondition::Kind::burnout;
      c.motor = entry.as_string();
      located(entry, [&] { return veh.motor_index(c.motor); });
      c.label = "end.burnout(" + c.motor + ")";
    } else if (entry.name() == "apogee") {
      if (!entry.as_bool()) {
        fail_at(entry, "apogee: false ends nothing; remove the key or write apogee: true");
      }
      c.kind = sim::EndCondition::Kind::apogee;
    } else if (entry.name() == "guidance") {
      if (entry.as_one_of({"cutoff"}) != "cutoff") fail_at(entry, "expected guidance: cutoff");
      c.kind = sim::EndCondition::Kind::guidance_cutoff;
      c.label = "end.guidance_cutoff";
    } else if (entry.name() == "variable") {
      c.kind = sim::EndCondition::Kind::variable;
      c.variable = entry.at("name", "a scalar flight variable name").as_string();
      c.value = entry.at("value", "the value to cross, in the variable's SI unit").as_double();
      if (const ConfigNode* dir = entry.find("direction")) {
        c.direction = read_direction(*dir);
      }
      c.label = "end.variable(" + c.variable + ")";
    } else {
      throw InputError(entry.where(),
                       "unknown end condition '" + entry.name() +
                           "'; expected one of: time, time_in_phase, altitude, inertial_speed, "
                           "relative_speed, mach, dynamic_pressure, flight_path_angle, apogee_altitude, "
                           "perigee_altitude, semi_major_axis, specific_energy, eccentricity, "
                           "inclination, heat_flux, burnout, apogee, guidance, variable");
    }
    out.push_back(std::move(c));
  }
  return out;
}

/// The `events:` of a phase: each {when: {<one end condition>}, jettison, cut_off, ignite}.
std::vector<sim::PhaseEvent> read_phase_events(const ConfigNode& list, const vehicle::Vehicle& veh);

/// Checks every name of the list `key` with `known` (which throws InputError keyed only by the
/// name) and reports a failure at that entry.
template <typename Check>
std::vector<std::string> read_checked_names(const ConfigNode& phase, std::string_view key,
                                            Check&& known) {
  std::vector<std::string> names = read_names(phase, key);
  const ConfigNode& list = *phase.find(key);
  for (std::size_t i = 0; i < names.size(); ++i) {
    const ConfigNode& entry = list.is_sequence() ? list.element(i) : list;
    located(entry, [&] {
      known(names[i]);
      return 0;
    });
  }
  return names;
}

struct PhaseContext {
  const VehicleModels& models;
  const sim::LaunchConfig& launch;
  const SimulationSection& simulation;
  /// `phase_defaults:`, the entries every phase takes unless it writes its own (null if absent).
  const ConfigNode* defaults = nullptr;
};

/// A phase's entry `key`, or else the one of `phase_defaults:`; null when neither has it.
const ConfigNode* phase_entry(const ConfigNode& node, const PhaseContext& ctx,
                              std::string_view key) {
  if (const ConfigNode* own = node.find(key)) return own;
  return ctx.defaults != nullptr ? ctx.defaults->find(key) : nullptr;
}

/// A phase's integrator: `simulation.integrator`, with `phase_defaults.integrator` and then
/// the phase's own laid over it key by key.
sim::IntegratorConfig read_phase_integrator(const ConfigNode& node, const PhaseContext& ctx) {
  sim::IntegratorConfig integrator = ctx.simulation.integrator;
  const double max_time_s = ctx.simulation.config.max_time_s;
  if (ctx.defaults != nullptr) {
    if (const ConfigNode* defaults = ctx.defaults->find("integrator")) {
      integrator = read_integrator(*defaults, integrator, max_time_s);
    }
  }
  if (const ConfigNode* own = node.find("integrator")) {
    integrator = read_integrator(*own, integrator, max_time_s);
  }
  return integrator;
}

sim::PhaseConfig read_phase(const ConfigNode& node, const PhaseContext& ctx, bool last) {
  const vehicle::Vehicle& veh = *ctx.models.vehicle;
  sim::PhaseConfig phase;
  phase.name = node.at("name", "the phase name").as_string();
  const auto motor = [&](const std::string& name) { (void)veh.motor_index(name); };
  if (node.has("ignite")) {
    phase.ignite = read_checked_names(node, "ignite", motor);
  }
  if (node.has("cut_off")) {
    phase.cut_off = read_checked_names(node, "cut_off", motor);
  }
  if (node.has("jettison")) {
    phase.jettison = read_checked_names(
        node, "jettison", [&](const std::string& name) { (void)veh.part(name); });
  }
  if (const ConfigNode* aero = phase_entry(node, ctx, "aerodynamics")) {
    const std::string name = aero->as_string();
    if (name != "none") {
      phase.aero = ctx.models.find_aero(name);
      if (!phase.aero) {
        fail_at(*aero, "unknown aerodynamic model '" + name + "'; vehicle.aerodynamics has: " +
                           ctx.models.aero_names() + " (or write none)");
      }
    }
  }
  if (const ConfigNode* guidance = phase_entry(node, ctx, "guidance")) {
    phase.steering = read_steering(*guidance, ctx.launch.azimuth_rad);
    phase.explicit_guidance = read_explicit_guidance(*guidance);
  }
  const bool three_dof = ctx.simulation.config.dof == sim::Dof::three;
  if (three_dof && !phase.steering) {
    const ConfigNode* guidance = phase_entry(node, ctx, "guidance");
    fail_at(guidance != nullptr ? *guidance : node,
            "a 3-DOF phase needs a steering law (guidance:): the attitude is its command");
  }
  if (const ConfigNode* control = phase_entry(node, ctx, "control")) {
    // Read and checked in 3-DOF too, so that one file flies in both modes (--dof 3); a 3-DOF
    // run does not use it: the attitude is the guidance command.
    phase.control = read_control(*control);
  }
  phase.integrator = read_phase_integrator(node, ctx);
  const ConfigNode* jet = phase_entry(node, ctx, "jet_damping");
  phase.jet_damping = jet != nullptr ? jet->as_bool() : true;
  if (const ConfigNode* end = node.find("end")) {
    phase.end = read_end(*end, veh);
  }
  if (const ConfigNode* events = node.find("events")) {
    phase.events = read_phase_events(*events, veh);
  }
  if (phase.end.empty() && !last) {
    const ConfigNode* end = node.find("end");
    fail_at(end != nullptr ? *end : node,
            "every phase but the last needs an end condition (end: {time_in_phase: 10 s} ...)");
  }
  return phase;
}

std::vector<sim::PhaseEvent> read_phase_events(const ConfigNode& list, const vehicle::Vehicle& veh) {
  if (!list.is_sequence()) {
    fail_at(list, "expected a list of events, e.g. [{when: {heat_flux: {value: 1135 W/m^2, "
                  "direction: falling}}, jettison: [fairing]}]");
  }
  std::vector<sim::PhaseEvent> out;
  for (std::size_t k = 0; k < list.size(); ++k) {
    const ConfigNode& e = list.element(k);
    const ConfigNode& when = e.at("when", "the condition {<end condition>: value}");
    std::vector<sim::EndCondition> c = read_end(when, veh);
    if (c.size() != 1) fail_at(when, "an event has exactly one condition");
    using K = sim::EndCondition::Kind;
    if (c[0].kind == K::burnout || c[0].kind == K::guidance_cutoff) {
      fail_at(when, "a burnout or a guidance cut-off cannot trigger an in-phase event: end the "
                    "phase on it, and give the next phase the actions");
    }
    sim::PhaseEvent ev;
    ev.when = std::move(c[0]);
    ev.when.label = "event." + ev.when.label.substr(std::string_view("end.").size());
    const auto motor = [&](const std::string& name) { (void)veh.motor_index(name); };
    if (e.has("jettison")) {
      ev.jettison = read_checked_names(e, "jettison",
                                       [&](const std::string& name) { (void)veh.part(name); });
    }
    if (e.has("cut_off")) ev.cut_off = read_checked_names(e, "cut_off", motor);
    if (e.has("ignite")) ev.ignite = read_checked_names(e, "ignite", motor);
    if (ev.jettison.empty() && ev.cut_off.empty() && ev.ignite.empty()) {
      fail_at(e, "an event does something: give jettison, cut_off or ignite");
    }
    out.push_back(std::move(ev));
  }
  return out;
}

/// Checks what only the assembled mission knows: variable names of `end.variable`.
void check_end_variables(const std::shared_ptr<sim::MissionConfig>& mission,
                         const ConfigNode& phases) {
  const sim::FlightModel model(mission);
  for (std::size_t p = 0; p < mission->phases.size(); ++p) {
    for (const sim::EndCondition& c : mission->phases[p].end) {
      if (c.kind != sim::EndCondition::Kind::variable) {
        continue;
      }
      const ConfigNode& name = phases.element(p).at("end").at("variable").at("name");
      const sim::VarId id = located(name, [&] { return model.registry().find(c.variable); });
      if (model.registry().size(id) != 1) {
        fail_at(name, "'" + c.variable + "' is not a scalar flight variable");
      }
    }
  }
}

/// Where a sequence fault's entry is written: the phase's (or phase_defaults') key, the list
/// element or the end condition.
const ConfigNode& fault_node(const ConfigNode& phase, const PhaseContext& ctx,
                             const sim::SequenceFault& f) {
  const std::size_t dot = f.key.find('.');
  const ConfigNode* entry = phase_entry(phase, ctx, f.key.substr(0, dot));
  if (entry == nullptr) return phase;
  if (dot != std::string::npos) {
    // "end.<kind>", "guidance.explicit.through": as deep as the path is written.
    std::string_view rest = std::string_view(f.key).substr(dot + 1);
    while (!rest.empty() && entry->is_map()) {
      const std::size_t next = rest.find('.');
      const ConfigNode* child = entry->find(rest.substr(0, next));
      if (child == nullptr) break;
      entry = child;
      rest = next == std::string_view::npos ? std::string_view() : rest.substr(next + 1);
    }
    return *entry;
  }
  return entry->is_sequence() && f.item < entry->size() ? entry->element(f.item) : *entry;
}

/// Walks the phase sequence (sim::check_sequence) and throws one InputError naming every
/// fault, each on its own line with its file, line and key, the first as the error's location.
void check_phase_sequence(const sim::MissionConfig& mission, const ConfigNode& phases,
                          const PhaseContext& ctx) {
  const std::vector<sim::SequenceFault> faults = sim::check_sequence(mission);
  if (faults.empty()) return;
  std::string message = faults.front().message;
  for (std::size_t k = 1; k < faults.size(); ++k) {
    const sim::SequenceFault& f = faults[k];
    message += fmt::format("\n{}: {}", to_string(fault_node(phases.element(f.phase), ctx, f).where()),
                           f.message);
  }
  const sim::SequenceFault& first = faults.front();
  throw InputError(fault_node(phases.element(first.phase), ctx, first).where(), message);
}

/// Where the keys that configure the flight's models were written
/// (sim::MissionConfig::input_locations). After require_all_used: reading them here hides
/// nothing.
void record_input_locations(const ConfigNode& root, sim::MissionConfig& m) {
  auto& at = m.input_locations;
  const auto record = [&](const ConfigNode* node, const std::string& key) {
    if (node != nullptr) at[key] = node->where();
  };
  if (const ConfigNode* env = root.find("environment")) {
    for (const char* key : {"earth", "rotation_rate", "gravity", "atmosphere", "wind"}) {
      record(env->find(key), std::string("environment.") + key);
    }
  }
  const ConfigNode& vehicle = root.at("vehicle");
  const ConfigNode& stages = vehicle.at("stages");
  for (std::size_t s = 0; s < stages.size(); ++s) {
    const ConfigNode* motors = stages.element(s).find("motors");
    for (std::size_t j = 0; motors != nullptr && j < motors->size(); ++j) {
      record(&motors->element(j), fmt::format("vehicle.stages[{}].motors[{}]", s, j));
    }
  }
  if (const ConfigNode* aero = vehicle.find("aerodynamics")) {
    for (const ConfigNode& a : aero->items()) {
      if (a.has("name")) record(&a, "vehicle.aerodynamics." + a.at("name").as_string());
    }
  }
  const ConfigNode* defaults = root.find("phase_defaults");
  const ConfigNode& phases = root.at("phases");
  for (std::size_t p = 0; p < phases.size(); ++p) {
    const ConfigNode& phase = phases.element(p);
    for (const char* key : {"aerodynamics", "guidance", "control", "jet_damping"}) {
      const ConfigNode* own = phase.find(key);
      record(own != nullptr ? own : (defaults != nullptr ? defaults->find(key) : nullptr),
             fmt::format("phases[{}].{}", p, key));
    }
  }
}

}  // namespace

std::shared_ptr<sim::MissionConfig> load_mission(const std::filesystem::path& file,
                                                 std::span<const std::string> set_overrides) {
  const ConfigNode root = load_config(file, set_overrides);
  return build_mission(root);
}

std::shared_ptr<sim::MissionConfig> build_mission(const ConfigNode& root, SharedModels* shared) {
  return build_mission_parts(root, shared).mission;
}

namespace {

const ConfigNode& section_or_absent(const ConfigNode& root, std::string_view key,
                                    const ConfigNode& absent) {
  const ConfigNode* node = root.find(key);
  return node != nullptr ? *node : absent;
}

}  // namespace

MissionBuild build_mission_parts(const ConfigNode& root, SharedModels* shared) {
  MissionBuild build;
  auto m = std::make_shared<sim::MissionConfig>();
  m->name = root.get_or("name", "");
  root.ignore("description");
  const ConfigNode absent = ConfigNode::make_null(root.where());
  m->launch = read_launch(root.at("launch", "the launch site and azimuth"));
  m->environment =
      read_environment(section_or_absent(root, "environment", absent), m->launch.site, shared);
  build.models = read_vehicle(root.at("vehicle", "the vehicle {stages, ...}"));
  m->vehicle = build.models.vehicle;
  m->initial = read_initial(section_or_absent(root, "initial", absent), m->launch);
  const SimulationSection simulation =
      read_simulation(section_or_absent(root, "simulation", absent));
  m->simulation = simulation.config;
  build.default_integrator = simulation.integrator;

  const ConfigNode& phases = root.at("phases", "the list of phases");
  if (!phases.is_sequence() || phases.size() == 0) {
    fail_at(phases, "expected a list of at least one phase");
  }
  const PhaseContext ctx{build.models, m->launch, simulation, root.find("phase_defaults")};
  std::set<std::string> names;
  for (std::size_t p = 0; p < phases.size(); ++p) {
    const ConfigNode& node = phases.element(p);
    m->phases.push_back(read_phase(node, ctx, p + 1 == phases.size()));
    if (!names.insert(m->phases.back().name).second) {
      fail_at(node.at("name"), "two phases are called '" + m->phases.back().name + "'");
    }
  }
  check_end_variables(m, phases);
  check_flight_mass(*m, root);
  build.range_safety = read_range_safety(root);
  root.require_all_used();
  check_phase_sequence(*m, phases, ctx);
  record_input_locations(root, *m);
  build.mission = std::move(m);
  return build;
}

sim::PhaseConfig rebuild_phase(const ConfigNode& root, const MissionBuild& build,
                               std::size_t index) {
  const SimulationSection simulation{build.mission->simulation, build.default_integrator};
  const ConfigNode& phases = root.at("phases");
  const PhaseContext ctx{build.models, build.mission->launch, simulation,
                         root.find("phase_defaults")};
  return read_phase(phases.element(index), ctx, index + 1 == phases.size());
}

}  // namespace simspace::io
