#ifndef VLPG_CORE_PERCEPTION_CLIP_CLIP_THREAD_POOL_H_
#define VLPG_CORE_PERCEPTION_CLIP_CLIP_THREAD_POOL_H_

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace vlpg {

// The threads of CLIP's forward passes, started once: size() - 1 workers plus the calling
// thread. Between jobs a worker spins briefly (a forward pass issues its GEMMs back to back),
// then sleeps on a condition variable, so an idle pool burns no core. Joined on destruction.
// run() may be called from several threads at once: a call that finds the pool busy runs its
// job on the calling thread alone rather than wait.
class ClipThreadPool {
 public:
  explicit ClipThreadPool(int threads);  // threads >= 1; 1 starts no worker.
  ~ClipThreadPool();
  ClipThreadPool(const ClipThreadPool&) = delete;
  ClipThreadPool& operator=(const ClipThreadPool&) = delete;

  int size() const { return static_cast<int>(workers_.size()) + 1; }
  // Calls fn(i) once for each i < chunks (chunks <= size()), chunk 0 on the calling thread, and
  // returns when all have returned.
  void run(int chunks, const std::function<void(int)>& fn);

 private:
  void work(int index);
  void wait_for_job(std::uint64_t seen);

  std::vector<std::thread> workers_;
  std::mutex busy_;  // Held by the run() in progress.
  std::mutex mutex_;
  std::condition_variable wake_;
  std::condition_variable done_;
  std::atomic<std::uint64_t> generation_{0};  // One more per job; all ones means stop.
  std::atomic<int> pending_{0};               // Worker chunks of the job not yet finished.
  int chunks_ = 0;
  const std::function<void(int)>* job_ = nullptr;
};

}  // namespace vlpg

#endif  // VLPG_CORE_PERCEPTION_CLIP_CLIP_THREAD_POOL_H_
