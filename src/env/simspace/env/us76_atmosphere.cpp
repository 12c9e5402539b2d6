#include "simspace/env/us76_atmosphere.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "simspace/core/constants.hpp"
#include "simspace/core/error.hpp"

// Constants of the U.S. Standard Atmosphere, 1976 (NOAA-S/T 76-1562). Sources: the standard's
// tables 2-8 as transcribed in public documentation of other implementations (the atmopy and
// ussa1976 packages' constant lists, the COESA.jl and Pietrobon descriptions), cross-checked
// against each other. Only facts are taken from them.

namespace simspace::env {

namespace {

namespace us76 = simspace::constants::us76;
constexpr double k_nan = std::numeric_limits<double>::quiet_NaN();
constexpr double k_km = 1000.0;

constexpr std::size_t k_n2 = static_cast<std::size_t>(Us76Species::N2);
constexpr std::size_t k_o = static_cast<std::size_t>(Us76Species::O);
constexpr std::size_t k_o2 = static_cast<std::size_t>(Us76Species::O2);
constexpr std::size_t k_ar = static_cast<std::size_t>(Us76Species::Ar);
constexpr std::size_t k_he = static_cast<std::size_t>(Us76Species::He);
constexpr std::size_t k_h = static_cast<std::size_t>(Us76Species::H);

// ---- Lower atmosphere (table 4): geopotential bases [m'] and molecular-scale lapse [K/m'] ----
constexpr std::array<double, 8> k_layer_base_m = {0.0,     11000.0, 20000.0, 32000.0,
                                                  47000.0, 51000.0, 71000.0, 84852.0};
constexpr std::array<double, 7> k_layer_lapse_k_m = {-6.5e-3, 0.0,     1.0e-3, 2.8e-3,
                                                     0.0,     -2.8e-3, -2.0e-3};

// ---- M/M0 between 80 and 86 km geometric, every 0.5 km (table 8) ----------------------------
constexpr double k_ratio_z0_m = 80000.0;
constexpr double k_ratio_dz_m = 500.0;
constexpr std::array<double, 13> k_molecular_weight_ratio = {
    1.000000, 0.999996, 0.999989, 0.999971, 0.999941, 0.999909, 0.999870,
    0.999829, 0.999786, 0.999741, 0.999694, 0.999641, 0.999579};

// ---- Upper-atmosphere temperature (table 5 and the segment equations) ----------------------
constexpr double k_z8_m = 91000.0;    // top of the isothermal segment
constexpr double k_z9_m = 110000.0;   // top of the elliptical segment
constexpr double k_z10_m = 120000.0;  // top of the linear segment
constexpr double k_t7_k = 186.8673;   // T at 86 km (= T_M(84.852 km') * 0.999579)
constexpr double k_tc_k = 263.1905;   // centre of the ellipse
constexpr double k_ellipse_a_k = -76.3232;
constexpr double k_ellipse_b_m = -19.9429e3;
constexpr double k_t9_k = 240.0;
constexpr double k_lapse9_k_m = 12.0e-3;
constexpr double k_t10_k = 360.0;
constexpr double k_t_inf_k = 1000.0;
constexpr double k_lambda_1_m = 0.01875e-3;  // = L_K9 / (T_inf - T10)

// ---- Species (tables 3, 6, 7 and appendix A) -----------------------------------------------
// Molecular weights [kg/kmol]
constexpr Us76NumberDensities k_molecular_weight = {28.0134, 15.9994, 31.9988,
                                                    39.948,  4.0026,  1.00797};
// Number densities at Z7 = 86 km [1/m^3] (H is absent there)
constexpr Us76NumberDensities k_n_at_z7 = {1.129794e20, 8.6e16,    3.030898e19,
                                           1.351400e18, 7.5817e14, 0.0};
// Molecular-diffusion coefficients D_i = a_i (T/273.15)^b_i / N: a_i [1/(m s)], b_i [-]
constexpr Us76NumberDensities k_diffusion_a = {0.0,      6.986e20, 4.863e20,
                                               4.487e20, 1.700e21, 3.305e21};
constexpr Us76NumberDensities k_diffusion_b = {0.0, 0.750, 0.750, 0.870, 0.691, 0.500};
// Thermal-diffusion coefficients alpha_i [-]
constexpr Us76NumberDensities k_thermal_alpha = {0.0, 0.0, 0.0, 0.0, -0.40, -0.25};
// Flux term of eq. 37, tau_i = Q (Z-U)^2 exp(-W (Z-U)^3) + q (u-Z)^2 exp(-w (u-Z)^3), with Z, U,
// u in km and Q, W, q, w in km^-3, so tau is in 1/km. The q term exists only for O, below u.
constexpr Us76NumberDensities k_flux_q_big = {0.0,         -5.809644e-4, 1.366212e-4,
                                              9.434079e-5, -2.457369e-4, 0.0};
constexpr Us76NumberDensities k_flux_u_big_km = {0.0, 56.90311, 86.0, 86.0, 86.0, 0.0};
constexpr Us76NumberDensities k_flux_w_big = {0.0,         2.706240e-5, 8.333333e-5,
                                              8.333333e-5, 6.666667e-4, 0.0};
constexpr double k_o_flux_q = -3.416248e-3;  // km^-3
constexpr double k_o_flux_u_km = 97.0;
constexpr double k_o_flux_w = 5.008765e-4;  // km^-3

// Eddy diffusion: K7 below 95 km, decaying to 0 at 115 km
constexpr double k_eddy_k7_m2_s = 1.2e2;
constexpr double k_eddy_decay_start_m = 95000.0;
constexpr double k_eddy_top_m = 115000.0;
// N2 uses M = M0 up to 100 km, M(N2) above
constexpr double k_mixed_top_m = 100000.0;
// Hydrogen: starts at 150 km, reference density at 500 km, upward flux phi
constexpr double k_h_base_m = 150000.0;
constexpr double k_h_ref_m = 500000.0;
constexpr double k_h_ref_n_m3 = 8.0e10;
constexpr double k_h_flux_m2_s = 7.2e11;

// Altitudes where an ingredient of the equations changes form: segment boundaries [m]
constexpr std::array<double, 11> k_segment_edges_m = {86e3,  91e3,  95e3,  97e3,  100e3, 110e3,
                                                      115e3, 120e3, 150e3, 500e3, 1000e3};
constexpr double k_spacing_low_m = 250.0;    // node spacing below 150 km
constexpr double k_spacing_high_m = 2000.0;  // node spacing above 150 km
constexpr int k_rk_steps_per_interval = 8;

double gravity(double z_m) {
  const double ratio = us76::k_r0_m / (us76::k_r0_m + z_m);
  return us76::k_g0_m_s2 * ratio * ratio;
}

struct TemperatureAndSlope {
  double t_k;
  double dt_dz_k_m;
};

/// Kinetic temperature above 86 km. `z_branch_m` selects the segment formula (so that a
/// segment's end can be evaluated with that segment's own formula); z_m is where it is evaluated.
TemperatureAndSlope upper_temperature(double z_m, double z_branch_m) {
  if (z_branch_m < k_z8_m) {
    return {k_t7_k, 0.0};
  }
  if (z_branch_m < k_z9_m) {
    const double x = (z_m - k_z8_m) / k_ellipse_b_m;
    const double root = std::sqrt(1.0 - x * x);
    return {k_tc_k + k_ellipse_a_k * root, -k_ellipse_a_k / k_ellipse_b_m * x / root};
  }
  if (z_branch_m < k_z10_m) {
    return {k_t9_k + k_lapse9_k_m * (z_m - k_z9_m), k_lapse9_k_m};
  }
  const double radius_ratio = (us76::k_r0_m + k_z10_m) / (us76::k_r0_m + z_m);
  const double xi_m = (z_m - k_z10_m) * radius_ratio;
  const double decay = std::exp(-k_lambda_1_m * xi_m);
  return {k_t_inf_k - (k_t_inf_k - k_t10_k) * decay,
          k_lambda_1_m * (k_t_inf_k - k_t10_k) * radius_ratio * radius_ratio * decay};
}

double eddy_diffusion_m2_s(double z_m, double z_branch_m) {
  if (z_branch_m < k_eddy_decay_start_m) {
    return k_eddy_k7_m2_s;
  }
  if (z_branch_m < k_eddy_top_m) {
    const double x_km = (z_m - k_eddy_decay_start_m) / k_km;
    const double denominator = 400.0 - x_km * x_km;
    return denominator > 0.0 ? k_eddy_k7_m2_s * std::exp(1.0 - 400.0 / denominator) : 0.0;
  }
  return 0.0;
}

/// Flux term of eq. 37 for species i [1/m].
double flux_term_1_m(std::size_t i, double z_m, double z_branch_m) {
  const double z_km = z_m / k_km;
  const double d = z_km - k_flux_u_big_km[i];
  double tau_1_km = k_flux_q_big[i] * d * d * std::exp(-k_flux_w_big[i] * d * d * d);
  if (i == k_o && z_branch_m < k_o_flux_u_km * k_km) {
    const double e = k_o_flux_u_km - z_km;
    tau_1_km += k_o_flux_q * e * e * std::exp(-k_o_flux_w * e * e * e);
  }
  return tau_1_km / k_km;
}

/// State of the upper-atmosphere integration: ln(n) of N2, O, O2, Ar, He, then the two
/// solutions of the linear hydrogen equation (homogeneous u, particular v; n_H = c u + v).
constexpr std::size_t k_state_size = 7;
constexpr std::size_t k_u = 5;
constexpr std::size_t k_v = 6;
using State = std::array<double, k_state_size>;

/// d(state)/dZ [1/m]. `z_branch_m` (the middle of the current segment) selects every piecewise
/// formula, so each segment is integrated with smooth right-hand sides.
State derivatives(double z_m, const State& s, double z_branch_m) {
  const auto [t_k, dt_dz] = upper_temperature(z_m, z_branch_m);
  const double g = gravity(z_m);
  const double gravity_per_mass = g / (us76::k_r_star * t_k);  // g / (R* T) [kmol/(kg m)]
  const double dlnt_dz = dt_dz / t_k;
  const double k_eddy = eddy_diffusion_m2_s(z_m, z_branch_m);
  const bool mixed = z_branch_m < k_mixed_top_m;

  State ds{};
  ds[k_n2] = -dlnt_dz - gravity_per_mass * (mixed ? us76::k_m0 : k_molecular_weight[k_n2]);

  // The gas each minor species diffuses through: N2 alone for O and O2, N2 + O + O2 for Ar and
  // He. Its number density sets D_i; its mean molecular weight is the M of eq. 36 (M0 while
  // the air is mixed, up to 100 km).
  const double n_n2 = std::exp(s[k_n2]);
  const double n_o = std::exp(s[k_o]);
  const double n_o2 = std::exp(s[k_o2]);
  const double heavy_background = n_n2 + n_o + n_o2;
  const double heavy_weight = (n_n2 * k_molecular_weight[k_n2] + n_o * k_molecular_weight[k_o] +
                               n_o2 * k_molecular_weight[k_o2]) /
                              heavy_background;
  const double t_ratio = t_k / 273.15;
  for (std::size_t i = k_o; i <= k_he; ++i) {
    double f = gravity_per_mass * k_molecular_weight[i] + k_thermal_alpha[i] * dlnt_dz;
    if (k_eddy > 0.0) {
      const bool light = i == k_o || i == k_o2;
      const double background = light ? n_n2 : heavy_background;
      const double m_background =
          mixed ? us76::k_m0 : (light ? k_molecular_weight[k_n2] : heavy_weight);
      const double d = k_diffusion_a[i] * std::pow(t_ratio, k_diffusion_b[i]) / background;
      // eq. 36: f = g/(R* T) D/(D+K) (M_i + M K/D + alpha_i R* (dT/dZ) / g)
      f = gravity_per_mass * d / (d + k_eddy) *
          (k_molecular_weight[i] + m_background * k_eddy / d +
           k_thermal_alpha[i] * us76::k_r_star * dt_dz / g);
    }
    ds[i] = -dlnt_dz - f - flux_term_1_m(i, z_m, z_branch_m);
  }

  if (z_branch_m > k_h_base_m) {
    double total = 0.0;
    for (std::size_t i = 0; i <= k_he; ++i) {
      total += std::exp(s[i]);
    }
    const double d_h = k_diffusion_a[k_h] * std::pow(t_ratio, k_diffusion_b[k_h]) / total;
    const double p =
        (1.0 + k_thermal_alpha[k_h]) * dlnt_dz + gravity_per_mass * k_molecular_weight[k_h];
    ds[k_u] = -p * s[k_u];
    ds[k_v] = -p * s[k_v] - (z_branch_m < k_h_ref_m ? k_h_flux_m2_s / d_h : 0.0);
  }
  return ds;
}

State rk4_step(double z_m, const State& s, double h_m, double z_branch_m) {
  const auto axpy = [](const State& a, double factor, const State& b) {
    State out{};
    for (std::size_t i = 0; i < k_state_size; ++i) {
      out[i] = a[i] + factor * b[i];
    }
    return out;
  };
  const State k1 = derivatives(z_m, s, z_branch_m);
  const State k2 = derivatives(z_m + 0.5 * h_m, axpy(s, 0.5 * h_m, k1), z_branch_m);
  const State k3 = derivatives(z_m + 0.5 * h_m, axpy(s, 0.5 * h_m, k2), z_branch_m);
  const State k4 = derivatives(z_m + h_m, axpy(s, h_m, k3), z_branch_m);
  State out{};
  for (std::size_t i = 0; i < k_state_size; ++i) {
    out[i] = s[i] + h_m / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
  }
  return out;
}

/// Cubic Hermite interpolation on [0, 1] of values y0, y1 and slopes (already times the
/// interval) m0, m1.
double hermite(double t, double y0, double m0, double y1, double m1) {
  const double t2 = t * t;
  const double t3 = t2 * t;
  return (2.0 * t3 - 3.0 * t2 + 1.0) * y0 + (t3 - 2.0 * t2 + t) * m0 + (-2.0 * t3 + 3.0 * t2) * y1 +
         (t3 - t2) * m1;
}

}  // namespace

Us76Atmosphere::Us76Atmosphere() : Us76Atmosphere(Options{}) {}

Us76Atmosphere::Us76Atmosphere(Options options)
    : Atmosphere(k_min_altitude_m, k_max_altitude_m, options.vacuum_above_top) {
  if (!(options.grid_scale > 0.0 && options.grid_scale <= 4.0)) {
    throw InputError("us76.grid_scale",
                     fmt::format("expected a value in (0, 4], got {}", options.grid_scale));
  }
  grid_scale_ = options.grid_scale;
  integrate_upper_grid_ = options.integrate_upper_grid;
  build_layers();
}

double Us76Atmosphere::geopotential_altitude_m(double alt_geometric_m) {
  return us76::k_r0_m * alt_geometric_m / (us76::k_r0_m + alt_geometric_m);
}

double Us76Atmosphere::gravity_m_s2(double alt_geometric_m) {
  return gravity(alt_geometric_m);
}

void Us76Atmosphere::build_layers() {
  const double gm_over_r = us76::k_g0_m_s2 * us76::k_m0 / us76::k_r_star;  // [K/m']
  double t_k = us76::k_t0_k;
  double p_pa = us76::k_p0_pa;
  for (std::size_t b = 0; b < layers_.size(); ++b) {
    const double lapse = k_layer_lapse_k_m[b];
    Layer& layer = layers_[b];
    layer = {k_layer_base_m[b], t_k, lapse, p_pa, lapse != 0.0 ? gm_over_r / lapse : 0.0};
    const double dh = k_layer_base_m[b + 1] - k_layer_base_m[b];
    const double t_top = t_k + lapse * dh;
    p_pa = lapse != 0.0 ? p_pa * std::pow(t_k / t_top, layer.pressure_exponent)
                        : p_pa * std::exp(-gm_over_r * dh / t_k);
    t_k = t_top;
  }
}

std::vector<Us76Atmosphere::Segment> Us76Atmosphere::segment_layout(double grid_scale) {
  std::vector<Segment> segments;
  segments.reserve(k_segment_edges_m.size() - 1);
  for (std::size_t e = 0; e + 1 < k_segment_edges_m.size(); ++e) {
    Segment seg{};
    seg.z0_m = k_segment_edges_m[e];
    seg.z1_m = k_segment_edges_m[e + 1];
    const double spacing =
        grid_scale * (seg.z0_m < k_h_base_m ? k_spacing_low_m : k_spacing_high_m);
    seg.intervals = std::max<std::size_t>(
        1, static_cast<std::size_t>(std::ceil((seg.z1_m - seg.z0_m) / spacing - 1e-9)));
    seg.h_m = (seg.z1_m - seg.z0_m) / static_cast<double>(seg.intervals);
    seg.has_hydrogen = seg.z0_m >= k_h_base_m;
    segments.push_back(std::move(seg));
  }
  return segments;
}

std::vector<Us76Atmosphere::NodeState> Us76Atmosphere::integrate_node_states(double grid_scale) {
  // The raw state (ln n of five species, u, v) at every node of every segment, in order;
  // a segment's first node repeats the previous segment's last.
  std::vector<NodeState> nodes;
  State s{};
  for (std::size_t i = 0; i <= k_he; ++i) s[i] = std::log(k_n_at_z7[i]);
  for (const Segment& seg : segment_layout(grid_scale)) {
    if (seg.z0_m == k_h_base_m) {  // the hydrogen equations start here: u = 1, v = 0
      s[k_u] = 1.0;
      s[k_v] = 0.0;
    }
    const double z_branch = 0.5 * (seg.z0_m + seg.z1_m);
    const double h_rk = seg.h_m / k_rk_steps_per_interval;
    for (std::size_t k = 0; k <= seg.intervals; ++k) {
      const double z = seg.z0_m + static_cast<double>(k) * seg.h_m;
      nodes.push_back(s);
      for (int j = 0; k < seg.intervals && j < k_rk_steps_per_interval; ++j) {
        s = rk4_step(z + j * h_rk, s, h_rk, z_branch);
      }
    }
  }
  return nodes;
}

std::span<const Us76Atmosphere::NodeState> Us76Atmosphere::precomputed_node_states() {
  static constexpr NodeState k_nodes[] = {
#include "simspace/env/us76_node_states.inc"
  };
  return k_nodes;
}

void Us76Atmosphere::build_upper_grid() const {
  std::vector<NodeState> integrated;
  std::span<const NodeState> nodes;
  if (grid_scale_ == 1.0 && !integrate_upper_grid_) {
    nodes = precomputed_node_states();
  } else {
    integrated = integrate_node_states(grid_scale_);
    nodes = integrated;
  }
  segments_ = segment_layout(grid_scale_);
  // n_H = c u + v with n_H(500 km) = 8e10 /m^3 (the equation is linear in n_H); u and v at
  // 500 km are the last node of the segment that ends there.
  std::size_t first = 0;
  double u_ref = k_nan;
  double v_ref = k_nan;
  for (const Segment& seg : segments_) {
    first += seg.intervals + 1;
    if (seg.z1_m == k_h_ref_m) {
      u_ref = nodes[first - 1][k_u];
      v_ref = nodes[first - 1][k_v];
    }
  }
  if (first != nodes.size()) {
    throw std::logic_error("us76: the node table does not match the grid layout");
  }
  const double c = (k_h_ref_n_m3 - v_ref) / u_ref;
  first = 0;
  for (Segment& seg : segments_) {
    fill_segment(seg, nodes.subspan(first, seg.intervals + 1), c);
    first += seg.intervals + 1;
  }
}

void Us76Atmosphere::fill_segment(Segment& seg, std::span<const NodeState> nodes, double c) {
  const double z_branch = 0.5 * (seg.z0_m + seg.z1_m);
  seg.ln_n.resize(nodes.size());
  seg.dln_n_dz.resize(nodes.size());
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    const double z = seg.z0_m + static_cast<double>(k) * seg.h_m;
    const State slope = derivatives(z, nodes[k], z_branch);
    for (std::size_t i = 0; i <= k_he; ++i) {
      seg.ln_n[k][i] = nodes[k][i];
      seg.dln_n_dz[k][i] = slope[i];
    }
    if (seg.has_hydrogen) {
      const double n_h = c * nodes[k][k_u] + nodes[k][k_v];
      seg.ln_n[k][k_h] = std::log(n_h);
      seg.dln_n_dz[k][k_h] = (c * slope[k_u] + slope[k_v]) / n_h;
    } else {
      seg.ln_n[k][k_h] = -std::numeric_limits<double>::infinity();
      seg.dln_n_dz[k][k_h] = 0.0;
    }
  }
}

std::string Us76Atmosphere::node_states_source(std::span<const NodeState> nodes) {
  std::string out =
      "// The US76 upper-atmosphere node states (ln n of N2, O, O2, Ar, He; the hydrogen\n"
      "// variables u, v) at every node of the default grid, as integrated by\n"
      "// Us76Atmosphere::integrate_node_states(1.0). Generated by `us76_node_table`\n"
      "// (tools/us76_node_table.cpp); checked against the integration by\n"
      "// tests/unit/env/us76_node_table_test.cpp. Do not edit.\n";
  for (const NodeState& n : nodes) {
    out += "{";
    for (std::size_t i = 0; i < n.size(); ++i) {
      out += fmt::format("{}{:a}", i ? ", " : "", n[i]);
    }
    out += "},\n";
  }
  return out;
}

Us76NumberDensities Us76Atmosphere::interpolate_ln_n(double alt_m) const {
  std::call_once(upper_grid_once_, [this] {
    build_upper_grid();
    upper_grid_built_.store(true);
  });
  // At most ten segments: a linear scan is as fast as a binary search. A boundary belongs to
  // the segment above it (so hydrogen exists from 150 km on, as in table VIII).
  std::size_t e = 0;
  while (e + 1 < segments_.size() && alt_m >= segments_[e].z1_m) {
    ++e;
  }
  const Segment& seg = segments_[e];
  const double t = (alt_m - seg.z0_m) / seg.h_m;
  const std::size_t k =
      std::min(seg.intervals - 1, static_cast<std::size_t>(std::max(0.0, std::floor(t))));
  const double theta = t - static_cast<double>(k);
  Us76NumberDensities ln_n{};
  for (std::size_t i = 0; i < k_us76_species_count; ++i) {
    if (i == k_h && !seg.has_hydrogen) {
      ln_n[i] = -std::numeric_limits<double>::infinity();
      continue;
    }
    ln_n[i] = hermite(theta, seg.ln_n[k][i], seg.h_m * seg.dln_n_dz[k][i], seg.ln_n[k + 1][i],
                      seg.h_m * seg.dln_n_dz[k + 1][i]);
  }
  return ln_n;
}

Us76NumberDensities Us76Atmosphere::number_densities(double alt_m) const {
  if (!(alt_m >= k_z7_m && alt_m <= k_max_altitude_m)) {
    throw OutOfRange("us76 (number densities)", alt_m, k_z7_m, k_max_altitude_m);
  }
  Us76NumberDensities n = interpolate_ln_n(alt_m);
  for (double& v : n) {
    v = std::exp(v);
  }
  return n;
}

AtmosphereSample Us76Atmosphere::do_at(double alt_geometric_m) const {
  return alt_geometric_m < k_z7_m ? lower(alt_geometric_m) : upper(alt_geometric_m);
}

AtmosphereSample Us76Atmosphere::lower(double alt_geometric_m) const {
  const double h = geopotential_altitude_m(alt_geometric_m);
  std::size_t b = 0;
  while (b + 1 < layers_.size() && h >= layers_[b + 1].h_base_m) {
    ++b;
  }
  const Layer& layer = layers_[b];
  const double t_m = layer.t_m_base_k + layer.lapse_k_m * (h - layer.h_base_m);
  const double p =
      layer.lapse_k_m != 0.0
          ? layer.p_base_pa * std::pow(layer.t_m_base_k / t_m, layer.pressure_exponent)
          : layer.p_base_pa * std::exp(-us76::k_g0_m_s2 * us76::k_m0 * (h - layer.h_base_m) /
                                       (us76::k_r_star * layer.t_m_base_k));
  double ratio = 1.0;
  if (alt_geometric_m > k_ratio_z0_m) {
    const double x = (alt_geometric_m - k_ratio_z0_m) / k_ratio_dz_m;
    const std::size_t j = std::min<std::size_t>(static_cast<std::size_t>(x), 11);
    const double w = x - static_cast<double>(j);
    ratio = k_molecular_weight_ratio[j] +
            w * (k_molecular_weight_ratio[j + 1] - k_molecular_weight_ratio[j]);
  }
  return {t_m * ratio, p, p * us76::k_m0 / (us76::k_r_star * t_m),
          ideal_gas_speed_of_sound_m_s(t_m, us76::k_m0), us76::k_m0 * ratio};
}

AtmosphereSample Us76Atmosphere::upper(double alt_geometric_m) const {
  const Us76NumberDensities ln_n = interpolate_ln_n(alt_geometric_m);
  double total = 0.0;
  double mass = 0.0;  // sum n_i M_i [kg/kmol/m^3]
  for (std::size_t i = 0; i < k_us76_species_count; ++i) {
    const double n = std::exp(ln_n[i]);
    total += n;
    mass += n * k_molecular_weight[i];
  }
  const double t_k = upper_temperature(alt_geometric_m, alt_geometric_m).t_k;
  return {t_k, total * us76::k_boltzmann * t_k, mass / us76::k_avogadro, k_nan, mass / total};
}

}  // namespace simspace::env
