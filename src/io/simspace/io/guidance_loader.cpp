#include "simspace/io/guidance_loader.hpp"

#include <limits>
#include <string>
#include <vector>

#include "simspace/guidance/orbital_steering.hpp"
#include "simspace/io/loader_support.hpp"
#include "simspace/io/table_loader.hpp"

namespace simspace::io {
namespace {

using namespace guidance;

constexpr double k_inf = std::numeric_limits<double>::infinity();

TimeOrigin read_time_origin(const ConfigNode& p) {
  const ConfigNode* node = p.find("time");
  if (node == nullptr) {
    return TimeOrigin::phase;
  }
  return node->as_one_of({"phase", "mission"}) == "phase" ? TimeOrigin::phase : TimeOrigin::mission;
}

EulerReference read_reference(const ConfigNode& p) {
  const ConfigNode* node = p.find("reference");
  if (node == nullptr) {
    return EulerReference::launch_inertial;
  }
  return node->as_one_of({"launch_inertial", "local_ned"}) == "launch_inertial"
             ? EulerReference::launch_inertial
             : EulerReference::local_ned;
}

TableEnds read_ends(const ConfigNode& p) {
  const ConfigNode* node = p.find("ends");
  if (node == nullptr) {
    return TableEnds::error;
  }
  return node->as_one_of({"hold", "error"}) == "hold" ? TableEnds::hold : TableEnds::error;
}

/// Three lists of angles (or rates) keyed like `keys`, each of `size` entries (missing: zeros)
/// inside `range`, zipped into vectors in order of application (yaw, pitch, roll for the 3-2-1
/// sequence).
std::vector<Vec3> read_triples(const ConfigNode& p, const std::array<std::string_view, 3>& keys,
                               const Range& range, std::size_t size) {
  std::vector<Vec3> out(size, Vec3::Zero());
  for (int k = 0; k < 3; ++k) {
    const ConfigNode* node = p.find(keys[static_cast<std::size_t>(k)]);
    if (node == nullptr) {
      continue;
    }
    const Column c = read_quantity_list(*node, range.dim);
    require_in_range(c, range);
    if (c.values_si.size() != size) {
      fail_at(*node, "expected " + std::to_string(size) + " entries, got " +
                         std::to_string(c.values_si.size()));
    }
    for (std::size_t i = 0; i < size; ++i) {
      out[i][k] = c.values_si[i];
    }
  }
  return out;
}

/// The `roll` of a steering law (default 0).
double roll(const ConfigNode& p) {
  return read_in_or(p, "roll", ranges::k_attitude_angle, 0.0);
}

/// The `times` of an Euler table: strictly increasing, each inside k_table_time.
std::vector<double> read_times(const ConfigNode& p) {
  const Column times = read_quantity_list(p.at("times", "a list of times"), Dim::time);
  require_strictly_increasing(times, "times");
  require_in_range(times, ranges::k_table_time);
  return times.values_si;
}

std::shared_ptr<const SteeringLaw> read_law(const ModelChoice& c, double azimuth_rad) {
  if (c.name == "none") {
    require_no_params(c);
    return nullptr;
  }
  if (c.name == "vertical_rise") {
    require_no_params(c);
    return std::make_shared<VerticalRise>(VerticalRiseConfig{azimuth_rad});
  }
  if (c.name == "hold_attitude") {
    if (c.params == nullptr || c.params->is_null() ||
        (c.params->is_scalar() && c.params->as_one_of({"phase_start"}) == "phase_start")) {
      return std::make_shared<HoldAttitude>(HoldAttitude::at_phase_start());
    }
    const ConfigNode& p = params_or_empty(c);
    const Vec3 angles = read_vec3_in(p, {"yaw", "pitch", "roll"}, ranges::k_attitude_angle);
    return std::make_shared<HoldAttitude>(
        HoldAttitude::launch_inertial(angles[0], angles[1], angles[2]));
  }
  const ConfigNode& p = params_or_empty(c);
  return located(p, [&]() -> std::shared_ptr<const SteeringLaw> {
    if (c.name == "gravity_turn") {
      GravityTurnConfig g;
      g.launch_azimuth_rad = azimuth_rad;
      g.roll_rad = roll(p);
      g.min_speed_m_s = read_in_or(p, "min_speed", ranges::k_min_speed, g.min_speed_m_s);
      return std::make_shared<GravityTurn>(g);
    }
    if (c.name == "explicit") {
      return std::make_shared<ExplicitSteering>(roll(p));
    }
    if (c.name == "prograde") {
      return std::make_shared<Prograde>(roll(p),
                                        read_in_or(p, "min_speed", ranges::k_min_speed, 1.0));
    }
    if (c.name == "lvlh") {
      const Vec3 a = read_vec3_in(p, {"yaw", "pitch", "roll"}, ranges::k_attitude_angle);
      return std::make_shared<LvlhAttitude>(a[0], a[1], a[2]);
    }
    if (c.name == "pitch_rate") {
      return std::make_shared<PitchRate>(
          PitchRateConfig{azimuth_rad, read_in(p, "rate", ranges::k_steering_rate), roll(p)});
    }
    if (c.name == "pitch_kick") {
      return std::make_shared<PitchKick>(
          PitchKickConfig{azimuth_rad, read_in(p, "angle", ranges::k_kick_angle),
                          read_in(p, "rate", ranges::k_steering_rate), roll(p)});
    }
    if (c.name == "linear_tangent") {
      return std::make_shared<LinearTangent>(
          LinearTangentConfig{azimuth_rad, read_in(p, "a", ranges::k_tangent_a),
                              read_in(p, "b", ranges::k_tangent_b), read_time_origin(p), roll(p)});
    }
    if (c.name == "bilinear_tangent") {
      return std::make_shared<BilinearTangent>(BilinearTangentConfig{
          azimuth_rad, read_in(p, "a1", ranges::k_tangent_a), read_in(p, "b1", ranges::k_tangent_b),
          read_in_or(p, "a2", ranges::k_tangent_a, 1.0),
          read_in_or(p, "b2", ranges::k_tangent_b, 0.0), read_time_origin(p), roll(p)});
    }
    if (c.name == "euler_angles") {
      EulerAngleTableConfig e;
      e.reference = read_reference(p);
      e.time_origin = read_time_origin(p);
      e.times_s = read_times(p);
      e.angles_rad =
          read_triples(p, {"yaw", "pitch", "roll"}, ranges::k_table_angle, e.times_s.size());
      e.ends = read_ends(p);
      e.method = read_method(p, "method", interp::Method::linear);
      if (const ConfigNode* method = p.find("method")) {
        // The table's own check of the breakpoints its method needs, at the method's key.
        return located(*method, [&] { return std::make_shared<EulerAngleTable>(std::move(e)); });
      }
      return std::make_shared<EulerAngleTable>(std::move(e));
    }
    // euler_rates
    EulerRateTableConfig e;
    e.reference = read_reference(p);
    e.times_s = read_times(p);
    if (e.times_s.size() < 2) {
      fail_at(p.at("times"), "expected at least 2 times (one rate per interval between them)");
    }
    e.rates_rad_s = read_triples(p, {"yaw_rate", "pitch_rate", "roll_rate"},
                                 ranges::k_steering_rate, e.times_s.size() - 1);
    if (const ConfigNode* initial = p.find("initial")) {
      e.initial_angles_rad =
          read_vec3_in(*initial, {"yaw", "pitch", "roll"}, ranges::k_attitude_angle);
    }
    e.ends = read_ends(p);
    return std::make_shared<EulerRateTable>(std::move(e));
  });
}

/// The `target` of an explicit guidance: an orbit (perigee_altitude, apogee_altitude and an
/// optional insertion_altitude inside them) or an insertion state (altitude, speed,
/// flight_path_angle), with the plane's inclination and optional raan.
GuidanceTarget read_target(const ConfigNode& t) {
  GuidanceTarget g;
  if (t.has("perigee_altitude") || t.has("apogee_altitude")) {
    g.kind = GuidanceTarget::Kind::orbit;
    g.perigee_altitude_m = read_in(t, "perigee_altitude", ranges::k_orbit_altitude);
    g.apogee_altitude_m = read_in(t, "apogee_altitude", ranges::k_orbit_altitude);
    if (g.apogee_altitude_m < g.perigee_altitude_m) {
      fail_at(t.at("apogee_altitude"), "the apogee altitude is below the perigee altitude");
    }
    if (const ConfigNode* flown = t.find("apsides")) {
      g.flown_apsides = flown->as_one_of({"osculating", "flown"}) == "flown";
    }
    if (const ConfigNode* ins = t.find("insertion_altitude")) {
      g.insertion_altitude_m = read_in(*ins, ranges::k_orbit_altitude);
      if (*g.insertion_altitude_m < g.perigee_altitude_m ||
          *g.insertion_altitude_m > g.apogee_altitude_m) {
        fail_at(*ins, "the insertion altitude must lie between the perigee and apogee "
                      "altitudes (the orbit passes there)");
      }
      if (g.flown_apsides) {
        fail_at(*ins, "an insertion altitude fixes the cut-off state: it cannot be moved to "
                      "correct the flown apsides (apsides: flown); remove one of the two");
      }
    }
  } else if (t.has("altitude")) {
    g.kind = GuidanceTarget::Kind::insertion;
    g.altitude_m = read_in(t, "altitude", ranges::k_orbit_altitude);
    g.speed_m_s = read_in(t, "speed", ranges::k_insertion_speed);
    g.flight_path_rad = read_in_or(t, "flight_path_angle", ranges::k_flight_path_angle, 0.0);
  } else {
    fail_at(t, "expected an orbit {perigee_altitude, apogee_altitude, inclination} or an "
               "insertion state {altitude, speed, flight_path_angle, inclination}");
  }
  g.inclination_rad = read_in(t, "inclination", ranges::k_inclination);
  if (const ConfigNode* raan = t.find("raan")) g.raan_rad = read_in(*raan, ranges::k_raan);
  return g;
}

AxisLimits read_limits(const ConfigNode& p) {
  AxisLimits l;
  l.moment_max_Nm = read_axes_in(p, "max_moment", ranges::k_max_moment, k_inf);
  l.attitude_deadband_rad = read_axes_in(p, "attitude_deadband", ranges::k_attitude_deadband, 0.0);
  l.rate_deadband_rad_s = read_axes_in(p, "rate_deadband", ranges::k_rate_deadband, k_inf);
  return l;
}

PdMomentConfig read_pd(const ConfigNode& p) {
  return PdMomentConfig{read_axes_in(p, "kp", ranges::k_gain, 0.0),
                        read_axes_in(p, "kd", ranges::k_damping_gain, 0.0), read_limits(p)};
}

ThrustVectorControlConfig read_tvc(const ConfigNode& p) {
  ThrustVectorControlConfig t;
  t.pd = read_pd(p);
  t.gimbal_max_rad = read_in(p, "gimbal_max", ranges::k_gimbal_max);
  t.gimbal_rate_max_rad_s = read_in_or(p, "gimbal_rate_max", ranges::k_gimbal_rate_max, k_inf);
  return t;
}

}  // namespace

std::shared_ptr<const SteeringLaw> read_steering(const ConfigNode& node,
                                                 double launch_azimuth_rad) {
  const ModelChoice c = read_choice(
      node,
      {"none", "vertical_rise", "gravity_turn", "hold_attitude", "pitch_rate", "pitch_kick",
       "linear_tangent", "bilinear_tangent", "euler_angles", "euler_rates", "explicit", "prograde",
       "lvlh"},
      {"spin"});
  std::shared_ptr<const SteeringLaw> law = read_law(c, launch_azimuth_rad);
  const ConfigNode* spin = node.is_map() ? node.find("spin") : nullptr;
  if (spin == nullptr) {
    return law;
  }
  if (!law) {
    fail_at(*spin, "a spin is superimposed on a steering law; 'none' has no attitude to spin");
  }
  SpinConfig s;
  if (spin->is_scalar()) {
    s.spin_rate_rad_s = read_in(*spin, ranges::k_body_rate);
  } else {
    s.spin_rate_rad_s = read_in(*spin, "rate", ranges::k_body_rate);
    s.roll_at_phase_start_rad = roll(*spin);
  }
  return located(*spin, [&] { return std::make_shared<Spin>(law, s); });
}

std::shared_ptr<const ExplicitGuidanceConfig> read_explicit_guidance(const ConfigNode& node) {
  const ConfigNode* p = node.is_map() ? node.find("explicit") : nullptr;
  if (p == nullptr) return nullptr;
  if (!p->is_map()) fail_at(*p, "expected {target: {...}, cycle: 1 s, ...}");
  auto cfg = std::make_shared<ExplicitGuidanceConfig>();
  cfg->target = read_target(p->at("target", "the orbit or insertion state to reach"));
  cfg->cycle_s = read_in_or(*p, "cycle", ranges::k_guidance_cycle, cfg->cycle_s);
  cfg->freeze_s = read_in_or(*p, "freeze", ranges::k_freeze_time, cfg->freeze_s);
  cfg->roll_rad = roll(*p);
  if (const ConfigNode* through = p->find("through")) {
    cfg->through_phase = through->as_string();
    if (cfg->through_phase.empty()) fail_at(*through, "expected the name of a later phase");
  }
  ExplicitGuidanceOptions& o = cfg->options;
  o.predictor_step_s = read_in_or(*p, "predictor_step", ranges::k_predictor_step,
                                  o.predictor_step_s);
  o.tolerance = read_in_or(*p, "tolerance", ranges::k_guidance_tolerance, o.tolerance);
  if (const ConfigNode* it = p->find("max_iterations")) {
    const int n = it->as_int();
    if (n < 1 || n > 1000) fail_at(*it, "expected an iteration count in [1, 1000]");
    o.max_iterations = n;
  }
  return cfg;
}

std::shared_ptr<const ControlLaw> read_control(const ConfigNode& node) {
  const ModelChoice c =
      read_choice(node, {"none", "ideal_torque", "pd", "tvc", "tvc_and_roll_jets"});
  if (c.name == "none") {
    require_no_params(c);
    return nullptr;
  }
  const ConfigNode& p = params_or_empty(c);
  return located(p, [&]() -> std::shared_ptr<const ControlLaw> {
    if (c.name == "ideal_torque") {
      IdealTorqueConfig t;
      t.natural_frequency_rad_s =
          read_axes_in(p, "natural_frequency", ranges::k_natural_frequency, 1.0);
      t.damping_ratio = read_axes_in(p, "damping_ratio", ranges::k_damping_ratio, 0.7);
      t.limits = read_limits(p);
      return std::make_shared<IdealTorque>(t);
    }
    if (c.name == "pd") {
      return std::make_shared<PdMoment>(read_pd(p));
    }
    const ThrustVectorControlConfig tvc = read_tvc(p);
    if (c.name == "tvc") {
      return std::make_shared<ThrustVectorControl>(tvc);
    }
    const ConfigNode& jets = p.at("roll_jets", "the roll jets {jet_moment, deadband, rate_gain}");
    const RollJetsConfig j{read_in(jets, "jet_moment", ranges::k_jet_moment),
                           read_in_or(jets, "deadband", ranges::k_attitude_deadband, 0.0),
                           read_in_or(jets, "rate_gain", ranges::k_rate_gain, 0.0)};
    return std::make_shared<CompositeControl>(tvc, j);
  });
}

}  // namespace simspace::io
