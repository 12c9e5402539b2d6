#include "simspace/io/environment_loader.hpp"

#include <array>
#include <memory>

#include "simspace/core/constants.hpp"
#include "simspace/env/scaled_atmosphere.hpp"
#include "simspace/env/table_atmosphere.hpp"
#include "simspace/env/us76_atmosphere.hpp"
#include "simspace/io/loader_support.hpp"
#include "simspace/io/table_loader.hpp"
#include "simspace/math/frames.hpp"

namespace simspace::io {
namespace {

namespace wgs84 = constants::wgs84;

math::Ellipsoid read_earth(const ConfigNode* node) {
  if (node == nullptr) {
    return math::Ellipsoid::wgs84();
  }
  const ModelChoice c = read_choice(*node, {"wgs84", "sphere", "ellipsoid"});
  if (c.name == "wgs84") {
    require_no_params(c);
    return math::Ellipsoid::wgs84();
  }
  const ConfigNode& p = params_or_empty(c);
  if (c.name == "sphere") {
    const double radius_m =
        read_in_or(p, "radius", ranges::k_planet_radius, constants::k_earth_mean_radius_m);
    return located(p, [&] { return math::Ellipsoid::sphere(radius_m); });
  }
  const double a_m = read_in(p, "a", ranges::k_planet_radius);
  const double f = p.has("inverse_f") ? 1.0 / read_in(p, "inverse_f", ranges::k_inverse_flattening)
                                      : read_in(p, "f", ranges::k_flattening);
  return located(p, [&] { return math::Ellipsoid::from_a_f(a_m, f); });
}

/// Gravity and the GM of its central term.
struct GravityChoice {
  std::shared_ptr<const env::Gravity> model;
  double mu_m3_s2 = wgs84::k_gm_m3_s2;
};

GravityChoice read_gravity(const ConfigNode* node, const math::Geodetic& site,
                           double rotation_angle_at_epoch_rad) {
  GravityChoice out;
  if (node == nullptr) {
    out.model = std::make_shared<env::ZonalGravity>(wgs84::k_gm_m3_s2, wgs84::k_a_m, wgs84::k_j2);
    return out;
  }
  const ModelChoice c = read_choice(*node, {"inverse_square", "j2", "j4", "zonal", "constant"});
  if (c.name == "j2" || c.name == "j4") {
    require_no_params(c);
    const bool j4 = c.name == "j4";
    out.model = std::make_shared<env::ZonalGravity>(wgs84::k_gm_m3_s2, wgs84::k_a_m, wgs84::k_j2,
                                                    j4 ? wgs84::k_j3 : 0.0, j4 ? wgs84::k_j4 : 0.0);
    return out;
  }
  if (c.name == "constant") {
    if (c.params == nullptr || !c.params->is_scalar()) {
      fail_at(*node, "expected {constant: <acceleration>}, e.g. {constant: 9.80665 m/s^2}");
    }
    const double g_m_s2 = read_in(*c.params, ranges::k_constant_gravity);
    // Along -up of the launch site (the ellipsoid normal), in ECI at t = 0.
    const Mat3 c_ned_ecef = math::dcm_ned_from_ecef(site.lat_rad, site.lon_rad);
    const Vec3 down_ecef = c_ned_ecef.transpose() * Vec3::UnitZ();
    const Vec3 down_eci =
        math::dcm_ecef_from_eci(rotation_angle_at_epoch_rad).transpose() * down_ecef;
    out.model = located(*c.params,
                        [&] { return std::make_shared<env::ConstantGravity>(g_m_s2 * down_eci); });
    return out;
  }
  const ConfigNode& p = params_or_empty(c);
  if (c.name == "inverse_square") {
    if (p.has("surface_gravity")) {
      const double g0 = read_in(p, "surface_gravity", ranges::k_gravity);
      const double radius = read_in(p, "radius", ranges::k_planet_radius);
      out.mu_m3_s2 = g0 * radius * radius;
    } else {
      out.mu_m3_s2 = read_in_or(p, "mu", ranges::k_mu, wgs84::k_gm_m3_s2);
    }
    out.model =
        located(p, [&] { return std::make_shared<env::InverseSquareGravity>(out.mu_m3_s2); });
    return out;
  }
  out.mu_m3_s2 = read_in_or(p, "mu", ranges::k_mu, wgs84::k_gm_m3_s2);
  const double radius_m = read_in_or(p, "radius", ranges::k_planet_radius, wgs84::k_a_m);
  const double j2 = read_in_or(p, "j2", ranges::k_zonal, 0.0);
  const double j3 = read_in_or(p, "j3", ranges::k_zonal, 0.0);
  const double j4 = read_in_or(p, "j4", ranges::k_zonal, 0.0);
  out.model = located(
      p, [&] { return std::make_shared<env::ZonalGravity>(out.mu_m3_s2, radius_m, j2, j3, j4); });
  return out;
}

std::shared_ptr<const env::Atmosphere> us76(SharedModels* shared) {
  if (shared == nullptr) {
    return std::make_shared<env::Us76Atmosphere>(env::Us76Atmosphere::Options{true, 1.0});
  }
  if (!shared->us76) {
    shared->us76 = std::make_shared<env::Us76Atmosphere>(env::Us76Atmosphere::Options{true, 1.0});
  }
  return shared->us76;
}

std::shared_ptr<const env::Atmosphere> atmosphere_model(const ConfigNode* node,
                                                        SharedModels* shared) {
  if (node == nullptr) {
    return us76(shared);
  }
  const ModelChoice c = read_choice(*node, {"us76", "none", "exponential", "table"});
  if (c.name == "none") {
    require_no_params(c);
    return nullptr;
  }
  if (c.name == "us76") {
    require_no_params(c);
    return us76(shared);
  }
  const ConfigNode& p = params_or_empty(c);
  if (c.name == "exponential") {
    const double rho0 = read_in(p, "density", ranges::k_surface_density);
    const double scale_height = read_in(p, "scale_height", ranges::k_scale_height);
    const double temperature = read_in_or(p, "temperature", ranges::k_air_temperature, 288.15);
    return located(p, [&] {
      return std::make_shared<env::ExponentialAtmosphere>(rho0, scale_height, temperature);
    });
  }
  const std::array<ColumnSpec, 4> specs{
      ColumnSpec{"altitude", Dim::length, &ranges::k_altitude},
      ColumnSpec{"temperature", Dim::temperature, &ranges::k_air_temperature},
      ColumnSpec{"pressure", Dim::pressure, &ranges::k_air_pressure},
      ColumnSpec{"density", Dim::density, &ranges::k_air_density}};
  std::vector<Column> cols = read_columns(p, specs);
  require_strictly_increasing(cols[0], "altitude");
  const interp::Method method = read_method(p, "method", interp::Method::linear);
  const bool vacuum_above = p.get_or<bool>("vacuum_above_top", false);
  return located(p, [&] {
    return std::make_shared<env::TableAtmosphere>(cols[0].values_si, cols[1].values_si,
                                                  cols[2].values_si, cols[3].values_si, method,
                                                  vacuum_above);
  });
}

std::shared_ptr<const env::Wind> read_wind(const ConfigNode* node) {
  if (node == nullptr) {
    return nullptr;
  }
  const ModelChoice c = read_choice(*node, {"none", "constant", "shear", "table"});
  if (c.name == "none") {
    require_no_params(c);
    return nullptr;
  }
  const ConfigNode& p = params_or_empty(c);
  if (c.name == "constant") {
    const double speed = read_in(p, "speed", ranges::k_wind_speed);
    const double from = read_in(p, "from", ranges::k_wind_direction);
    return located(p, [&] { return std::make_shared<env::ConstantWind>(speed, from); });
  }
  if (c.name == "shear") {
    const ConfigNode& low = p.at("low", "the lower end {altitude, speed, from}");
    const ConfigNode& high = p.at("high", "the upper end {altitude, speed, from}");
    const double alt1 = read_in(low, "altitude", ranges::k_altitude);
    const double speed1 = read_in(low, "speed", ranges::k_wind_speed);
    const double from1 = read_in(low, "from", ranges::k_wind_direction);
    const double alt2 = read_in(high, "altitude", ranges::k_altitude);
    const double speed2 = read_in(high, "speed", ranges::k_wind_speed);
    const double from2 = read_in(high, "from", ranges::k_wind_direction);
    if (!(alt2 > alt1)) {
      fail_at(high.at("altitude"), "the high altitude must be above the low one");
    }
    return located(p, [&] {
      return std::make_shared<env::LinearShearWind>(alt1, speed1, from1, alt2, speed2, from2);
    });
  }
  const std::array<ColumnSpec, 3> specs{ColumnSpec{"altitude", Dim::length, &ranges::k_altitude},
                                        ColumnSpec{"speed", Dim::speed, &ranges::k_wind_speed},
                                        ColumnSpec{"from", Dim::angle, &ranges::k_wind_direction}};
  std::vector<Column> cols = read_columns(p, specs);
  require_strictly_increasing(cols[0], "altitude");
  const interp::Method method = read_method(p, "method", interp::Method::linear);
  return located(p, [&] {
    return std::make_shared<env::TableWind>(cols[0].values_si, cols[1].values_si, cols[2].values_si,
                                            method);
  });
}

}  // namespace

std::shared_ptr<const env::Atmosphere> read_atmosphere(const ConfigNode* node,
                                                       SharedModels* shared) {
  return atmosphere_model(node, shared);
}

sim::EnvironmentConfig read_environment(const ConfigNode& node, const math::Geodetic& launch_site,
                                        SharedModels* shared) {
  sim::EnvironmentConfig env;
  env.shape = read_earth(node.find("earth"));
  env.rotation_rate_rad_s =
      read_in_or(node, "rotation_rate", ranges::k_rotation_rate, wgs84::k_omega_rad_s);
  env.rotation_angle_at_epoch_rad =
      read_in_or(node, "rotation_angle_at_epoch", ranges::k_rotation_angle, 0.0);
  const GravityChoice g =
      read_gravity(node.find("gravity"), launch_site, env.rotation_angle_at_epoch_rad);
  env.gravity = g.model;
  env.mu_m3_s2 = g.mu_m3_s2;
  env.atmosphere = atmosphere_model(node.find("atmosphere"), shared);
  if (const ConfigNode* scale = node.find("density_scale")) {
    if (!env.atmosphere) fail_at(*scale, "there is no atmosphere (atmosphere: none) to scale");
    const double k = read_in(*scale, ranges::k_density_scale);
    env.atmosphere = std::make_shared<env::ScaledDensityAtmosphere>(env.atmosphere, k);
  }
  env.wind = read_wind(node.find("wind"));
  return env;
}

}  // namespace simspace::io
