#pragma once
// One line of progress on stderr, rewritten in place, when stderr is a terminal; nothing
// otherwise. Quick runs stay quiet: the line appears only once the command has run a while.
#include <chrono>
#include <mutex>
#include <ostream>
#include <string>

namespace varplan::cli {

class ProgressLine {
 public:
  /** Active when `enabled` (not --quiet) and `err` is the process's stderr on a terminal. */
  ProgressLine(std::ostream& err, bool enabled);
  /** Active when `terminal`, drawing only after `quiet_start` (the tests' constructor). */
  ProgressLine(std::ostream& err, bool terminal, std::chrono::milliseconds quiet_start);
  ~ProgressLine();
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  bool active() const { return active_; }
  /** Replaces the line (at most ten times a second, and not in the first two seconds). Thread-safe. */
  void show(const std::string& text);
  /** A permanent message: the line is cleared, the message printed, the line drawn again. */
  void message(const std::string& text);

 private:
  void clear();
  std::ostream& err_;
  bool active_;
  std::mutex mutex_;
  std::string text_;
  bool drawn_ = false;
  std::chrono::milliseconds quiet_start_;
  std::chrono::steady_clock::time_point created_ = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point last_draw_{};
};

/** "1 h 02 min", "3 min 20 s", "42 s": a duration for an ETA. */
std::string shortDuration(double seconds);

}  // namespace varplan::cli
