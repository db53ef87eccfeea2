#include "fragdem/io/progress.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace fragdem::io {

namespace {

constexpr int kBarWidth = 20;

// 950, 12.3k, 4.56M: rates span many decades between a 2-particle test and a large packing.
std::string short_count(double x) {
  if (x >= 1e9) return fmt::format("{:.3g}G", x / 1e9);
  if (x >= 1e6) return fmt::format("{:.3g}M", x / 1e6);
  if (x >= 1e3) return fmt::format("{:.3g}k", x / 1e3);
  return fmt::format("{:.3g}", x);
}

std::string clock_time(double seconds) {
  const auto s = static_cast<long long>(std::llround(std::max(0.0, seconds)));
  return fmt::format("{}:{:02}:{:02}", s / 3600, s / 60 % 60, s % 60);
}

}  // namespace

ProgressReporter::ProgressReporter(bool terminal, std::FILE* out) : terminal_(terminal), out_(out) {}

double ProgressReporter::stage_seconds() const {
  return std::chrono::duration<double>(Clock::now() - stage_start_).count();
}

void ProgressReporter::begin_stage(const std::string& name) {
  if (in_stage_) end_stage();
  stage_ = name;
  in_stage_ = true;
  stage_start_ = Clock::now();
  last_draw_ = Clock::time_point{};
  fraction_ = -1;
  steps_ = 0;
  if (terminal_) draw();
}

void ProgressReporter::update(double fraction_done, long long steps_done, long long total_steps) {
  fraction_ = fraction_done < 0 ? -1.0 : std::min(1.0, fraction_done);
  steps_ = steps_done;
  total_steps_ = total_steps;
  if (!terminal_) return;
  // Redrawing is cheap but terminals are not; a few frames a second reads as live.
  const auto now = Clock::now();
  if (now - last_draw_ < std::chrono::duration<double>(1.0 / kRedrawHz)) return;
  draw();
}

void ProgressReporter::end_stage() {
  if (!in_stage_) return;
  const double secs = stage_seconds();
  const double rate = secs > 0 ? steps_ / secs : 0.0;
  if (terminal_) {
    if (fraction_ >= 0) fraction_ = 1.0;
    draw();
    std::fputc('\n', out_);
    bar_shown_ = false;
  } else {
    std::fputs(fmt::format("stage {}: {} steps, {:.3g} s, {} steps/s\n", stage_, steps_, secs,
                           short_count(rate))
                   .c_str(),
               out_);
  }
  std::fflush(out_);
  in_stage_ = false;
}

void ProgressReporter::message(const std::string& text) {
  if (terminal_) clear_line();
  std::fputs(text.c_str(), out_);
  std::fputc('\n', out_);
  if (terminal_ && in_stage_) draw();
  std::fflush(out_);
}

void ProgressReporter::clear_line() {
  if (bar_shown_) std::fputs("\r\033[2K", out_);  // CR, then erase the whole line (ANSI EL2)
  bar_shown_ = false;
}

void ProgressReporter::draw() {
  last_draw_ = Clock::now();
  const double secs = stage_seconds();
  const double rate = secs > 0 ? steps_ / secs : 0.0;
  std::string line = stage_;
  if (fraction_ >= 0) {
    const int filled = static_cast<int>(fraction_ * kBarWidth);
    line += " [" + std::string(filled, '#') + std::string(kBarWidth - filled, '-') + "]";
    line += fmt::format(" {:5.1f}%", 100.0 * fraction_);
  }
  line += fmt::format("  step {}  {} steps/s", total_steps_, short_count(rate));
  if (fraction_ > 0 && fraction_ < 1) {
    line += "  ETA " + clock_time(secs * (1.0 - fraction_) / fraction_);
  } else if (fraction_ >= 1) {
    line += "  " + clock_time(secs);
  }
  clear_line();
  std::fputs(line.c_str(), out_);
  std::fflush(out_);
  bar_shown_ = true;
}

}  // namespace fragdem::io
