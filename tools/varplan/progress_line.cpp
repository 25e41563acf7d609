#include "varplan/progress_line.h"

#include <unistd.h>

#include <cmath>
#include <iostream>

namespace varplan::cli {
namespace {

constexpr auto kQuietStart = std::chrono::milliseconds(2000);  // quick runs print no line
constexpr auto kRedrawEvery = std::chrono::milliseconds(100);  // a terminal need not be flooded
constexpr std::size_t kWidth = 100;                            // longer texts are cut

}  // namespace

ProgressLine::ProgressLine(std::ostream& err, bool enabled)
    : ProgressLine(err, enabled && &err == &std::cerr && isatty(STDERR_FILENO) == 1, kQuietStart) {}

ProgressLine::ProgressLine(std::ostream& err, bool terminal, std::chrono::milliseconds quiet_start)
    : err_(err), active_(terminal), quiet_start_(quiet_start) {}

ProgressLine::~ProgressLine() {
  std::lock_guard lock(mutex_);
  clear();
}

void ProgressLine::clear() {
  if (drawn_) err_ << "\r\033[K" << std::flush;
  drawn_ = false;
}

void ProgressLine::show(const std::string& text) {
  if (!active_) return;
  std::lock_guard lock(mutex_);
  text_ = text.substr(0, kWidth);
  const auto now = std::chrono::steady_clock::now();
  if (now - created_ < quiet_start_ || now - last_draw_ < kRedrawEvery) return;
  last_draw_ = now;
  err_ << "\r\033[K" << text_ << std::flush;
  drawn_ = true;
}

void ProgressLine::message(const std::string& text) {
  std::lock_guard lock(mutex_);
  const bool redraw = drawn_;
  clear();
  err_ << text << '\n';
  if (redraw) {
    err_ << text_ << std::flush;
    drawn_ = true;
  }
}

std::string shortDuration(double seconds) {
  const long total = std::lround(std::max(0.0, seconds));
  const long h = total / 3600, m = (total % 3600) / 60, s = total % 60;
  auto two = [](long v) {
    std::string digits = std::to_string(v);
    if (v < 10) digits.insert(digits.begin(), '0');
    return digits;
  };
  if (h > 0) return std::to_string(h) + " h " + two(m) + " min";
  if (m > 0) return std::to_string(m) + " min " + two(s) + " s";
  return std::to_string(s) + " s";
}

}  // namespace varplan::cli
