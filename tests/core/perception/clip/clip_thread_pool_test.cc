#include "core/perception/clip/clip_thread_pool.h"

#include <gtest/gtest.h>
#include <sys/resource.h>

#include <atomic>
#include <chrono>
#include <set>
#include <thread>
#include <vector>

namespace vlpg {
namespace {

// Every chunk runs once per job, on as many distinct threads as chunks, job after job (a worker
// that skipped or repeated a generation would break the counts).
TEST(ClipThreadPoolTest, RunsEveryChunkOncePerJob) {
  for (const int threads : {1, 2, 3, 4}) {
    ClipThreadPool pool(threads);
    EXPECT_EQ(pool.size(), threads);
    for (int job = 0; job < 2000; ++job) {
      const int chunks = 1 + job % threads;
      std::vector<std::atomic<int>> calls(static_cast<std::size_t>(chunks));
      std::vector<std::thread::id> ids(static_cast<std::size_t>(chunks));
      pool.run(chunks, [&](int i) {
        calls[static_cast<std::size_t>(i)].fetch_add(1);
        ids[static_cast<std::size_t>(i)] = std::this_thread::get_id();
      });
      for (int i = 0; i < chunks; ++i) ASSERT_EQ(calls[static_cast<std::size_t>(i)].load(), 1);
      EXPECT_EQ(ids[0], std::this_thread::get_id());
      EXPECT_EQ(std::set<std::thread::id>(ids.begin(), ids.end()).size(),
                static_cast<std::size_t>(chunks));
    }
  }
}

// Two callers at once: the one that finds the pool busy runs its job alone, and both finish.
TEST(ClipThreadPoolTest, ConcurrentCallersBothFinish) {
  ClipThreadPool pool(2);
  std::atomic<long> total{0};
  auto caller = [&] {
    for (int job = 0; job < 500; ++job) pool.run(2, [&](int i) { total.fetch_add(i + 1); });
  };
  std::thread other(caller);
  caller();
  other.join();
  EXPECT_EQ(total.load(), 2 * 500 * 3);
}

double process_cpu_seconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

// A parked pool sleeps: after a job, 200 ms of idling costs far less than a core (a busy-waiting
// worker would burn about 200 ms of CPU).
TEST(ClipThreadPoolTest, IdleWorkersDoNotSpin) {
  ClipThreadPool pool(3);
  pool.run(3, [](int) {});
  const double before = process_cpu_seconds();
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  EXPECT_LT(process_cpu_seconds() - before, 0.02);
}

}  // namespace
}  // namespace vlpg
