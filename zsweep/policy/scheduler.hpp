// Scheduler policies: which worker sweeps which tile. `static` (round-robin up front),
// `dynamic` (a shared atomic tile counter, as in the paper), `work-stealing` (oneTBB).
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <string>
#include <thread>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>
#include <tbb/task_arena.h>

namespace zs {

enum class SchedulerKind { Static, Dynamic, WorkStealing };
SchedulerKind parse_scheduler(const std::string& name);  // throws listing the valid names
std::string scheduler_name(SchedulerKind);
std::vector<std::string> scheduler_names();

// Runs sweep(worker, tile) for every tile in [0, tiles) on exactly `threads` workers; worker
// ids are in [0, threads). The calling thread is worker 0 for static and dynamic. The caller
// holds a ThreadBudget of at least `threads`.
// oneTBB caps its pool at the core count; an explicit larger thread count must still get that
// many workers, so the cap is lifted while this object lives (one frame), never for good.
class ThreadBudget {
 public:
  explicit ThreadBudget(int threads)
      : allow_(tbb::global_control::max_allowed_parallelism,
               std::max<std::size_t>(threads, tbb::global_control::active_value(
                                                  tbb::global_control::max_allowed_parallelism))) {}

 private:
  tbb::global_control allow_;
};

template <class Sweep>
void run_tiles(SchedulerKind kind, int threads, std::size_t tiles, Sweep&& sweep) {
  threads = threads < 1 ? 1 : threads;
  if (kind == SchedulerKind::WorkStealing) {
    tbb::task_arena arena(threads);
    arena.execute([&] {
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, tiles, 1),
                        [&](const tbb::blocked_range<std::size_t>& r) {
                          const int worker = tbb::this_task_arena::current_thread_index();
                          for (std::size_t t = r.begin(); t != r.end(); ++t) sweep(worker, t);
                        },
                        tbb::simple_partitioner());
    });
    return;
  }
  std::atomic<std::size_t> next{0};
  auto work = [&](int worker) {
    if (kind == SchedulerKind::Static) {
      for (std::size_t t = worker; t < tiles; t += threads) sweep(worker, t);
    } else {
      for (std::size_t t; (t = next.fetch_add(1, std::memory_order_relaxed)) < tiles;) sweep(worker, t);
    }
  };
  std::vector<std::thread> pool;
  for (int w = 1; w < threads; ++w) pool.emplace_back(work, w);
  work(0);
  for (auto& t : pool) t.join();
}

}  // namespace zs
