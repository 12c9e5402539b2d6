#pragma once
/// The U.S. Standard Atmosphere, 1976 (NOAA-S/T 76-1562, NASA-TM-X-74335), complete from -5 km
/// to 1000 km geometric altitude. Equation numbers below are those of the standard.

#include <array>
#include <atomic>
#include <cstddef>
#include <mutex>
#include <span>
#include <string>
#include <vector>

#include "simspace/env/atmosphere.hpp"

namespace simspace::env {

/// The gas species whose number densities the standard gives above 86 km (its table VIII).
enum class Us76Species : std::size_t { N2 = 0, O, O2, Ar, He, H };
inline constexpr std::size_t k_us76_species_count = 6;

/// Number densities [1/m^3], indexed by Us76Species.
using Us76NumberDensities = std::array<double, k_us76_species_count>;

/// The U.S. Standard Atmosphere, 1976.
///
/// Below 86 km (Z7): geopotential altitude H = r0 Z / (r0 + Z) (Gamma = 1), the seven layers
/// of linear molecular-scale temperature T_M(H) (table 4), hydrostatic pressure in each layer,
/// density rho = p M0 / (R* T_M), kinetic temperature T = T_M (M/M0) with the M/M0 ratio of
/// table 8 between 80 and 86 km (linear between its 0.5 km rows), speed of sound
/// sqrt(gamma R* T_M / M0).
///
/// From 86 to 1000 km: the kinetic temperature T(Z) in four segments (table 5: isothermal
/// 86-91 km, elliptical 91-110 km, linear 110-120 km at 12 K/km, exponential 120-1000 km with
/// T_inf = 1000 K and lambda = 0.01875 /km), the number densities of N2 (hydrostatic with
/// M = M0 up to 100 km and M(N2) above), of O, O2, Ar and He (the diffusion equation with the
/// function f of eq. 36 -- molecular diffusion D_i = a_i (T/273.15)^b_i / N, eddy diffusion
/// K(Z), thermal diffusion alpha_i -- and the flux term of eq. 37 with the Q, U, W and q, u, w
/// constants of table 7) and of H from 150 km (diffusive equilibrium with the escape flux
/// phi = 7.2e11 /(m^2 s), n(H) = 8e10 /m^3 at 500 km). Then p = N k T, rho = sum(n_i M_i)/N_A
/// and M = rho N_A / N. The standard defines no speed of sound above 86 km: NaN there.
///
/// The number-density equations are integrated once, in the constructor, with the classical
/// fourth-order Runge-Kutta method on a grid whose nodes include every altitude where an
/// ingredient of the equations changes form (91, 95, 97, 100, 110, 115, 120, 150, 500 km);
/// ln(n_i) and its exact derivative are stored at the nodes and a lookup interpolates them with
/// cubic Hermite polynomials: an evaluation costs a few exponentials and no integration.
class Us76Atmosphere final : public Atmosphere {
 public:
  /// Construction options.
  struct Options {
    /// Return vacuum (zero density and pressure, NaN temperature and sound speed) above
    /// 1000 km instead of throwing OutOfRange: for trajectories that reach orbit.
    bool vacuum_above_top = false;
    /// Multiplies every node spacing of the number-density grid (default spacings: 250 m
    /// below 150 km, 2 km above, 8 Runge-Kutta steps per node interval). Values < 1 refine the
    /// grid (convergence tests); must be in (0, 4].
    double grid_scale = 1.0;
    /// Integrate the default grid's number densities instead of reading the precomputed node
    /// states (precomputed_node_states; the two agree: tests/unit/env/us76_node_table_test.cpp).
    bool integrate_upper_grid = false;
  };

  /// The state of the number-density equations at one grid node: ln n of N2, O, O2, Ar and
  /// He [ln(1/m^3)], and the hydrogen variables u and v (n_H = c u + v).
  using NodeState = std::array<double, 7>;
  /// The node states of the grid with `grid_scale`, integrated (fourth-order Runge-Kutta, 8
  /// steps per node interval) from 86 km; each segment's nodes in turn, its first node repeating
  /// the previous segment's last.
  static std::vector<NodeState> integrate_node_states(double grid_scale);
  /// integrate_node_states(1.0), as computed once and stored in the source
  /// (us76_node_states.inc): a flight above 86 km reads the grid instead of integrating it.
  static std::span<const NodeState> precomputed_node_states();
  /// The text of us76_node_states.inc for `nodes` (hexadecimal floating point: exact).
  static std::string node_states_source(std::span<const NodeState> nodes);

  static constexpr double k_min_altitude_m = -5000.0;   ///< bottom of the standard's tables [m]
  static constexpr double k_max_altitude_m = 1.0e6;     ///< top of the standard [m]
  static constexpr double k_z7_m = 86000.0;             ///< base of the upper model, Z7 [m]
  static constexpr double k_sound_speed_top_m = 86000;  ///< speed of sound defined up to here [m]

  /// The standard with default options (throws above 1000 km).
  Us76Atmosphere();
  /// Throws InputError (key "us76.grid_scale") for a grid_scale outside (0, 4].
  explicit Us76Atmosphere(Options options);

  std::string_view name() const override { return "us76"; }

  /// Number densities [1/m^3] of N2, O, O2, Ar, He and H at geometric altitude `alt_m` in
  /// [86, 1000] km (H is 0 below 150 km, as in the standard's table VIII).
  /// Throws OutOfRange outside [86, 1000] km.
  Us76NumberDensities number_densities(double alt_m) const;

  /// Whether the upper grid (86-1000 km) has been built: it is, on the first evaluation above
  /// 86 km (number_densities or at()).
  bool upper_grid_built() const noexcept { return upper_grid_built_.load(); }

  /// Geopotential altitude H [m'] of geometric altitude Z [m]: H = r0 Z / (r0 + Z).
  static double geopotential_altitude_m(double alt_geometric_m);

  /// Acceleration of gravity of the standard [m/s^2]: g = g0 (r0 / (r0 + Z))^2.
  static double gravity_m_s2(double alt_geometric_m);

 private:
  /// One layer of the lower atmosphere (table 4), with its base values.
  struct Layer {
    double h_base_m;           // geopotential base H_b [m']
    double t_m_base_k;         // molecular-scale temperature at the base T_Mb [K]
    double lapse_k_m;          // L_Mb [K/m']
    double p_base_pa;          // pressure at the base P_b [Pa]
    double pressure_exponent;  // g0 M0 / (R* L_Mb), or 0 for an isothermal layer
  };

  /// A stretch of the upper atmosphere on which every ingredient of the number-density
  /// equations keeps one analytic form; uniform nodes from z0_m with spacing h_m.
  struct Segment {
    double z0_m;
    double z1_m;
    double h_m;
    std::size_t intervals;
    bool has_hydrogen;
    std::vector<Us76NumberDensities> ln_n;      // ln(n_i) at the nodes
    std::vector<Us76NumberDensities> dln_n_dz;  // d ln(n_i) / dZ at the nodes [1/m]
  };

  AtmosphereSample do_at(double alt_geometric_m) const override;
  AtmosphereSample lower(double alt_geometric_m) const;
  AtmosphereSample upper(double alt_geometric_m) const;
  Us76NumberDensities interpolate_ln_n(double alt_m) const;
  void build_layers();
  /// Fills segments_ from the node states (precomputed, or integrated with grid_scale_).
  void build_upper_grid() const;
  /// The segments of the grid with `grid_scale`, without their node values.
  static std::vector<Segment> segment_layout(double grid_scale);
  /// Writes ln n and d ln n / dZ at the nodes of `seg` from their states (hydrogen constant c).
  static void fill_segment(Segment& seg, std::span<const NodeState> nodes, double c);

  std::array<Layer, 7> layers_{};
  double grid_scale_ = 1.0;
  bool integrate_upper_grid_ = false;
  // The upper grid is built on the first evaluation above 86 km, once, thread-safely
  // (std::call_once): a flight that stays below never pays for it (75 % of `simspace check`
  // of a low-altitude mission). The model stays immutable to its users.
  mutable std::once_flag upper_grid_once_;
  mutable std::atomic<bool> upper_grid_built_{false};
  mutable std::vector<Segment> segments_;
};

}  // namespace simspace::env
