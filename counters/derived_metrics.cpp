// Derived counter metrics. Ratios are computed in double from exact integer counts.
// A hit rate can be negative on hardware whose L2 counter also counts prefetches; it is reported as is.
#include "counters/derived_metrics.hpp"

namespace zs {

MemoryCounts memory_counts_from_papi(const CounterValues& v) {
  return {find_counter(v, "PAPI_L1_DCM"), find_counter(v, "PAPI_L2_DCM"), find_counter(v, "PAPI_TLB_DM"),
          find_counter(v, "PAPI_TOT_INS"), find_counter(v, "PAPI_TOT_CYC")};
}

std::optional<double> l2_data_miss_rate(std::optional<std::uint64_t> l1, std::optional<std::uint64_t> l2) {
  if (!l1 || !l2 || *l1 == 0) return std::nullopt;
  return static_cast<double>(*l2) / static_cast<double>(*l1);
}

std::optional<double> l2_data_hit_rate(std::optional<std::uint64_t> l1, std::optional<std::uint64_t> l2) {
  const auto miss = l2_data_miss_rate(l1, l2);
  if (!miss) return std::nullopt;
  return 1.0 - *miss;
}

std::optional<double> misses_per_kilo_instruction(std::optional<std::uint64_t> misses,
                                                  std::optional<std::uint64_t> instructions) {
  if (!misses || !instructions || *instructions == 0) return std::nullopt;
  return 1000.0 * static_cast<double>(*misses) / static_cast<double>(*instructions);
}

std::optional<double> tlb_misses_per_tile(std::optional<std::uint64_t> tlb_misses, std::uint64_t tiles) {
  if (!tlb_misses || tiles == 0) return std::nullopt;
  return static_cast<double>(*tlb_misses) / static_cast<double>(tiles);
}

}  // namespace zs
