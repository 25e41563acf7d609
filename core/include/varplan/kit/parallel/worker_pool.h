#pragma once
/** \file
 * \brief Independent tasks on the calling thread and a few worker threads.
 */
#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace varplan {

/** \brief A fixed set of worker threads that help a caller run task(0) .. task(n - 1).
 *
 * Each task runs once, on the caller's thread or a worker's; the caller returns when all have
 * run. Tasks must be independent and write only their own results, so that what a caller
 * computes never depends on how many threads there are or which ran what: the continuous
 * checks of PathChecker and the relaxation's residual use it that way. One job at a time: a
 * forEach() while another runs (a second planning thread, the seed's distance beside the
 * stages) runs its tasks on its own thread. Backends are queried from workers with the
 * workers' own query contexts (CollisionBackend's calls without one). */
class WorkerPool {
 public:
  explicit WorkerPool(int workers);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  /** \brief The process's pool: hardware_concurrency() - 1 workers, at most kMostWorkers, or
   *  VARPLAN_THREADS - 1 when that variable holds a positive count (1: no workers). */
  static WorkerPool& shared();
  static constexpr int kMostWorkers = 3;

  /** \brief task(i) for every i < n; rethrows the exception of the lowest i that threw. */
  void forEach(std::size_t n, const std::function<void(std::size_t)>& task);
  int workers() const { return static_cast<int>(threads_.size()); }

 private:
  struct Job;
  void work();
  static void run(Job& job);

  std::mutex mutex_;
  std::condition_variable wake_, finished_;
  Job* job_ = nullptr;            ///< the running job, guarded by mutex_
  std::uint64_t generation_ = 0;  ///< counts jobs, so a worker joins each once
  int active_ = 0;                ///< workers inside the running job
  bool stop_ = false;
  std::atomic<bool> busy_{false};
  std::vector<std::thread> threads_;
};

}  // namespace varplan
