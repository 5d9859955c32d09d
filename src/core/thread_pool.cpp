#include "core/thread_pool.h"

#include <stdexcept>
#include <string>

namespace spudsim {

namespace {
// How a waiting thread watches an atomic: first kBusySpins reads with the CPU's spin-wait hint between
// them (a few hundred microseconds: the serial stretches between the parallel regions of one step are
// shorter, so the next region is seen within a fraction of a microsecond), then reads with a sched_yield
// between them (each a system call of about a microsecond on these VMs: measured, 2 threads took 2.3 times
// as long as 1 for the sphere centres' loop when every wait was a yield), and after kYieldSpins of those
// (a few milliseconds: output, the end of a run) a worker sleeps.
constexpr int kBusySpins = 1 << 14;
constexpr int kYieldSpins = 20000;

inline void spin_wait_hint() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#elif defined(__aarch64__)
  asm volatile("yield");
#endif
}

// Waits while done() is false, spinning then yielding; returns false if it gave up after both.
template <typename Done>
bool spin_until(Done done, int yield_spins) {
  for (int spin = 0; spin < kBusySpins; ++spin) {
    if (done()) return true;
    spin_wait_hint();
  }
  for (int spin = 0; spin < yield_spins; ++spin) {
    if (done()) return true;
    std::this_thread::yield();
  }
  return done();
}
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
    spin_until(
        [&] { return generation_.load(std::memory_order_acquire) != seen || stop_.load(std::memory_order_relaxed); },
        kYieldSpins);
    unsigned now = generation_.load(std::memory_order_acquire);
    if (now == seen && !stop_.load()) {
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
  while (!spin_until([&] { return pending_.load(std::memory_order_acquire) == 0; }, kYieldSpins)) {}
  body_ = nullptr;
  if (error_) std::rethrow_exception(error_);
}

}  // namespace spudsim
