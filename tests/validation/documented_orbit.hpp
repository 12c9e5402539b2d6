#pragma once
/// Regression values of the example missions' final orbits: the figures docs/examples.md states
/// for a mission, as this code computes them (not a reference produced by others). They guard
/// the flight core against slips that keep the vehicle in orbit.

#include <gtest/gtest.h>

#include <cstdio>

#include "simspace/core/constants.hpp"
#include "simspace/sim/run.hpp"
#include "simspace/sim/trajectory.hpp"

namespace simspace::testing {

/// A documented final orbit [km, km, deg].
struct DocumentedOrbit {
  double perigee_km, apogee_km, inclination_deg;
};

/// Perigee and apogee [km]: the documented figures are rounded to 0.1 km; 0.5 km leaves room
/// for the rounding of another compiler or libm, which an ascent amplifies (1 m/s at injection
/// is ~3.5 km of apogee: 0.5 km is ~0.15 m/s), and stays below the smallest slip the examples'
/// tests must catch (jet damping halved or doubled: 1.5 km on the SLV-3 apogee).
inline constexpr double k_orbit_regression_km = 0.5;
/// Inclination [deg]: documented to 0.01 deg.
inline constexpr double k_inclination_regression_deg = 0.01;

/// Expects the last event of `r` (the injection) to have the documented orbit.
inline void expect_documented_orbit(const sim::RunResult& r, const DocumentedOrbit& doc,
                                    const char* label) {
  ASSERT_EQ(r.reason, sim::StopReason::completed) << label << ": " << r.message;
  const auto& row = r.events.back().sample;
  const double perigee_km = row.at(sim::column_index("perigee_altitude")) / 1e3;
  const double apogee_km = row.at(sim::column_index("apogee_altitude")) / 1e3;
  const double inclination_rad = row.at(sim::column_index("orbit_i"));
  constexpr double k_deg = constants::k_deg;
  std::printf("%s: %.2f x %.2f km, %.3f deg (documented %.1f x %.1f km, %.2f deg)\n", label,
              perigee_km, apogee_km, inclination_rad / k_deg, doc.perigee_km, doc.apogee_km,
              doc.inclination_deg);
  EXPECT_NEAR(perigee_km, doc.perigee_km, k_orbit_regression_km) << label;
  EXPECT_NEAR(apogee_km, doc.apogee_km, k_orbit_regression_km) << label;
  EXPECT_NEAR(inclination_rad, doc.inclination_deg * k_deg, k_inclination_regression_deg * k_deg)
      << label;
}

}  // namespace simspace::testing
