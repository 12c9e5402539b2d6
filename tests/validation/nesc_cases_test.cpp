// The NESC atmospheric check-cases 1, 2, 3, 6, 7 and 9 (NASA/TM-2015-218675), run from the
// mission files in examples/nesc/ and compared every second over 0-30 s with every reference
// tool in shared/validation/nesc/Atmos_NN_*/.
//
// Criterion: at every comparison time our value lies within [min - margin, max + margin] of the
// tools' values. The spread of the tools is the accuracy a correct simulation reaches; the
// margin only covers what the spread cannot: instants where the tools agree closer than the
// differences that legitimately remain between correct implementations (the atmosphere model's
// own rounding, the tools' printed precision, the integration error of the examples' dopri5
// at 1e-12, no larger than rk4 at 0.01 s). Each margin is stated below with its reason. The
// test prints, per case and column, the worst ratio |ours - mean of tools| / max(spread,
// margin) and the worst excess beyond the band in margins.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "nesc_reference.hpp"
#include "simspace/core/constants.hpp"
#include "simspace/core/units.hpp"
#include "simspace/io/mission_loader.hpp"
#include "simspace/sim/run.hpp"
#include "simspace_testing.hpp"

namespace simspace {
namespace {

namespace fs = std::filesystem;
using testing::NescCase;

// ---- Margins (in the NESC columns' units) ---------------------------------------------------
//
// Two parts. A floor per column for what the tools print and the integration leaves (below),
// and, for every column that the air's density reaches, an allowance for the tools' different
// US 1976 densities:
//
/// Relative spread of the tools' US76 densities [-]: at sea level they print 2.3768899e-3 to
/// 2.3769000e-3 slug/ft^3 (4.2e-6 relative; ours is the standard's p0 M0 / (R* T0) =
/// 2.37689077e-3, inside); at 30,000 ft the three tools that evaluate the standard's equations
/// span 1.5e-6 (sim_01 and sim_02 sit 5e-4 and 2e-4 above). Drag and aerodynamic damping are
/// proportional to density, and over 30 s they change a state by less than its own largest
/// magnitude, so a density difference of this size moves a column by at most about this
/// fraction of its largest magnitude. It applies to Mach and dynamic pressure in every case
/// (the speed of sound differs likewise: ours 1116.45048 ft/s at sea level as sim_03, the
/// others 1116.4492-1116.4500) and to every column of the cases with aerodynamic forces.
/// Observed need: up to 1.5e-6 (case 3 yaw; case 9 altitude 3.5e-7). Case 9 sits 0.9 ppm of
/// drag beyond sim_04, the edge tool: 0.7 ppm of it is that tool's density above the
/// standard's, 0.2 ppm its rounded reference area (pi/16 ft^2); docs/nesc-case9.md.
constexpr double k_density_rel = 4e-6;

/// Altitude [ft]: 1e-3 ft (0.3 mm). The tools print 9-12 significant digits (1e-4 ft or
/// better at 30,000 ft) and the integration (dopri5 at 1e-12, as rk4 at 0.01 s) is accurate to
/// ~1e-9 ft here.
constexpr double k_altitude_margin_ft = 1e-3;
/// Latitude and longitude [deg]: 1e-9 deg (0.1 mm on the ground), ten units of the last digit
/// the tools print of the ~5e-5 deg longitude drift of the dropped cases.
constexpr double k_angle_position_margin_deg = 1e-9;
/// Earth-relative velocity [ft/s]: 1e-4 ft/s, ten units of the last digit that sim_02 prints
/// of ~1000 ft/s velocities (7 significant digits).
constexpr double k_velocity_margin_ft_s = 1e-4;
/// Euler angles [deg]: 1e-6 deg, about ten units of the last printed digit of the slowest
/// angles (the sphere's -0.1254 deg roll drift, printed to ~1e-10 deg by most tools and to
/// 1e-9 deg by sim_02). Case 2 (torque-free tumbling) needs 1.3e-9 deg.
constexpr double k_euler_margin_deg = 1e-6;
/// Body rates relative to inertial space [deg/s]: 1e-6 deg/s, as the Euler angles.
constexpr double k_rate_margin_deg_s = 1e-6;
/// Mach [-] and dynamic pressure [lbf/ft^2]: no floor beyond the density allowance (both are
/// printed to 9 or more significant digits).
constexpr double k_air_data_margin = 0.0;

// ---- Cases and columns -----------------------------------------------------------------------

struct NescColumn {
  const char* nesc;  ///< NESC column name
  const char* ours;  ///< sim::Trajectory column
  double scale;      ///< NESC value per unit of ours (ours in SI)
  double margin;     ///< floor of the allowance beyond the tools' spread, NESC units
  bool wrap;         ///< an angle compared modulo 360 deg
  bool air_data;     ///< computed from the atmosphere in every case (Mach, qbar)
};

constexpr double k_per_ft = 1.0 / units::k_ft_m;
constexpr double k_per_psf = 1.0 / units::k_psf_pa;
constexpr double k_deg_per_rad = 1.0 / constants::k_deg;

constexpr std::array<NescColumn, 14> k_columns{{
    {"altitudeMsl_ft", "altitude", k_per_ft, k_altitude_margin_ft, false, false},
    {"latitude_deg", "latitude", k_deg_per_rad, k_angle_position_margin_deg, false, false},
    {"longitude_deg", "longitude", k_deg_per_rad, k_angle_position_margin_deg, true, false},
    {"feVelocity_ft_s_X", "v_north", k_per_ft, k_velocity_margin_ft_s, false, false},
    {"feVelocity_ft_s_Y", "v_east", k_per_ft, k_velocity_margin_ft_s, false, false},
    {"feVelocity_ft_s_Z", "v_down", k_per_ft, k_velocity_margin_ft_s, false, false},
    {"eulerAngle_deg_Yaw", "yaw_ned", k_deg_per_rad, k_euler_margin_deg, true, false},
    {"eulerAngle_deg_Pitch", "pitch_ned", k_deg_per_rad, k_euler_margin_deg, false, false},
    {"eulerAngle_deg_Roll", "roll_ned", k_deg_per_rad, k_euler_margin_deg, true, false},
    {"bodyAngularRateWrtEi_deg_s_Roll", "p", k_deg_per_rad, k_rate_margin_deg_s, false, false},
    {"bodyAngularRateWrtEi_deg_s_Pitch", "q", k_deg_per_rad, k_rate_margin_deg_s, false, false},
    {"bodyAngularRateWrtEi_deg_s_Yaw", "r", k_deg_per_rad, k_rate_margin_deg_s, false, false},
    {"mach", "mach", 1.0, k_air_data_margin, false, true},
    {"dynamicPressure_lbf_ft2", "qbar", k_per_psf, k_air_data_margin, false, true},
}};

struct NescScenario {
  const char* mission;      ///< file in examples/nesc
  const char* reference;    ///< folder in validation/nesc
  bool aerodynamic_forces;  ///< the vehicle flies with drag or damping (density matters)
};

/// Mean of the tools that have `column` at time index k (NaN if none).
double tools_mean(const NescCase& ref, const std::string& column, std::size_t k) {
  double sum = 0.0;
  int n = 0;
  for (const auto& sim : ref.simulations) {
    const auto it = sim.columns.find(column);
    if (it != sim.columns.end() && std::isfinite(it->second[k])) {
      sum += it->second[k];
      ++n;
    }
  }
  return n > 0 ? sum / n : std::nan("");
}

/// The allowance of `col` in `scenario`: its floor, plus the density allowance of a column the
/// air reaches, relative to the column's largest magnitude (tools' mean) over the case.
double margin_of(const NescColumn& col, const NescScenario& scenario, const NescCase& ref) {
  if (!col.air_data && !scenario.aerodynamic_forces) return col.margin;
  double largest = 0.0;
  for (std::size_t k = 0; k < ref.times_s.size(); ++k) {
    const double mean = tools_mean(ref, col.nesc, k);
    if (std::isfinite(mean)) largest = std::max(largest, std::abs(mean));
  }
  return col.margin + k_density_rel * largest;
}

class NescCaseTest : public ::testing::TestWithParam<NescScenario> {};

TEST_P(NescCaseTest, EveryColumnWithinTheToolsSpread) {
  const NescScenario& scenario = GetParam();
  const fs::path ref_dir = testing::validation_dir() / "nesc" / scenario.reference;
  SIMSPACE_REQUIRE_VALIDATION_FILE(ref_dir);
  const fs::path mission_file = testing::source_dir() / "examples/nesc" / scenario.mission;

  const auto mission = io::load_mission(mission_file);
  const sim::FlightModel model(mission);
  const sim::RunResult run = sim::run_mission(model);
  ASSERT_EQ(run.reason, sim::StopReason::completed) << run.message;

  std::vector<double> times;
  for (int s = 0; s <= 30; ++s) times.push_back(s);
  const NescCase ref = testing::load_nesc_case(ref_dir, times);
  ASSERT_FALSE(ref.simulations.empty());

  // Our rows at the whole seconds (the output grid is every 1 s plus event instants).
  const std::vector<double> t = run.trajectory.column("t");
  std::vector<std::size_t> rows;
  for (double ts : times) {
    std::size_t found = t.size();
    for (std::size_t i = 0; i < t.size(); ++i) {
      if (std::abs(t[i] - ts) < 1e-6) {
        found = i;
        break;
      }
    }
    ASSERT_LT(found, t.size()) << "no output row at t = " << ts << " s";
    rows.push_back(found);
  }

  std::printf("\n%s (%zu tools)\n", scenario.reference, ref.simulations.size());
  std::printf("  %-34s %5s %11s %11s %10s %7s  %s\n", "column", "tools", "worst ratio", "excess",
              "margin", "at t[s]", "ours / [min, max] at the worst time");
  int compared = 0;
  for (const NescColumn& col : k_columns) {
    const std::vector<double> all = run.trajectory.column(col.ours);
    std::vector<double> ours;
    for (std::size_t k = 0; k < rows.size(); ++k) {
      double v = all[rows[k]] * col.scale;
      if (col.wrap) {
        // Compare angles modulo 360 deg: bring ours next to the tools' mean.
        const double mean = tools_mean(ref, col.nesc, k);
        if (std::isfinite(mean)) v = mean + testing::wrap_deg(v - mean);
      }
      ours.push_back(v);
    }
    const double margin = margin_of(col, scenario, ref);
    const testing::ColumnComparison cmp = testing::compare_column(ref, col.nesc, ours, margin);
    if (cmp.tools == 0) continue;
    ++compared;
    std::printf("  %-34s %5d %11.4g %11.4g %10.3g %7.1f  %.12g / [%.12g, %.12g]\n", col.nesc,
                cmp.tools, cmp.worst_ratio, cmp.worst_excess, margin, cmp.worst_time_s,
                cmp.ours_at_worst, cmp.min_at_worst, cmp.max_at_worst);
    EXPECT_TRUE(cmp.within) << scenario.reference << " " << col.nesc
                            << ": at t = " << cmp.worst_time_s << " s ours " << cmp.ours_at_worst
                            << " is outside [" << cmp.min_at_worst << ", " << cmp.max_at_worst
                            << "] by " << cmp.worst_excess << " margins of " << margin;
  }
  // Every case has at least the position and velocity columns.
  EXPECT_GE(compared, 6);
}

INSTANTIATE_TEST_SUITE_P(
    Nesc, NescCaseTest,
    ::testing::Values(
        NescScenario{"atmos_01_dropped_sphere.yaml", "Atmos_01_DroppedSphere", false},
        NescScenario{"atmos_02_tumbling_brick.yaml", "Atmos_02_TumblingBrickNoDamping", false},
        NescScenario{"atmos_03_tumbling_brick_damping.yaml", "Atmos_03_TumblingBrickDamping", true},
        NescScenario{"atmos_06_dropped_sphere_drag.yaml", "Atmos_06_DroppedSphereEllipsoidalNoWind",
                     true},
        NescScenario{"atmos_07_dropped_sphere_wind.yaml", "Atmos_07_DroppedSphereSteadyWind", true},
        NescScenario{"atmos_09_eastward_cannonball.yaml", "Atmos_09_EastwardCannonball", true}),
    [](const ::testing::TestParamInfo<NescScenario>& param_info) {
      return std::string(param_info.param.reference).substr(0, 8);
    });

}  // namespace
}  // namespace simspace
