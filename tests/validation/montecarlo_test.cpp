// `simspace montecarlo` end to end: the same samples and statistics on 1 and 2 threads, a
// campaign killed with SIGKILL and resumed, the exit status of a bad campaign.

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "simspace_testing.hpp"

namespace {

namespace fs = std::filesystem;
using simspace::testing::cli_path;
using simspace::testing::source_dir;

fs::path campaign_file() { return source_dir() / "tests/fixtures/montecarlo/fast_campaign.yaml"; }

fs::path out_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "simspace_montecarlo_test" / name;
  fs::remove_all(dir);
  return dir;
}

/// Runs the program with `args`; returns its exit status.
int run(const std::string& args) {
  const std::string cmd = fmt::format("'{}' {} > /dev/null 2>&1", cli_path().string(), args);
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string text(const fs::path& file) {
  std::ifstream in(file);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The lines of samples.csv, header first, rows sorted by sample index.
std::vector<std::string> sorted_rows(const fs::path& file) {
  std::istringstream in(text(file));
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  if (lines.empty()) return lines;
  std::sort(lines.begin() + 1, lines.end(), [](const std::string& a, const std::string& b) {
    return std::stoull(a) < std::stoull(b);
  });
  return lines;
}

std::size_t line_count(const fs::path& file) {
  const std::string t = text(file);
  return static_cast<std::size_t>(std::count(t.begin(), t.end(), '\n'));
}

TEST(MonteCarlo, SamplesAndStatisticsAreTheSameOnOneAndTwoThreads) {
  const fs::path one = out_dir("threads1");
  const fs::path two = out_dir("threads2");
  const std::string c = campaign_file().string();
  ASSERT_EQ(run(fmt::format("montecarlo '{}' -o '{}' -j 1 -q", c, one.string())), 0);
  ASSERT_EQ(run(fmt::format("montecarlo '{}' -o '{}' -j 2 -q", c, two.string())), 0);
  EXPECT_EQ(sorted_rows(one / "samples.csv"), sorted_rows(two / "samples.csv"));
  EXPECT_EQ(sorted_rows(one / "samples.csv").size(), 41u);  // header and 40 samples
  EXPECT_EQ(text(one / "statistics.json"), text(two / "statistics.json"));
  EXPECT_NE(text(one / "statistics.json").find("\"orbit\""), std::string::npos);
  EXPECT_TRUE(fs::exists(one / "summary.json"));
}

TEST(MonteCarlo, AKilledCampaignResumedHasEverySampleOnceAndTheSameStatistics) {
  constexpr int k_samples = 1500;
  const std::string c = campaign_file().string();
  const fs::path whole = out_dir("whole");
  ASSERT_EQ(run(fmt::format("montecarlo '{}' -o '{}' -j 2 -q --samples {}", c, whole.string(),
                            k_samples)),
            0);
  const fs::path killed = out_dir("killed");
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const std::string samples = std::to_string(k_samples);
    execl(cli_path().c_str(), "simspace", "montecarlo", c.c_str(), "-o", killed.c_str(), "-j",
          "1", "-q", "--samples", samples.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  // Kill it once a few hundred rows are written: mid-way, perhaps mid-row.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (line_count(killed / "samples.csv") < 300 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the campaign finished before it was killed";
  const std::size_t before = line_count(killed / "samples.csv");
  EXPECT_LT(before, static_cast<std::size_t>(k_samples));
  ASSERT_EQ(run(fmt::format("montecarlo '{}' -o '{}' -j 2 -q --resume --samples {}", c,
                            killed.string(), k_samples)),
            0);
  const std::vector<std::string> rows = sorted_rows(killed / "samples.csv");
  ASSERT_EQ(rows.size(), static_cast<std::size_t>(k_samples) + 1);
  std::set<unsigned long long> seen;
  for (std::size_t i = 1; i < rows.size(); ++i) seen.insert(std::stoull(rows[i]));
  EXPECT_EQ(seen.size(), static_cast<std::size_t>(k_samples));  // each once
  EXPECT_EQ(rows, sorted_rows(whole / "samples.csv"));
  EXPECT_EQ(text(killed / "statistics.json"), text(whole / "statistics.json"));
  EXPECT_NE(text(killed / "summary.json").find("\"resumed\""), std::string::npos);
}

TEST(MonteCarlo, ABadCampaignExitsWithStatusTwoBeforeFlying) {
  const fs::path dir = out_dir("bad");
  EXPECT_EQ(run(fmt::format("montecarlo '{}' -o '{}' --samples 0 -q", campaign_file().string(),
                            dir.string())),
            2);
  EXPECT_FALSE(fs::exists(dir / "samples.csv"));
  EXPECT_EQ(run(fmt::format("montecarlo '{}' -o '{}' --seed -3 -q", campaign_file().string(),
                            dir.string())),
            2);
}

}  // namespace
