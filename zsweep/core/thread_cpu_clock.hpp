// The calling thread's CPU time: unlike wall time it leaves out the time the thread was
// descheduled, which on a shared machine is most of the noise.
#pragma once

#include <cstdint>
#include <ctime>

namespace zs {

inline std::uint64_t thread_cpu_ns() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return std::uint64_t(ts.tv_sec) * 1000000000u + std::uint64_t(ts.tv_nsec);
}

}  // namespace zs
