#include "simspace/campaign/progress_display.hpp"

#include <fmt/core.h>
#include <unistd.h>

#include <cstdio>
#include <string>

namespace simspace::campaign {
namespace {

constexpr int k_bar_width = 30;
constexpr auto k_redraw = std::chrono::milliseconds(100);

}  // namespace

ProgressDisplay::ProgressDisplay(std::size_t total, bool quiet)
    : total_(total),
      enabled_(!quiet && total > 0),
      tty_(isatty(fileno(stderr)) != 0),
      start_(std::chrono::steady_clock::now()) {}

ProgressDisplay::~ProgressDisplay() {
  if (enabled_ && tty_ && drawn_) fmt::print(stderr, "\n");
}

void ProgressDisplay::advance() {
  ++done_;
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (tty_) {
    if (now - last_draw_ < k_redraw && done_ < total_) return;
    last_draw_ = now;
    draw(done_ == total_);
    return;
  }
  const int tenth = static_cast<int>(10 * done_ / total_);
  if (tenth > last_tenth_) {
    last_tenth_ = tenth;
    draw(true);
  }
}

void ProgressDisplay::draw(bool final) {
  const double elapsed_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rate = elapsed_s > 0.0 ? static_cast<double>(done_) / elapsed_s : 0.0;
  const double eta_s = rate > 0.0 ? static_cast<double>(total_ - done_) / rate : 0.0;
  const auto filled = static_cast<int>(k_bar_width * done_ / total_);
  const std::string bar = std::string(static_cast<std::size_t>(filled), '#') +
                          std::string(static_cast<std::size_t>(k_bar_width - filled), '.');
  const std::string text = fmt::format("montecarlo [{}] {}/{} samples  {:.1f}/s  ETA {:.0f} s",
                                       bar, done_, total_, rate, eta_s);
  if (tty_) {
    fmt::print(stderr, "\r{:<78}", text);
  } else {
    fmt::print(stderr, "{}\n", text);
  }
  if (final || tty_) std::fflush(stderr);
  drawn_ = true;
}

}  // namespace simspace::campaign
