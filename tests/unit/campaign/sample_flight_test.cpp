#include "simspace/campaign/sample_flight.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "campaign_testing.hpp"
#include "simspace/campaign/campaign_loader.hpp"
#include "simspace/io/mission_loader.hpp"
#include "simspace/montecarlo/statistics.hpp"
#include "simspace/sim/flight_model.hpp"
#include "simspace/sim/run.hpp"

namespace simspace::campaign {
namespace {

using testing::campaign_head;
using testing::write_campaign;

TEST(SampleFlight, WithEveryDispersionZeroEverySampleIsTheNominalRun) {
  const Campaign c = load_campaign(write_campaign(
      "zero.yaml", campaign_head(6) +
                       "dispersions:\n"
                       "  - {key: \"vehicle.items[0].mass\", normal: {sd: 0 kg}}\n"
                       "  - {key: launch.azimuth, uniform: {min: 0 deg, max: 0 deg}}\n"
                       "  - {key: \"phases[1].guidance.pitch_kick.angle\","
                       " truncated_normal: {sd: 0 deg, min: -1 deg, max: 1 deg}}\n"
                       "outputs:\n"
                       "  - {name: perigee, column: perigee_altitude}\n"
                       "  - {name: apogee, column: apogee_altitude}\n"
                       "  - {name: max_qbar, column: qbar, path: max}\n"));
  // The nominal run flown by simspace run's path: the mission built from the tree and flown
  // with default options (every row whole).
  const sim::RunResult nominal =
      sim::run_mission(sim::FlightModel(io::build_mission(c.mission_tree)));
  const std::vector<double>& last = nominal.trajectory.rows.back();
  SampleFlight flight(c);
  for (std::uint64_t i = 0; i < c.samples; ++i) {
    const SampleRecord r = flight.fly(i);
    EXPECT_EQ(r.status, SampleStatus::ok);
    EXPECT_EQ(r.outputs, c.nominal_outputs) << "sample " << i;
    EXPECT_EQ(r.outputs[0], last[sim::column_index("perigee_altitude")]);
    EXPECT_EQ(r.outputs[1], last[sim::column_index("apogee_altitude")]);
  }
}

TEST(SampleFlight, AFailedOrOutOfLimitSampleIsRecordedWithItsStatus) {
  // A payload mass of 40 kg - 50 kg the mission refuses; a perigee limit no flight meets.
  const Campaign c = load_campaign(write_campaign(
      "failing.yaml", campaign_head(2) +
                          "dispersions:\n"
                          "  - {key: \"vehicle.items[0].mass\", uniform: {min: -50 kg, max: 0 kg}}\n"
                          "outputs:\n  - {name: perigee, column: perigee_altitude, at_least: 5000 km}\n"));
  SampleFlight flight(c);
  const SampleRecord refused = flight.fly_offsets(0, std::vector<double>{-50.0});
  EXPECT_EQ(refused.status, SampleStatus::failed);
  EXPECT_FALSE(refused.message.empty());
  EXPECT_TRUE(std::isnan(refused.outputs[0]));
  const SampleRecord low = flight.fly_offsets(1, std::vector<double>{0.0});
  EXPECT_EQ(low.status, SampleStatus::limit_violated);
  EXPECT_EQ(low.outputs[0], c.nominal_outputs[0]);
  // The next sample after a refused one flies as if nothing had happened.
  EXPECT_EQ(flight.fly_offsets(2, std::vector<double>{0.0}).outputs, low.outputs);
}

TEST(SampleFlight, ALinearEffectGivesTheExpectedStandardDeviation) {
  // The payload mass dispersed by sd 2 kg; the burnout speed changes by dv/dm per kg, found by
  // a central difference of +-2 kg. For a linear effect sd(v) = |dv/dm| sd(m) over the same
  // samples; what is left is the curvature of v(m) over +-3 sd and the integrator's
  // tolerance (1e-6 on a 7.8 km/s state), bounded here by 2 % (measured: dv/dm = -18.38
  // m/s/kg, sd(v) 40.50 m/s against 40.37 m/s, 0.3 %).
  constexpr double k_sd_kg = 2.0;
  constexpr int k_samples = 120;
  const Campaign c = load_campaign(write_campaign(
      "linear.yaml", campaign_head(k_samples) +
                         "dispersions:\n"
                         "  - {key: \"vehicle.items[0].mass\", normal: {sd: 2 kg}}\n"
                         "outputs:\n  - {name: speed, column: v_inertial}\n"));
  SampleFlight flight(c);
  const std::vector<double> plus{k_sd_kg};
  const std::vector<double> minus{-k_sd_kg};
  const double slope = (flight.fly_offsets(0, plus).outputs[0] - flight.fly_offsets(0, minus).outputs[0]) /
                       (2.0 * k_sd_kg);
  std::vector<double> mass;
  std::vector<double> speed;
  for (std::uint64_t i = 0; i < c.samples; ++i) {
    const SampleRecord r = flight.fly(i);
    mass.push_back(r.inputs[0]);
    speed.push_back(r.outputs[0]);
  }
  const montecarlo::Summary sm = montecarlo::summarise(mass);
  const montecarlo::Summary sv = montecarlo::summarise(speed);
  EXPECT_LT(slope, 0.0);  // a heavier payload burns out slower
  constexpr double k_linearity_tol = 0.02;
  EXPECT_NEAR(sv.sd, std::abs(slope) * sm.sd, k_linearity_tol * std::abs(slope) * sm.sd);
  // The sampled sd of the input against the file's: its standard error sd / sqrt(2 (n - 1)),
  // four of them (26 % at n = 120), so also the expected sd(v) = |dv/dm| x 2 kg holds within it.
  const double se = k_sd_kg / std::sqrt(2.0 * (k_samples - 1));
  EXPECT_NEAR(sm.sd, k_sd_kg, 4.0 * se);
  EXPECT_NEAR(sv.sd, std::abs(slope) * k_sd_kg, 4.0 * se * std::abs(slope) + k_linearity_tol * std::abs(slope) * k_sd_kg);
}

}  // namespace
}  // namespace simspace::campaign
