#pragma once
/// The progress of a campaign on stderr: on a terminal a bar redrawn at most ten times a
/// second (samples done, rate, ETA); otherwise a line at every tenth of the campaign; nothing
/// when quiet.

#include <chrono>
#include <cstddef>

namespace simspace::campaign {

class ProgressDisplay {
 public:
  /// `total` samples to fly in this run.
  ProgressDisplay(std::size_t total, bool quiet);
  ~ProgressDisplay();
  ProgressDisplay(const ProgressDisplay&) = delete;
  ProgressDisplay& operator=(const ProgressDisplay&) = delete;

  /// One more sample done.
  void advance();

 private:
  void draw(bool final);

  std::size_t total_;
  std::size_t done_ = 0;
  bool enabled_;
  bool tty_;
  int last_tenth_ = 0;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_{};
};

}  // namespace simspace::campaign
