#include "simspace/campaign/samples_file.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "campaign_testing.hpp"
#include "simspace/campaign/campaign_loader.hpp"
#include "simspace/campaign/sample_flight.hpp"
#include "simspace/core/error.hpp"

namespace simspace::campaign {
namespace {

namespace fs = std::filesystem;

std::string text(const fs::path& file) {
  std::ifstream in(file);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// samples.csv with the header and rows 0..n-1 of `c` (inputs drawn, outputs made up).
fs::path write_rows(const Campaign& c, int n, const std::string& tail = "") {
  const fs::path file = simspace::testing::test_scratch_dir("simspace_campaign_tests") / "samples.csv";
  {
    SamplesWriter w(file, c, false);
    for (int i = 0; i < n; ++i) {
      SampleRecord r;
      r.index = static_cast<std::uint64_t>(i);
      r.inputs = sample_inputs(c, r.index);
      r.outputs.assign(c.outputs.size(), 1.5 * i);
      w.write(csv_line(r));
    }
  }
  std::ofstream(file, std::ios::app) << tail;
  return file;
}

TEST(SamplesFile, AResumeKeepsEveryCompleteRowAndCutsATornOne) {
  const Campaign c = load_campaign(testing::fast_campaign());
  const std::size_t complete = text(write_rows(c, 5)).size();
  const fs::path file = write_rows(c, 5, "5,1.0,2.");  // killed mid-row
  const SampleRows rows = read_samples_for_resume(file, c);
  EXPECT_EQ(rows.size(), 5u);
  EXPECT_EQ(rows.at(3).outputs[0], 4.5);
  EXPECT_EQ(fs::file_size(file), complete);  // the torn row is gone
  SamplesWriter(file, c, true).write("x");   // appends after the last complete row
  EXPECT_EQ(fs::file_size(file), complete + 1);
}

TEST(SamplesFile, AResumeRefusesAnotherCampaignsFile) {
  const Campaign c = load_campaign(testing::fast_campaign());
  const fs::path file = write_rows(c, 3);
  // Another seed: the same columns, other draws.
  const Campaign other_seed = load_campaign(testing::fast_campaign(), {std::nullopt, 43});
  EXPECT_THROW(
      {
        try {
          (void)read_samples_for_resume(file, other_seed);
        } catch (const InputError& e) {
          EXPECT_THAT(e.what(), ::testing::HasSubstr("samples.csv:2"));
          throw;
        }
      },
      InputError);
  // Fewer samples than the file's indices.
  EXPECT_THROW((void)read_samples_for_resume(file, load_campaign(testing::fast_campaign(), {2, std::nullopt})),
               InputError);
  // A header of other columns.
  std::ofstream(file) << "sample,x [m],status,message\n";
  EXPECT_THROW((void)read_samples_for_resume(file, c), InputError);
  EXPECT_TRUE(read_samples_for_resume(file.parent_path() / "missing.csv", c).empty());
}

}  // namespace
}  // namespace simspace::campaign
