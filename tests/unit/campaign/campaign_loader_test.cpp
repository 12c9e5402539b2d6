#include "simspace/campaign/campaign_loader.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "campaign_testing.hpp"
#include "simspace/core/error.hpp"

namespace simspace::campaign {
namespace {

using testing::campaign_head;
using testing::write_campaign;

constexpr const char* k_outputs = "outputs:\n  - {name: perigee, column: perigee_altitude}\n";

/// The message of the InputError that loading `text` throws ("" if none).
std::string error_of(const std::string& text, const CampaignOverrides& overrides = {}) {
  const auto file = write_campaign("bad.yaml", text);
  try {
    (void)load_campaign(file, overrides);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(CampaignLoader, ReadsTheFastCampaign) {
  const Campaign c = load_campaign(testing::fast_campaign());
  EXPECT_EQ(c.samples, 40u);
  EXPECT_EQ(c.seed, 42u);
  ASSERT_EQ(c.dispersions.size(), 5u);
  EXPECT_EQ(c.dispersions[0].key, "vehicle.items[0].mass");
  EXPECT_EQ(c.dispersions[0].nominal_si, 40.0);
  EXPECT_EQ(c.dispersions[3].unit.text, "deg");
  EXPECT_EQ(c.outputs.size(), 6u);
  EXPECT_TRUE(c.outputs[0].limit.has_value());
  EXPECT_EQ(c.nominal_status, "ok");
  EXPECT_GT(c.nominal_outputs[0], 250e3);  // perigee [m]
}

TEST(CampaignLoader, TheExampleCampaignLoadsWithItsImpactsAndZoneMargin) {
  const Campaign c = load_campaign(std::filesystem::path(SIMSPACE_SOURCE_DIR) /
                                   "examples/montecarlo/slv3_campaign.yaml");
  // 17, the four motors' thrust scales, the density and two aerodynamic scales.
  EXPECT_EQ(c.dispersions.size(), 24u);
  // The spent stages and the heat shield come down (range_safety.impacts of the mission).
  EXPECT_EQ(c.impact_parts.size(), 4u);
  EXPECT_EQ(c.derived_names, std::vector<std::string>{"range_safety.stage1_box.margin"});
  EXPECT_EQ(c.nominal_status, "ok");
}

TEST(CampaignLoader, TheGuidedDeltaCampaignLoadsItsKeysAddressedByName) {
  // vehicle.stages[core].motors[rs27a]..., phases[pitch_over]...: keys by element name.
  const Campaign c = load_campaign(std::filesystem::path(SIMSPACE_SOURCE_DIR) /
                                   "examples/montecarlo/delta2_guided_campaign.yaml");
  EXPECT_EQ(c.dispersions.size(), 5u);
  EXPECT_EQ(c.nominal_status, "ok");
  ASSERT_FALSE(c.nominal_outputs.empty());
  EXPECT_NEAR(c.nominal_outputs[0], 600.0e3, 1.0e3);  // the guided perigee [m]
}

TEST(CampaignLoader, CommandLineOverridesSamplesAndSeed) {
  const Campaign c = load_campaign(testing::fast_campaign(), {3, 9});
  EXPECT_EQ(c.samples, 3u);
  EXPECT_EQ(c.seed, 9u);
}

TEST(CampaignLoader, UnknownKeyPathIsNamedWithItsLine) {
  const std::string e = error_of(campaign_head(4) +
                                 "dispersions:\n"
                                 "  - {key: \"vehicle.items[0].mas\", normal: {sd: 1 kg}}\n" +
                                 k_outputs);
  EXPECT_THAT(e, ::testing::HasSubstr("bad.yaml:11"));
  EXPECT_THAT(e, ::testing::HasSubstr("vehicle.items[0].mas"));
}

TEST(CampaignLoader, NegativeStandardDeviationIsNamed) {
  const std::string e = error_of(campaign_head(4) +
                                 "dispersions:\n"
                                 "  - {key: \"vehicle.items[0].mass\", normal: {sd: -1 kg}}\n" +
                                 k_outputs);
  EXPECT_THAT(e, ::testing::HasSubstr("bad.yaml:11"));
  EXPECT_THAT(e, ::testing::HasSubstr("standard deviation >= 0"));
}

TEST(CampaignLoader, TruncationExcludingTheMeanIsNamed) {
  const std::string e = error_of(
      campaign_head(4) +
      "dispersions:\n"
      "  - {key: launch.azimuth, truncated_normal: {sd: 1 deg, min: 0.5 deg, max: 2 deg}}\n" +
      k_outputs);
  EXPECT_THAT(e, ::testing::HasSubstr("bad.yaml:11"));
  EXPECT_THAT(e, ::testing::HasSubstr("excludes the mean"));
}

TEST(CampaignLoader, ZeroSamplesAreRejected) {
  const std::string body = "dispersions:\n  - {key: launch.azimuth, normal: {sd: 1 deg}}\n" +
                           std::string(k_outputs);
  const std::string e = error_of(campaign_head(0) + body);
  EXPECT_THAT(e, ::testing::HasSubstr("bad.yaml:2"));
  EXPECT_THAT(e, ::testing::HasSubstr("at least one sample"));
  EXPECT_THAT(error_of(campaign_head(5) + body, {0, std::nullopt}),
              ::testing::HasSubstr("--samples"));
}

TEST(CampaignLoader, OtherMistakesAreNamed) {
  const std::string disp = "dispersions:\n  - {key: launch.azimuth, normal: {sd: 1 deg}}\n";
  // A dispersion's dimension against the mission's value.
  EXPECT_THAT(error_of(campaign_head(4) +
                       "dispersions:\n  - {key: launch.azimuth, normal: {sd: 1 kg}}\n" + k_outputs),
              ::testing::HasSubstr("azimuth"));
  // An unknown column, an unknown phase, an unknown key in the file.
  EXPECT_THAT(error_of(campaign_head(4) + disp + "outputs:\n  - {name: x, column: nonsense}\n"),
              ::testing::HasSubstr("bad.yaml:13"));
  EXPECT_THAT(error_of(campaign_head(4) + disp +
                       "outputs:\n  - {name: x, column: altitude, at: no_such_phase}\n"),
              ::testing::HasSubstr("no_such_phase"));
  EXPECT_THAT(error_of(campaign_head(4) + disp + k_outputs + "typo_key: 1\n"),
              ::testing::HasSubstr("typo_key"));
  // A correlation matrix that is not one.
  EXPECT_THAT(error_of(campaign_head(4) +
                       "dispersions:\n  - {name: a, key: launch.azimuth, normal: {sd: 1 deg}}\n"
                       "  - {name: b, key: \"vehicle.items[0].mass\", normal: {sd: 1 kg}}\n"
                       "correlations:\n  - {dispersions: [a, b], matrix: [[1, 2], [2, 1]]}\n" +
                       k_outputs),
              ::testing::HasSubstr("expected -1 to 1"));
}

}  // namespace
}  // namespace simspace::campaign
