#include "core/perception/clip/clip_thread_pool.h"

#include <cassert>
#include <limits>

namespace vlpg {
namespace {

// Pause instructions a waiting thread spins before it sleeps: about 60 us on Zen (a pause is
// ~65 cycles), longer than the gap between two GEMMs of a pass (a LayerNorm, a softmax), far
// shorter than the gap between two passes, so a parked pool costs no CPU.
constexpr int kSpinIterations = 4000;
constexpr std::uint64_t kStop = std::numeric_limits<std::uint64_t>::max();

inline void spin_pause() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#else
  std::this_thread::yield();
#endif
}

}  // namespace

ClipThreadPool::ClipThreadPool(int threads) {
  assert(threads >= 1);
  workers_.reserve(static_cast<std::size_t>(threads - 1));
  for (int i = 1; i < threads; ++i) workers_.emplace_back([this, i] { work(i); });
}

ClipThreadPool::~ClipThreadPool() {
  {
    const std::lock_guard lock(mutex_);
    generation_.store(kStop, std::memory_order_release);
  }
  wake_.notify_all();
  for (std::thread& worker : workers_) worker.join();
}

void ClipThreadPool::run(int chunks, const std::function<void(int)>& fn) {
  assert(chunks <= size());
  std::unique_lock busy(busy_, std::defer_lock);
  if (chunks <= 1 || !busy.try_lock()) {
    for (int i = 0; i < chunks; ++i) fn(i);
    return;
  }
  {
    const std::lock_guard lock(mutex_);
    job_ = &fn;
    chunks_ = chunks;
    pending_.store(chunks - 1, std::memory_order_relaxed);
    generation_.fetch_add(1, std::memory_order_release);
  }
  wake_.notify_all();
  fn(0);
  for (int i = 0; i < kSpinIterations && pending_.load(std::memory_order_acquire) > 0; ++i)
    spin_pause();
  if (pending_.load(std::memory_order_acquire) > 0) {
    std::unique_lock lock(mutex_);
    done_.wait(lock, [&] { return pending_.load(std::memory_order_acquire) == 0; });
  }
}

void ClipThreadPool::wait_for_job(std::uint64_t seen) {
  for (int i = 0; i < kSpinIterations; ++i) {
    if (generation_.load(std::memory_order_acquire) != seen) return;
    spin_pause();
  }
  std::unique_lock lock(mutex_);
  wake_.wait(lock, [&] { return generation_.load(std::memory_order_acquire) != seen; });
}

void ClipThreadPool::work(int index) {
  std::uint64_t seen = 0;
  for (;;) {
    wait_for_job(seen);
    const std::function<void(int)>* job = nullptr;
    {
      // A snapshot under the lock: a worker outside the last job may look after the next began.
      const std::lock_guard lock(mutex_);
      seen = generation_.load(std::memory_order_acquire);
      if (seen == kStop) return;
      if (index < chunks_) job = job_;
    }
    if (job == nullptr) continue;
    (*job)(index);
    if (pending_.fetch_sub(1, std::memory_order_acq_rel) == 1) {
      const std::lock_guard lock(mutex_);
      done_.notify_one();
    }
  }
}

}  // namespace vlpg
