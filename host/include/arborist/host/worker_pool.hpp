#pragma once
// A fixed set of worker threads that run one parallel loop at a time. Arborist's rounds are
// short, so threads are started once and woken per loop rather than spawned per round.
#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <functional>
#include <mutex>
#include <thread>
#include <cstdint>
#include <vector>

namespace arborist {

class WorkerPool {
 public:
  explicit WorkerPool(int threads);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  int threads() const { return static_cast<int>(workers_.size()) + 1; }
  // Calls fn(i) for i in [0, n) on all threads (the caller's too) and returns when all are done.
  // Which thread runs which i is unspecified: fn must write only to slot i.
  void run(size_t n, const std::function<void(size_t)>& fn);

 private:
  void work();
  void drain();

  const int spins_;
  std::vector<std::thread> workers_;
  std::mutex m_;
  std::condition_variable wake_, done_;
  const std::function<void(size_t)>* fn_ = nullptr;
  size_t n_ = 0;
  std::atomic<size_t> next_{0};
  std::atomic<int> busy_{0};
  std::atomic<uint64_t> generation_{0};
  std::atomic<bool> stop_{false};
};

}  // namespace arborist
