// Progress on stderr for `fragdem run`.
// On a terminal: one status line, redrawn in place (\r) at most kRedrawHz times a second:
//   impact [##########----------]  50.0%  12.3k steps/s  ETA 0:00:42
// Off a terminal (CI logs, batch jobs): no per-step output at all, one line per finished
// stage:  stage impact: 12000 steps, 0.98 s, 12.2k steps/s
// A fraction < 0 means the stop rule gives no measure of progress (e.g. equilibrium); the
// bar then shows the step count and rate without % or ETA.
#pragma once
#include <chrono>
#include <cstdio>
#include <string>

namespace fragdem::io {

class ProgressReporter {
 public:
  static constexpr double kRedrawHz = 5.0;

  // `terminal`: stderr is a terminal (isatty(2)); `out` is where to write.
  explicit ProgressReporter(bool terminal, std::FILE* out = stderr);

  void begin_stage(const std::string& name);
  // fraction_done: of the stage's stop rule, in [0, 1] (or < 0 when unknown);
  // steps_done: steps of this stage so far; total_steps: steps of the run so far.
  void update(double fraction_done, long long steps_done, long long total_steps);
  void end_stage();
  // A line of text; on a terminal the bar is cleared first and redrawn after.
  void message(const std::string& text);

 private:
  using Clock = std::chrono::steady_clock;
  void draw();
  void clear_line();
  [[nodiscard]] double stage_seconds() const;

  bool terminal_;
  std::FILE* out_;
  bool in_stage_ = false;
  bool bar_shown_ = false;
  std::string stage_;
  Clock::time_point stage_start_{}, last_draw_{};
  double fraction_ = -1;
  long long steps_ = 0, total_steps_ = 0;
};

}  // namespace fragdem::io
