// How much of a frame's tile time its workers spent off their cores. A tile neither blocks nor
// waits (no I/O, no lock: the schedulers hand tiles out between them), so a worker's wall time
// in a tile beyond its thread CPU time is time the kernel gave its core to something else. A
// frame on every core is exposed to any other process that wakes, which a frame on fewer cores
// leaves a core for: on a 2-core machine a few milliseconds of another process lengthen a short
// 2-thread frame by as much and the 1-thread frame beside it hardly at all, so a speedup taken
// from the two is low for a reason outside the renderer. This measures it frame by frame.
#pragma once

#include <vector>

#include "zsweep/render/frame.hpp"

namespace zs::reports {

// A frame whose workers were off their cores for more of their tile time than this is judged
// disturbed and rendered again.
inline constexpr double kMostTimeOffCore = 0.10;

// What one read of the thread-CPU clock takes here, measured once per process (the least of a
// few batches): a system call on some virtual machines, a vDSO read elsewhere. A tile's wall span
// holds about one read that its CPU span does not (the start read's first part, the stop read's
// last), which on tiles of tens of microseconds would otherwise count as time off core.
double thread_clock_read_s();

// Σ over the frame's tiles of (wall − thread CPU − one clock read, at least 0), over Σ wall; 0
// for a frame without tiles.
double tile_time_off_core(const Frame& frame);

// TimingGate::run's judge for blocks that return frames: disturbed when a frame's workers were
// off their cores for more than kMostTimeOffCore of its tile time.
struct OffCoreJudge {
  bool operator()(const Frame& f) const { return tile_time_off_core(f) > kMostTimeOffCore; }
  bool operator()(const std::vector<Frame>& fs) const {
    for (const Frame& f : fs)
      if ((*this)(f)) return true;
    return false;
  }
};

}  // namespace zs::reports
