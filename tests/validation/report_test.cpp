/// report.html of the SLV-3 flight: written fast and small from the folder a run wrote, with
/// everything it needs inlined and the run's text unable to break out of its place.

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>

#include "simspace/core/error.hpp"
#include "simspace/io/config_loader.hpp"
#include "simspace/io/mission_flight.hpp"
#include "simspace/io/mission_loader.hpp"
#include "simspace/io/run_outputs.hpp"
#include "simspace/report/html_report.hpp"
#include "simspace/report/run_folder.hpp"
#include "simspace_testing.hpp"

namespace fs = std::filesystem;

namespace simspace::report {
namespace {

class ReportTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / "simspace_report_test" /
           ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// Flies the SLV-3 mission as `simspace run` does and writes its outputs into dir_.
  void fly_slv3() {
    const io::ConfigNode root =
        io::load_config(testing::source_dir() / "examples" / "slv3" / "mission.yaml");
    const io::MissionBuild build = io::build_mission_parts(root);
    const io::MissionFlight f = io::fly_mission(build);
    io::write_run_outputs(dir_, *build.mission, f.result, &f.safety, true);
  }

  fs::path dir_;
};

TEST_F(ReportTest, TheSlv3ReportIsWrittenInUnderHalfASecondAndUnderTwoMegabytes) {
  fly_slv3();
  const auto start = std::chrono::steady_clock::now();
  const fs::path page = write_report(dir_);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  constexpr double k_max_seconds = 0.5;             // the budget for the SLV-3 report
  constexpr std::uintmax_t k_max_bytes = 2u << 20;  // 2 MB
  EXPECT_LT(seconds, k_max_seconds);
  EXPECT_LT(fs::file_size(page), k_max_bytes);
  EXPECT_FALSE(fs::exists(dir_ / "report.html.partial"));
}

TEST_F(ReportTest, ThePageInlinesEverythingAndCarriesEveryPart) {
  fly_slv3();
  const nlohmann::json data = read_run_folder(dir_);
  EXPECT_TRUE(data["trajectory"]["columns"].contains("axial_load_factor"));
  EXPECT_TRUE(data.contains("ground_track"));
  EXPECT_TRUE(data.contains("impacts"));
  EXPECT_FALSE(data.contains("history"));  // a run, not an optimisation
  const std::string html = report_html(data);
  EXPECT_EQ(html.find("<script src"), std::string::npos);
  EXPECT_EQ(html.find("<link"), std::string::npos);
  EXPECT_NE(html.find("uPlot"), std::string::npos);
  EXPECT_NE(html.find("\"type\":\"Topology\""), std::string::npos);  // the land map
}

TEST_F(ReportTest, TextFromTheRunCannotCloseItsElement) {
  const nlohmann::json data = {{"summary", {{"mission", "<b>x</b></script><script>alert(1)"}}}};
  const std::string html = report_html(data);
  EXPECT_NE(html.find("<title>simspace report: &lt;b&gt;x&lt;/b&gt;"), std::string::npos);
  EXPECT_EQ(html.find("</script><script>alert"), std::string::npos);
  EXPECT_NE(html.find("<\\/script><script>alert(1)"), std::string::npos);
}

TEST_F(ReportTest, AFolderWithoutOutputsIsAnInputError) {
  fs::create_directories(dir_);
  EXPECT_THROW(read_run_folder(dir_), InputError);
}

TEST_F(ReportTest, LongTrajectoriesAreThinnedKeepingTheLastRow) {
  fs::create_directories(dir_);
  {
    std::ofstream out(dir_ / "trajectory.csv");
    out << "t [s],phase,altitude [m]\n";
    for (int i = 0; i < 3 * static_cast<int>(k_max_plotted_rows); ++i) {
      out << i << "," << (i < 10 ? "a" : "b") << "," << 2 * i << "\n";
    }
  }
  const nlohmann::json t = read_run_folder(dir_)["trajectory"]["columns"]["t"];
  EXPECT_LE(t.size(), k_max_plotted_rows + 2);
  EXPECT_EQ(t.back().get<double>(), 3.0 * k_max_plotted_rows - 1);
  EXPECT_NE(std::find(t.begin(), t.end(), nlohmann::json(10.0)), t.end());  // phase b's start
}

}  // namespace
}  // namespace simspace::report
