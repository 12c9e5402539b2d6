#include "progress_line.hpp"

#include <fmt/core.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace simspace::app {

bool ProgressLine::wanted(bool asked, bool quiet) {
  return asked && !quiet && isatty(fileno(stderr)) != 0;
}

ProgressLine::~ProgressLine() {
  clear();
}

void ProgressLine::update(double fraction, const std::string& text, bool force) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (!force && drawn_ && now - last_ < std::chrono::milliseconds(100)) return;
  last_ = now;
  constexpr int k_width = 24;  // characters of the bar
  const double f = std::isfinite(fraction) ? std::clamp(fraction, 0.0, 1.0) : 0.0;
  const int filled = static_cast<int>(std::lround(f * k_width));
  fmt::print(stderr, "\r[{:#<{}}{:.<{}}] {:3.0f}% {:<60.60}", "", filled, "", k_width - filled,
             100.0 * f, text);
  std::fflush(stderr);
  drawn_ = true;
}

void ProgressLine::clear() {
  if (!drawn_) return;
  fmt::print(stderr, "\r{:<92}\r", "");
  std::fflush(stderr);
  drawn_ = false;
}

}  // namespace simspace::app
