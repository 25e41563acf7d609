#include "varplan/plugin/termination.h"

#include <cmath>

namespace varplan {

Termination::Termination(double seconds, const CancelToken* token) : token_(token) {
  if (seconds > 0.0 && std::isfinite(seconds)) {
    has_deadline_ = true;
    deadline_ =
        Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
  }
}

Termination Termination::withDeadline(double seconds) const {
  Termination out(seconds, token_);
  if (has_deadline_ && (!out.has_deadline_ || deadline_ < out.deadline_)) {
    out.has_deadline_ = true;
    out.deadline_ = deadline_;
  }
  return out;
}

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace varplan
