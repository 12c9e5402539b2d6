#pragma once
/// The two-stage HSTE sizing problem shared by the level-1 sizing and the level-2 staging-with-
/// losses tests: 1,000 kg to a 200 km circular orbit over a 6371 km sphere.

#include <cmath>

#include "simspace/core/constants.hpp"
#include "simspace/hste/hste_sizing.hpp"

namespace simspace::hste::testing {

/// Stages {Isp vacuum [s], Isp sea level [s], structural ratio, thrust/weight, reference area
/// [m^2], CD} (SizingStage); vertical rise 10 s, pitch-over 10 s at 2 deg, discrete search from
/// 9.5 km/s in 256 m/s steps down to 2 m/s.
inline SizingProblem two_stage_sizing_problem() {
  SizingProblem p;
  p.payload_kg = 1000.0;
  p.stages = {{300.0, 270.0, 0.09, 1.7, 3.0, 0.3}, {340.0, 300.0, 0.10, 0.9, 3.0, 0.3}};
  p.profile.vertical_rise_s = 10.0;
  p.profile.pitch_over_s = 10.0;
  p.profile.pitch_over_alpha_rad = 2.0 * constants::k_deg;
  const double r = 6371.0e3 + 200.0e3;
  p.target = {std::sqrt(constants::k_g0_m_s2 * 6371.0e3 * 6371.0e3 / r), 200.0e3, 0.0};
  p.initial_ideal_velocity_m_s = 9500.0;
  p.initial_step_m_s = 256.0;
  p.min_step_m_s = 2.0;
  return p;
}

}  // namespace simspace::hste::testing
