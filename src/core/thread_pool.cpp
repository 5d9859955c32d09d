#include "core/thread_pool.h"

#include <stdexcept>
#include <string>

namespace spudsim {

namespace {
// Spins (each a sched_yield) a worker makes on the generation counter before it sleeps: a few
// milliseconds, far longer than the serial stretches between the parallel regions of one step, so the
// worker is awake when the next region starts; a longer pause (output, the end of a run) puts it to sleep.
constexpr int kSpins = 20000;
}  // namespace

ThreadPool::ThreadPool(int threads) {
  if (threads < 1) throw std::invalid_argument("threads must be >= 1, got " + std::to_string(threads));
  workers_.reserve(std::size_t(threads - 1));
  for (int t = 1; t < threads; ++t) workers_.emplace_back([this, t] { work(t); });
}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_.store(true);
  }
  wake_.notify_all();
  for (std::thread& w : workers_) w.join();
}

void ThreadPool::run_chunk(int chunk) {
  const int chunks = size();
  try {
    (*body_)(chunk_begin(n_, chunk, chunks), chunk_begin(n_, chunk + 1, chunks), chunk);
  } catch (...) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!error_) error_ = std::current_exception();
  }
  pending_.fetch_sub(1, std::memory_order_acq_rel);
}

void ThreadPool::work(int chunk) {
  unsigned seen = 0;
  for (;;) {
    unsigned now = generation_.load(std::memory_order_acquire);
    for (int spin = 0; now == seen && spin < kSpins && !stop_.load(std::memory_order_relaxed); ++spin) {
      std::this_thread::yield();
      now = generation_.load(std::memory_order_acquire);
    }
    if (now == seen) {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [&] { return stop_.load() || generation_.load(std::memory_order_acquire) != seen; });
      now = generation_.load(std::memory_order_acquire);
    }
    if (stop_.load()) return;
    seen = now;
    run_chunk(chunk);
  }
}

void ThreadPool::for_chunks(std::size_t n, const std::function<void(std::size_t, std::size_t, int)>& body) {
  if (workers_.empty()) {
    body(0, n, 0);
    return;
  }
  body_ = &body;
  n_ = n;
  error_ = nullptr;
  pending_.store(size(), std::memory_order_release);
  {
    std::lock_guard<std::mutex> lock(mutex_);  // a worker about to sleep sees the new generation
    generation_.fetch_add(1, std::memory_order_acq_rel);
  }
  wake_.notify_all();
  run_chunk(0);
  while (pending_.load(std::memory_order_acquire) != 0) std::this_thread::yield();
  body_ = nullptr;
  if (error_) std::rethrow_exception(error_);
}

}  // namespace spudsim
