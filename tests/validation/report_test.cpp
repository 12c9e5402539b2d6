/// report.html of the SLV-3 flight: written fast and small from the folder a run wrote, with
/// everything it needs inlined and the run's text unable to break out of its place; and the
/// report of a Monte Carlo campaign's folder, its statistics embedded and its samples thinned.

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "simspace/core/error.hpp"
#include "simspace/io/config_loader.hpp"
#include "simspace/io/mission_flight.hpp"
#include "simspace/io/mission_loader.hpp"
#include "simspace/io/run_outputs.hpp"
#include "simspace/report/campaign_folder.hpp"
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

  /// Flies the SLV-3 example campaign (examples/montecarlo, 3-DOF, impacts and two ellipse
  /// pairs) with `samples` samples on two threads and --report into dir_, as the program does.
  void fly_slv3_campaign(int samples) {
    const std::string cmd =
        fmt::format("'{}' montecarlo '{}' -o '{}' --samples {} -j 2 -q --report > /dev/null 2>&1",
                    testing::cli_path().string(),
                    (testing::source_dir() / "examples/montecarlo/slv3_campaign.yaml").string(),
                    dir_.string(), samples);
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  }

  void write_file(const std::string& name, const std::string& text) {
    fs::create_directories(dir_);
    std::ofstream(dir_ / name) << text;
  }

  fs::path dir_;
};

std::string file_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The data a page embeds (its "simspace-data" element; "<\/" reads back as "</" in JSON).
nlohmann::json embedded_data(const std::string& html) {
  const std::string open = "<script type=\"application/json\" id=\"simspace-data\">";
  const std::size_t begin = html.find(open);
  if (begin == std::string::npos) return nullptr;
  const std::size_t end = html.find("</script>", begin);
  return nlohmann::json::parse(html.substr(begin + open.size(), end - begin - open.size()));
}

/// Nothing in a page that a browser would fetch: no external script, style sheet, image or
/// import.
void expect_nothing_fetched(const std::string& html) {
  for (const char* fetch :
       {"<script src", "<link", "src=\"http", "href=\"http", "url(http", "@import"}) {
    EXPECT_EQ(html.find(fetch), std::string::npos) << fetch;
  }
}

TEST_F(ReportTest, TheSlv3ReportIsWrittenInUnderHalfASecondAndUnderTwoMegabytes) {
  fly_slv3();
  const auto start = std::chrono::steady_clock::now();
  const fs::path page = write_report(dir_);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  constexpr double k_max_seconds = 0.5;             // the issue's budget for the SLV-3 report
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
  expect_nothing_fetched(html);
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

// 40 samples of the SLV-3 campaign fly in about 2.4 s on two threads; their report is written in
// about 10 ms and is 0.27 MB (the libraries, the land map and the page's code 0.2 MB of it).
TEST_F(ReportTest, ACampaignsReportEmbedsItsStatisticsAndSamplesAndFetchesNothing) {
  constexpr int k_samples = 40;
  fly_slv3_campaign(k_samples);
  ASSERT_TRUE(fs::exists(dir_ / "report.html"));
  const auto start = std::chrono::steady_clock::now();
  const fs::path page = write_report(dir_);  // as `simspace report DIR`
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_LT(seconds, 0.5);
  EXPECT_LT(fs::file_size(page), 2u << 20);  // 2 MB
  const std::string html = file_text(page);
  expect_nothing_fetched(html);
  const nlohmann::json mc = embedded_data(html).at("montecarlo");
  const nlohmann::json statistics = nlohmann::json::parse(file_text(dir_ / "statistics.json"));
  EXPECT_EQ(mc.at("statistics"), statistics);
  EXPECT_EQ(statistics.at("samples").get<int>(), k_samples);
  const nlohmann::json& samples = mc.at("samples");
  EXPECT_EQ(samples.at("shown").get<int>(), k_samples);  // no thinning below the maximum
  EXPECT_EQ(samples.at("stride").get<int>(), 1);
  for (const auto& [status, count] : statistics.at("status").items()) {
    const auto shown = std::count(samples.at("status").begin(), samples.at("status").end(), status);
    EXPECT_EQ(shown, count.get<long>()) << status;
  }
  for (const nlohmann::json& o : statistics.at("outputs")) {
    const nlohmann::json& counts =
        mc.at("histograms").at(o.at("name").get<std::string>()).at("counts");
    long total = 0;
    for (const nlohmann::json& c : counts) total += c.get<long>();
    EXPECT_EQ(total, o.at("statistics").at("count").get<long>()) << o.at("name");
  }
  EXPECT_EQ(mc.at("impact_ellipses"),
            nlohmann::json::parse(file_text(dir_ / "impact_ellipses.geojson")));
  EXPECT_FALSE(statistics.at("impact_ellipses").empty());
  EXPECT_EQ(statistics.at("ellipses").size(), 2u);
  EXPECT_TRUE(mc.at("summary").contains("wall_time_s"));
  EXPECT_EQ(mc.at("seed").get<std::string>(), "19800718");
}

TEST_F(ReportTest, ACampaignFolderWithMalformedStatisticsIsAnInputErrorNamingTheFile) {
  for (const char* text : {"{\"samples\": 3, \"status\"", "[1, 2]", "{\"samples\": 3}"}) {
    write_file("statistics.json", text);
    try {
      read_run_folder(dir_);
      ADD_FAILURE() << "no InputError for " << text;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("statistics.json"), std::string::npos) << e.what();
    }
  }
}

TEST_F(ReportTest, ManySamplesAreThinnedKeepingThoseNotOkAndHistogramsCountThemAll) {
  write_file(
      "statistics.json",
      R"({"samples": 6000, "status": {"ok": 5990, "failed": 10}, "outputs": [{"name": "x"}]})");
  std::string csv = "sample,x [km],status,message\n";
  for (int i = 5999; i >= 0; --i) {  // any order, as samples.csv is written
    const bool failed = i % 600 == 1;
    csv += fmt::format("{},{},{},{}\n", i, failed ? "" : std::to_string(i),
                       failed ? "failed" : "ok", failed ? "\"diverged, at t = 1 s\"" : "");
  }
  write_file("samples.csv", csv);
  const nlohmann::json mc = read_run_folder(dir_).at("montecarlo");
  const nlohmann::json& samples = mc.at("samples");
  EXPECT_EQ(samples.at("stride").get<int>(), 3);                   // ceil(6000 / 2000)
  EXPECT_EQ(samples.at("shown").get<std::size_t>(), 2000u + 10u);  // every 3rd, the failed
  EXPECT_EQ(samples.at("sample")[0].get<int>(), 0);                // in sample order
  EXPECT_EQ(samples.at("sample")[1].get<int>(), 1);                // failed, kept
  EXPECT_EQ(samples.at("status")[1].get<std::string>(), "failed");
  EXPECT_TRUE(samples.at("columns").at("x")[1].is_null());  // its value missing
  EXPECT_EQ(samples.at("units").at("x").get<std::string>(), "km");
  long total = 0;
  for (const nlohmann::json& c : mc.at("histograms").at("x").at("counts")) total += c.get<long>();
  EXPECT_EQ(total, 5990);  // every finite value, not only those shown
  EXPECT_LE(mc.at("histograms").at("x").at("counts").size(), k_max_histogram_bins);
}

}  // namespace
}  // namespace simspace::report
