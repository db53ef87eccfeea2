// Progress on stderr for `fragdem run` and `fragdem resume`.
// On a terminal: one status line, redrawn in place (\r) at most kRedrawHz times a second:
//   load [##########----------]  50.0%  step 12000  12.3k steps/s  ETA 0:00:42  F/Fpeak 0.93
// Off a terminal (CI logs, batch jobs): the same line as a line of its own every
// `line_seconds`, and one line per finished stage:
//   stage load: 12000 steps, 0.98 s, 12.2k steps/s
// The fraction shown never goes backwards (a stop rule's measure may: an unbalanced-force
// ratio bounces, a load falls back from its peak); the ETA comes from the rate of the last
// kEtaWindowSeconds, not the stage's mean, so that a stage that speeds up or slows down (a
// specimen cracking) reads right.  A fraction < 0 means the rule gives no measure: the line
// shows the step count and rate only.
#pragma once
#include <chrono>
#include <cstdio>
#include <deque>
#include <string>

namespace fragdem::io {

class ProgressReporter {
 public:
  static constexpr double kRedrawHz = 5.0;
  static constexpr double kEtaWindowSeconds = 60.0;

  // `terminal`: stderr is a terminal (isatty(2)); `out` is where to write; `line_seconds`:
  // the interval of the progress lines off a terminal.
  explicit ProgressReporter(bool terminal, std::FILE* out = stderr, double line_seconds = 30.0);

  void begin_stage(const std::string& name);
  // Whether update() would draw now: the caller computes the fraction's detail only then.
  [[nodiscard]] bool due() const;
  // The step counts alone, every step (the stage's summary line needs them), without drawing.
  void count(long long steps_done, long long total_steps) {
    steps_ = steps_done;
    total_steps_ = total_steps;
  }
  // fraction_done: of the stage's stop rule, in [0, 1] (or < 0 when unknown);
  // steps_done: steps of this stage so far; total_steps: steps of the run so far;
  // detail: what the fraction is made of ("F/Fpeak 0.93, travel 1.2 mm"), may be empty.
  void update(double fraction_done, long long steps_done, long long total_steps,
              const std::string& detail = "");
  void end_stage();
  // A line of text; on a terminal the bar is cleared first and redrawn after.
  void message(const std::string& text);

 private:
  using Clock = std::chrono::steady_clock;
  void draw();
  void remember();  // a (time, fraction) sample for the ETA, the window's oldest kept
  void clear_line();
  [[nodiscard]] double stage_seconds() const;
  [[nodiscard]] std::string line() const;

  bool terminal_;
  std::FILE* out_;
  double line_seconds_;
  bool in_stage_ = false;
  bool bar_shown_ = false;
  std::string stage_, detail_;
  Clock::time_point stage_start_{}, last_draw_{};
  double fraction_ = -1;
  long long steps_ = 0, total_steps_ = 0;
  std::deque<std::pair<double, double>> recent_;  // (stage seconds, fraction) at the draws
};

}  // namespace fragdem::io
