#include "reports/lib/frame_disturbance.hpp"

#include <algorithm>
#include <chrono>
#include <limits>

#include "zsweep/core/thread_cpu_clock.hpp"

namespace zs::reports {

double thread_clock_read_s() {
  static const double cost = [] {
    volatile std::uint64_t sink = 0;
    double least = std::numeric_limits<double>::infinity();
    constexpr int kReads = 64;
    for (int batch = 0; batch < 5; ++batch) {
      const auto t0 = std::chrono::steady_clock::now();
      for (int i = 0; i < kReads; ++i) sink = sink + thread_cpu_ns();
      least = std::min(least, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / kReads);
    }
    return least;
  }();
  return cost;
}

double tile_time_off_core(const Frame& frame) {
  const double read = thread_clock_read_s();
  double wall = 0, off = 0;
  for (const TileRecord& t : frame.tiles) {
    const double w = t.end_s - t.start_s;
    wall += w;
    off += std::max(0.0, w - t.cpu_s - read);
  }
  return wall > 0 ? off / wall : 0.0;
}

}  // namespace zs::reports
