#include "simspace/io/guidance_loader.hpp"

#include <limits>
#include <string>
#include <vector>

#include "simspace/io/loader_support.hpp"
#include "simspace/io/table_loader.hpp"

namespace simspace::io {
namespace {

using namespace guidance;

constexpr double k_inf = std::numeric_limits<double>::infinity();
constexpr Dimension k_kp_dim = Dim::moment / Dim::angle;              // N m / rad
constexpr Dimension k_kd_dim = Dim::moment * Dim::time / Dim::angle;  // N m s / rad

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

/// Three lists of angles (or rates) keyed like `keys`, each of `size` entries (missing: zeros),
/// zipped into vectors in order of application (yaw, pitch, roll for the 3-2-1 sequence).
std::vector<Vec3> read_triples(const ConfigNode& p, const std::array<std::string_view, 3>& keys,
                               const Dimension& dim, std::size_t size) {
  std::vector<Vec3> out(size, Vec3::Zero());
  for (int k = 0; k < 3; ++k) {
    const ConfigNode* node = p.find(keys[static_cast<std::size_t>(k)]);
    if (node == nullptr) {
      continue;
    }
    const Column c = read_quantity_list(*node, dim);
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
    return std::make_shared<HoldAttitude>(HoldAttitude::launch_inertial(
        p.quantity_or("yaw", Dim::angle, 0.0), p.quantity_or("pitch", Dim::angle, 0.0),
        p.quantity_or("roll", Dim::angle, 0.0)));
  }
  const ConfigNode& p = params_or_empty(c);
  return located(p, [&]() -> std::shared_ptr<const SteeringLaw> {
    if (c.name == "gravity_turn") {
      GravityTurnConfig g;
      g.launch_azimuth_rad = azimuth_rad;
      g.roll_rad = p.quantity_or("roll", Dim::angle, 0.0);
      g.min_speed_m_s = p.quantity_or("min_speed", Dim::speed, g.min_speed_m_s);
      return std::make_shared<GravityTurn>(g);
    }
    if (c.name == "pitch_rate") {
      return std::make_shared<PitchRate>(PitchRateConfig{azimuth_rad,
                                                         p.quantity("rate", Dim::angular_rate),
                                                         p.quantity_or("roll", Dim::angle, 0.0)});
    }
    if (c.name == "pitch_kick") {
      return std::make_shared<PitchKick>(PitchKickConfig{
          azimuth_rad, p.quantity("angle", Dim::angle), p.quantity("rate", Dim::angular_rate),
          p.quantity_or("roll", Dim::angle, 0.0)});
    }
    if (c.name == "linear_tangent") {
      return std::make_shared<LinearTangent>(LinearTangentConfig{
          azimuth_rad, p.quantity("a", Dim::dimensionless), p.quantity("b", Dim::frequency),
          read_time_origin(p), p.quantity_or("roll", Dim::angle, 0.0)});
    }
    if (c.name == "bilinear_tangent") {
      return std::make_shared<BilinearTangent>(BilinearTangentConfig{
          azimuth_rad, p.quantity("a1", Dim::dimensionless), p.quantity("b1", Dim::frequency),
          p.quantity_or("a2", Dim::dimensionless, 1.0), p.quantity_or("b2", Dim::frequency, 0.0),
          read_time_origin(p), p.quantity_or("roll", Dim::angle, 0.0)});
    }
    if (c.name == "euler_angles") {
      EulerAngleTableConfig e;
      e.reference = read_reference(p);
      e.time_origin = read_time_origin(p);
      const Column times = read_quantity_list(p.at("times", "a list of times"), Dim::time);
      require_strictly_increasing(times, "times");
      e.times_s = times.values_si;
      e.angles_rad = read_triples(p, {"yaw", "pitch", "roll"}, Dim::angle, e.times_s.size());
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
    const Column times = read_quantity_list(p.at("times", "a list of times"), Dim::time);
    require_strictly_increasing(times, "times");
    e.times_s = times.values_si;
    if (e.times_s.size() < 2) {
      fail_at(p.at("times"), "expected at least 2 times (one rate per interval between them)");
    }
    e.rates_rad_s = read_triples(p, {"yaw_rate", "pitch_rate", "roll_rate"}, Dim::angular_rate,
                                 e.times_s.size() - 1);
    if (const ConfigNode* initial = p.find("initial")) {
      e.initial_angles_rad = read_vec3(*initial, {"yaw", "pitch", "roll"}, Dim::angle);
    }
    e.ends = read_ends(p);
    return std::make_shared<EulerRateTable>(std::move(e));
  });
}

AxisLimits read_limits(const ConfigNode& p) {
  AxisLimits l;
  l.moment_max_Nm = read_axes(p, "max_moment", Dim::moment, k_inf);
  l.attitude_deadband_rad = read_axes(p, "attitude_deadband", Dim::angle, 0.0);
  l.rate_deadband_rad_s = read_axes(p, "rate_deadband", Dim::angular_rate, k_inf);
  return l;
}

PdMomentConfig read_pd(const ConfigNode& p) {
  return PdMomentConfig{read_axes(p, "kp", k_kp_dim, 0.0), read_axes(p, "kd", k_kd_dim, 0.0),
                        read_limits(p)};
}

ThrustVectorControlConfig read_tvc(const ConfigNode& p) {
  ThrustVectorControlConfig t;
  t.pd = read_pd(p);
  t.gimbal_max_rad = p.quantity("gimbal_max", Dim::angle);
  t.gimbal_rate_max_rad_s = p.quantity_or("gimbal_rate_max", Dim::angular_rate, k_inf);
  return t;
}

}  // namespace

std::shared_ptr<const SteeringLaw> read_steering(const ConfigNode& node,
                                                 double launch_azimuth_rad) {
  const ModelChoice c = read_choice(
      node,
      {"none", "vertical_rise", "gravity_turn", "hold_attitude", "pitch_rate", "pitch_kick",
       "linear_tangent", "bilinear_tangent", "euler_angles", "euler_rates"},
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
    s.spin_rate_rad_s = spin->quantity(Dim::angular_rate);
  } else {
    s.spin_rate_rad_s = spin->quantity("rate", Dim::angular_rate);
    s.roll_at_phase_start_rad = spin->quantity_or("roll", Dim::angle, 0.0);
  }
  return located(*spin, [&] { return std::make_shared<Spin>(law, s); });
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
      t.natural_frequency_rad_s = read_axes(p, "natural_frequency", Dim::angular_rate, 1.0);
      t.damping_ratio = read_axes(p, "damping_ratio", Dim::dimensionless, 0.7);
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
    const RollJetsConfig j{jets.quantity("jet_moment", Dim::moment),
                           jets.quantity_or("deadband", Dim::angle, 0.0),
                           jets.quantity_or("rate_gain", Dim::time, 0.0)};
    return std::make_shared<CompositeControl>(tvc, j);
  });
}

}  // namespace simspace::io
