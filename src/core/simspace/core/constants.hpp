#pragma once
/// Physical constants, each with its source. SI units throughout.

namespace simspace::constants {

// ---- Mathematics ---------------------------------------------------------------------------
inline constexpr double k_pi = 3.14159265358979323846;
inline constexpr double k_two_pi = 2.0 * k_pi;
inline constexpr double k_deg = k_pi / 180.0;  ///< one degree in radians

// ---- Standard gravity ----------------------------------------------------------------------
/// Standard acceleration of gravity [m/s^2] (CGPM 1901; also US76 g0).
inline constexpr double k_g0_m_s2 = 9.80665;

// ---- WGS-84 (NIMA TR8350.2, 3rd ed., 2000, tables 3.1-3.3) ---------------------------------
namespace wgs84 {
inline constexpr double k_a_m = 6378137.0;            ///< semi-major axis [m]
inline constexpr double k_inv_f = 298.257223563;      ///< inverse flattening [-]
inline constexpr double k_f = 1.0 / k_inv_f;          ///< flattening [-]
inline constexpr double k_b_m = k_a_m * (1.0 - k_f);  ///< semi-minor axis [m]
inline constexpr double k_e2 = k_f * (2.0 - k_f);     ///< first eccentricity squared
inline constexpr double k_omega_rad_s = 7.292115e-5;  ///< earth rotation rate [rad/s]
inline constexpr double k_gm_m3_s2 = 3.986004418e14;  ///< GM incl. atmosphere [m^3/s^2]
/// Unnormalised zonal coefficients J2..J4. J2 = -sqrt(5) C20bar of the WGS 84 ellipsoid's
/// normal gravity field (C20bar = -0.484166774985e-3, NIMA TR8350.2), the value of the NESC
/// check-cases (NASA/TM-2015-218675); EGM96's C20bar would give 1.0826267e-3. J3 and J4 are
/// those of the SGP4 "wgs84" constant set (Vallado et al., AIAA 2006-6753), which pairs them with
/// J2 = 1.08262998905e-3: the 1.6e-7 relative difference in J2 is below any effect here.
inline constexpr double k_j2 = 1.08262982e-3;
inline constexpr double k_j3 = -2.53215306e-6;
inline constexpr double k_j4 = -1.61098761e-6;
}  // namespace wgs84

/// Mean earth radius for spherical models [m] (IUGG mean radius R1).
inline constexpr double k_earth_mean_radius_m = 6371008.8;

// ---- U.S. Standard Atmosphere 1976 (NOAA-S/T 76-1562) --------------------------------------
namespace us76 {
inline constexpr double k_r_star = 8.31432e3;      ///< universal gas constant [J/(kmol K)]
inline constexpr double k_m0 = 28.9644;            ///< sea-level mean molecular weight [kg/kmol]
inline constexpr double k_r0_m = 6356766.0;        ///< effective earth radius for geopotential [m]
inline constexpr double k_g0_m_s2 = 9.80665;       ///< g0 [m/s^2]
inline constexpr double k_p0_pa = 101325.0;        ///< sea-level pressure [Pa]
inline constexpr double k_t0_k = 288.15;           ///< sea-level temperature [K]
inline constexpr double k_gamma = 1.40;            ///< ratio of specific heats of air
inline constexpr double k_avogadro = 6.022169e26;  ///< Avogadro constant [1/kmol] (US76 value)
inline constexpr double k_boltzmann = 1.380622e-23;  ///< Boltzmann constant [J/K] (US76 value)
}  // namespace us76

}  // namespace simspace::constants
