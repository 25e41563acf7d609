#pragma once
/** \file
 * \brief Deadlines and cancellation shared by planners and solvers.
 */
#include <atomic>
#include <chrono>
#include <limits>

namespace varplan {

/** \brief Cooperative cancellation flag; any thread may call cancel(). */
class CancelToken {
 public:
  void cancel() { cancelled_.store(true, std::memory_order_relaxed); }
  bool cancelled() const { return cancelled_.load(std::memory_order_relaxed); }

 private:
  std::atomic<bool> cancelled_{false};
};

/** \brief When a long computation must stop: a wall-clock deadline and/or a cancel token. */
class Termination {
 public:
  using Clock = std::chrono::steady_clock;

  Termination() = default;
  /** \param seconds time allowed from now; <= 0 or infinity: no deadline. */
  explicit Termination(double seconds, const CancelToken* token = nullptr);

  /** \brief The same cancel token with a deadline `seconds` from now (<= 0: none), or this
   *  one's deadline where that comes first: a stage's own limit never extends its caller's. */
  Termination withDeadline(double seconds) const;

  bool timedOut() const { return has_deadline_ && Clock::now() >= deadline_; }
  bool cancelled() const { return token_ != nullptr && token_->cancelled(); }
  bool shouldStop() const { return cancelled() || timedOut(); }

 private:
  bool has_deadline_ = false;
  Clock::time_point deadline_{};
  const CancelToken* token_ = nullptr;
};

/** \brief Seconds elapsed since a start time, for reports. */
double secondsSince(std::chrono::steady_clock::time_point start);

}  // namespace varplan
