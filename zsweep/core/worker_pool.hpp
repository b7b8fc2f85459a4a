// WorkerPool: the process's one set of worker threads, created on first use and kept for every
// frame. A job runs body(worker) on workers 0..n-1 at once, the calling thread being worker 0;
// the tile schedulers and every parallel phase (view set-up, binning, mesh building) run on it,
// so a comparison of schedulers measures their assignment rules, not different runtimes.
#pragma once

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <mutex>
#include <thread>
#include <type_traits>
#include <vector>

namespace zs {

class WorkerPool {
 public:
  // The pool every part of the process shares.
  static WorkerPool& shared();

  WorkerPool() = default;
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;
  ~WorkerPool();

  // Runs body(w) for w in [0, workers) concurrently, each on its own thread (the caller runs
  // w = 0), and returns when all have returned; the first exception thrown is rethrown here.
  // The pool grows to workers − 1 threads if it has fewer. A job started from inside a job runs
  // its workers one after another on the calling thread (correct, never deadlocked, but not
  // parallel); one started while another thread's job runs waits for that job to end.
  template <class Body>
  void run(int workers, Body&& body) {
    auto call = [](void* b, int w) { (*static_cast<std::remove_reference_t<Body>*>(b))(w); };
    run_job(std::max(1, workers), call, const_cast<void*>(static_cast<const void*>(&body)));
  }

  // Threads this pool has started since it was created (never more than the most workers any
  // job asked for, minus one: the caller is always worker 0).
  std::size_t threads_started() const { return threads_started_.load(std::memory_order_relaxed); }

 private:
  using JobFn = void (*)(void*, int);
  void run_job(int workers, JobFn fn, void* body);
  void grow(int threads);
  void worker_main(int index);
  void finish_worker(std::exception_ptr error);

  std::mutex run_mutex_;  // one job at a time
  std::mutex state_mutex_;
  std::condition_variable wake_;
  std::vector<std::thread> threads_;
  std::atomic<std::size_t> threads_started_{0};
  // The current job, published under state_mutex_ by bumping generation_.
  std::uint64_t generation_ = 0;
  int job_workers_ = 0;
  JobFn job_fn_ = nullptr;
  void* job_body_ = nullptr;
  bool stop_ = false;
  std::atomic<int> pending_{0};  // pool workers of the current job still running
  std::exception_ptr error_;     // the job's first exception (under state_mutex_)
};

// How many workers the parallel phases of this thread's work may use: a frame sets it to its
// thread count for its duration, so a 1-thread frame is a 1-thread measurement throughout.
// Defaults to the hardware threads.
int current_concurrency();

class ConcurrencyScope {
 public:
  explicit ConcurrencyScope(int workers);
  ~ConcurrencyScope();
  ConcurrencyScope(const ConcurrencyScope&) = delete;
  ConcurrencyScope& operator=(const ConcurrencyScope&) = delete;

 private:
  int previous_;
};

// A chunk of indices handed to a parallel_for body.
struct IndexRange {
  std::size_t lo, hi;
  std::size_t begin() const { return lo; }
  std::size_t end() const { return hi; }
};

// body(IndexRange) over [begin, end) in chunks of `grain`, handed out by a shared counter to up
// to current_concurrency() workers of the shared pool. Chunks must be independent: the order in
// which they run is not fixed.
template <class Body>
void parallel_for(std::size_t begin, std::size_t end, std::size_t grain, Body&& body) {
  if (end <= begin) return;
  grain = std::max<std::size_t>(1, grain);
  const std::size_t chunks = (end - begin + grain - 1) / grain;
  const int workers = static_cast<int>(std::min<std::size_t>(chunks, std::max(1, current_concurrency())));
  if (workers <= 1) {
    body(IndexRange{begin, end});
    return;
  }
  std::atomic<std::size_t> next{0};
  WorkerPool::shared().run(workers, [&](int) {
    for (std::size_t c; (c = next.fetch_add(1, std::memory_order_relaxed)) < chunks;) {
      const std::size_t lo = begin + c * grain;
      body(IndexRange{lo, std::min(end, lo + grain)});
    }
  });
}

}  // namespace zs
