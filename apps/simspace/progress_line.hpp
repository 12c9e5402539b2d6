#pragma once
/// A progress bar on stderr for the program's long jobs (a flight with --progress, an
/// optimisation): one line redrawn at most ten times a second and cleared at the end, drawn
/// only when enabled (stderr a terminal and no -q: see ProgressLine::wanted).

#include <chrono>
#include <string>

namespace simspace::app {

class ProgressLine {
 public:
  /// Whether a job asked for progress (`asked`: --progress for a flight, always for an
  /// optimisation) may draw it: not with -q (`quiet`), not when stderr is not a terminal.
  static bool wanted(bool asked, bool quiet);

  explicit ProgressLine(bool enabled) : enabled_(enabled) {}
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;
  /// Clears the line when one was drawn.
  ~ProgressLine();

  /// Redraws the bar at `fraction` (clamped to [0, 1]) with `text` after it, unless the last
  /// drawing is less than 0.1 s old (and `force` is false).
  void update(double fraction, const std::string& text, bool force = false);
  /// Clears the line (before other output on the terminal); the next update draws it again.
  void clear();

 private:
  bool enabled_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point last_{};
};

}  // namespace simspace::app
