#include "arborist/host/worker_pool.hpp"

namespace arborist {

namespace {
// Rounds are short (tens of microseconds), so the threads spin a little before they sleep:
// a wake-up through the condition variable alone costs more than a round's work.
// With more threads than cores a spinning thread only delays the one it waits for: no spin then.
constexpr int kSpinBudget = 4000;
inline void relax() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#endif
}
}  // namespace

WorkerPool::WorkerPool(int threads)
    : spins_(threads <= static_cast<int>(std::thread::hardware_concurrency()) ? kSpinBudget : 0) {
  for (int t = 1; t < threads; ++t) workers_.emplace_back([this] { work(); });
}

WorkerPool::~WorkerPool() {
  {
    std::lock_guard<std::mutex> lk(m_);
    stop_.store(true);
    generation_.fetch_add(1);
  }
  wake_.notify_all();
  for (auto& w : workers_) w.join();
}

void WorkerPool::drain() {
  for (size_t i = next_.fetch_add(1); i < n_; i = next_.fetch_add(1)) (*fn_)(i);
}

void WorkerPool::run(size_t n, const std::function<void(size_t)>& fn) {
  if (workers_.empty() || n < 2) {
    for (size_t i = 0; i < n; ++i) fn(i);
    return;
  }
  {
    std::lock_guard<std::mutex> lk(m_);
    fn_ = &fn;
    n_ = n;
    next_.store(0);
    busy_.store(static_cast<int>(workers_.size()));
    generation_.fetch_add(1);
  }
  wake_.notify_all();
  drain();
  for (int s = 0; s < spins_ && busy_.load() != 0; ++s) relax();
  if (busy_.load() != 0) {
    std::unique_lock<std::mutex> lk(m_);
    done_.wait(lk, [this] { return busy_.load() == 0; });
  }
  fn_ = nullptr;
}

void WorkerPool::work() {
  uint64_t seen = 0;
  while (true) {
    for (int s = 0; s < spins_ && generation_.load() == seen; ++s) relax();
    if (generation_.load() == seen) {
      std::unique_lock<std::mutex> lk(m_);
      wake_.wait(lk, [&] { return generation_.load() != seen; });
    }
    seen = generation_.load();
    if (stop_.load()) return;
    drain();
    if (busy_.fetch_sub(1) == 1) {
      std::lock_guard<std::mutex> lk(m_);
      done_.notify_one();
    }
  }
}

}  // namespace arborist
