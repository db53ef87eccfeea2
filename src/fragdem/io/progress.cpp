#include "fragdem/io/progress.hpp"

#include <fmt/format.h>
#include <sys/ioctl.h>

#include <algorithm>
#include <cmath>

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

ProgressReporter::ProgressReporter(bool terminal, std::FILE* out, double line_seconds)
    : terminal_(terminal), out_(out), line_seconds_(line_seconds) {}

double ProgressReporter::stage_seconds() const {
  return std::chrono::duration<double>(Clock::now() - stage_start_).count();
}

void ProgressReporter::begin_stage(const std::string& name) {
  if (in_stage_) end_stage();
  stage_ = name;
  detail_.clear();
  in_stage_ = true;
  stage_start_ = last_draw_ = Clock::now();
  fraction_ = -1;
  steps_ = 0;
  recent_.clear();
  if (terminal_) draw();
}

bool ProgressReporter::due() const {
  const double interval = terminal_ ? 1.0 / kRedrawHz : line_seconds_;
  return std::chrono::duration<double>(Clock::now() - last_draw_).count() >= interval;
}

void ProgressReporter::update(double fraction_done, long long steps_done, long long total_steps,
                              const std::string& detail) {
  // Never backwards: a measure that falls back (a load after its peak, a bouncing ratio)
  // keeps the furthest point reached.
  if (fraction_done >= 0) fraction_ = std::max(fraction_, std::min(1.0, fraction_done));
  steps_ = steps_done;
  total_steps_ = total_steps;
  if (!detail.empty()) detail_ = detail;
  if (!due()) return;
  if (terminal_) {
    draw();
  } else {
    last_draw_ = Clock::now();
    remember();
    std::fputs((line() + "\n").c_str(), out_);
    std::fflush(out_);
  }
}

void ProgressReporter::remember() {
  if (fraction_ < 0) return;
  const double secs = stage_seconds();
  recent_.emplace_back(secs, fraction_);
  while (recent_.size() > 2 && recent_[1].first < secs - kEtaWindowSeconds) recent_.pop_front();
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

std::string ProgressReporter::line() const {
  const double secs = stage_seconds();
  const double rate = secs > 0 ? steps_ / secs : 0.0;
  std::string text = stage_;
  if (fraction_ >= 0) {
    const int filled = static_cast<int>(fraction_ * kBarWidth);
    text += " [" + std::string(filled, '#') + std::string(kBarWidth - filled, '-') + "]";
    text += fmt::format(" {:5.1f}%", 100.0 * fraction_);
  }
  text += fmt::format("  step {}  {} steps/s", total_steps_, short_count(rate));
  if (fraction_ >= 1) {
    text += "  " + clock_time(secs);
  } else if (fraction_ >= 0 && !recent_.empty()) {
    // The rate of the fraction over the last window: the oldest sample within it.
    const auto& [t0, f0] = recent_.front();
    const double speed = secs > t0 ? (fraction_ - f0) / (secs - t0) : 0.0;
    text += speed > 0 ? "  ETA " + clock_time((1.0 - fraction_) / speed) : std::string("  ETA --");
  }
  if (!detail_.empty()) text += "  " + detail_;
  return text;
}

void ProgressReporter::draw() {
  last_draw_ = Clock::now();
  remember();
  clear_line();
  // Cut to the terminal's width: a line that wraps cannot be redrawn in place.
  std::string text = line();
  winsize size{};
  if (ioctl(fileno(out_), TIOCGWINSZ, &size) == 0 && size.ws_col > 10 && text.size() >= size.ws_col)
    text.resize(size.ws_col - 1);
  std::fputs(text.c_str(), out_);
  std::fflush(out_);
  bar_shown_ = true;
}

}  // namespace fragdem::io
