#pragma once
// The threads of a step: a fixed team that splits a loop over [0, n) into one contiguous chunk per thread,
// in thread order, and waits for all of them. The split depends only on n and the team's size, and every
// stage that uses it writes each index's result to its own slot (or to a per-chunk buffer joined in chunk
// order), so a step's results are the same bits whatever the number of threads (World::set_threads).
//
// Why the standard library and not OpenMP or oneTBB: the team is tiny and fixed, the loops are flat, and
// std::thread + atomics is what ThreadSanitizer understands exactly (GCC's OpenMP runtime gives it false
// reports); no dependency is added. Workers spin (yielding) between the regions of a step (a region lasts
// tens of microseconds, a sleep and wake-up about as long) and block after a few idle milliseconds, so an
// idle pool costs no CPU.
#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace spudsim {

class ThreadPool {
 public:
  // threads >= 1 (throws std::invalid_argument otherwise); 1 starts no thread: loops run on the caller.
  explicit ThreadPool(int threads = 1);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int size() const { return int(workers_.size()) + 1; }

  // Calls body(begin, end, chunk) for the chunks of [0, n), chunk = 0 .. size() - 1 (empty chunks too,
  // so a chunk's buffer is always reset), chunk 0 on the caller's thread; returns when all are done.
  // The chunk of thread t is [n t / size(), n (t + 1) / size()). An exception in a chunk is rethrown here.
  void for_chunks(std::size_t n, const std::function<void(std::size_t, std::size_t, int)>& body);

  // The chunk bounds for_chunks uses.
  static std::size_t chunk_begin(std::size_t n, int chunk, int chunks) {
    return std::size_t((unsigned __int128)n * unsigned(chunk) / unsigned(chunks));
  }

 private:
  void work(int chunk);
  void run_chunk(int chunk);

  std::vector<std::thread> workers_;
  const std::function<void(std::size_t, std::size_t, int)>* body_ = nullptr;
  std::size_t n_ = 0;
  std::atomic<unsigned> generation_{0};  // bumped once per for_chunks: workers start their chunk
  std::atomic<int> pending_{0};          // chunks of the current region not yet finished
  std::atomic<bool> stop_{false};
  std::mutex mutex_;  // guards sleeping workers' wake-up and the first exception
  std::condition_variable wake_;
  std::exception_ptr error_;
};

}  // namespace spudsim
