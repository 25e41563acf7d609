#include "varplan/kit/parallel/worker_pool.h"

#include <algorithm>
#include <cstdlib>
#include <exception>
#include <string>

namespace varplan {

struct WorkerPool::Job {
  const std::function<void(std::size_t)>* task;
  std::size_t count;
  std::atomic<std::size_t> next{0};
  std::atomic<std::size_t> done{0};
  std::mutex error_mutex;
  std::exception_ptr error;
  std::size_t error_index = 0;
};

WorkerPool::WorkerPool(int workers) {
  for (int i = 0; i < workers; ++i) threads_.emplace_back([this] { work(); });
}

WorkerPool::~WorkerPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (std::thread& t : threads_) t.join();
}

WorkerPool& WorkerPool::shared() {
  static WorkerPool pool([] {
    int threads = static_cast<int>(std::thread::hardware_concurrency());
    if (const char* given = std::getenv("VARPLAN_THREADS")) {
      char* end = nullptr;
      const long value = std::strtol(given, &end, 10);
      if (end != given && *end == '\0' && value > 0) threads = static_cast<int>(std::min(value, 64L));
    }
    return std::clamp(threads - 1, 0, kMostWorkers);
  }());
  return pool;
}

void WorkerPool::run(Job& job) {
  for (std::size_t i = job.next.fetch_add(1); i < job.count; i = job.next.fetch_add(1)) {
    try {
      (*job.task)(i);
    } catch (...) {
      std::lock_guard<std::mutex> lock(job.error_mutex);
      if (!job.error || i < job.error_index) job.error = std::current_exception(), job.error_index = i;
    }
    job.done.fetch_add(1);
  }
}

void WorkerPool::work() {
  std::uint64_t seen = 0;
  for (;;) {
    Job* job = nullptr;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [&] { return stop_ || (job_ != nullptr && generation_ != seen); });
      if (stop_) return;
      seen = generation_;
      job = job_;
      ++active_;
    }
    run(*job);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      --active_;
    }
    finished_.notify_all();
  }
}

void WorkerPool::forEach(std::size_t n, const std::function<void(std::size_t)>& task) {
  if (n == 0) return;
  if (threads_.empty() || n == 1 || busy_.exchange(true)) {
    for (std::size_t i = 0; i < n; ++i) task(i);  // alone: in order, the first exception stops it
    return;
  }
  Job job;
  job.task = &task;
  job.count = n;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    job_ = &job;
    ++generation_;
  }
  wake_.notify_all();
  run(job);
  {
    // The job lives on this stack: no worker may still be inside it when this returns.
    std::unique_lock<std::mutex> lock(mutex_);
    finished_.wait(lock, [&] { return job.done.load() == n && active_ == 0; });
    job_ = nullptr;
  }
  busy_.store(false);
  if (job.error) std::rethrow_exception(job.error);
}

}  // namespace varplan
