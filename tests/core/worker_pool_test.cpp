// The worker pool: every task runs once whatever the number of workers, the lowest failing
// task's exception reaches the caller, a forEach inside a task or beside another one runs on
// its own thread, and jobs follow each other without a worker joining one twice.
#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "varplan/kit/parallel/worker_pool.h"

namespace varplan::test {
namespace {

TEST(WorkerPool, RunsEveryTaskOnceWhateverTheWorkers) {
  for (int workers : {0, 1, 3}) {
    WorkerPool pool(workers);
    for (int job = 0; job < 50; ++job) {  // many jobs in a row: none runs a task twice or skips one
      std::vector<std::atomic<int>> runs(257);
      pool.forEach(runs.size(), [&](std::size_t i) { runs[i].fetch_add(1); });
      for (std::size_t i = 0; i < runs.size(); ++i)
        ASSERT_EQ(runs[i].load(), 1) << workers << " workers, task " << i;
    }
  }
}

TEST(WorkerPool, RethrowsTheLowestFailingTasksException) {
  WorkerPool pool(3);
  try {
    pool.forEach(100, [](std::size_t i) {
      if (i == 17 || i == 63) throw std::runtime_error("task " + std::to_string(i));
    });
    FAIL() << "no exception";
  } catch (const std::runtime_error& error) {
    EXPECT_STREQ(error.what(), "task 17");
  }
  std::atomic<int> after{0};  // the pool still works
  pool.forEach(10, [&](std::size_t) { after.fetch_add(1); });
  EXPECT_EQ(after.load(), 10);
}

TEST(WorkerPool, AForEachInsideATaskOrBesideAnotherRunsOnItsOwnThread) {
  WorkerPool pool(2);
  std::atomic<int> inner{0};
  pool.forEach(8, [&](std::size_t) { pool.forEach(5, [&](std::size_t) { inner.fetch_add(1); }); });
  EXPECT_EQ(inner.load(), 40);
  std::atomic<long> total{0};
  std::vector<std::thread> callers;
  for (int c = 0; c < 3; ++c) {
    callers.emplace_back([&] {
      for (int job = 0; job < 20; ++job) pool.forEach(64, [&](std::size_t i) { total.fetch_add(long(i)); });
    });
  }
  for (std::thread& t : callers) t.join();
  EXPECT_EQ(total.load(), 3L * 20 * (63 * 64 / 2));
}

}  // namespace
}  // namespace varplan::test
