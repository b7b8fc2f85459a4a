// Metrics derived from raw counts, whichever source measured them (PAPI or the cache simulator).
// Each is absent when an input is absent or its denominator is zero: never a made-up number.
#pragma once

#include <cstdint>
#include <optional>

#include "counters/counter_set.hpp"

namespace zs {

// The quantities the paper reports, under source-neutral names.
struct MemoryCounts {
  std::optional<std::uint64_t> l1_data_misses, l2_data_misses, tlb_data_misses, instructions, cycles;
};

// From PAPI preset names (PAPI_L1_DCM, PAPI_L2_DCM, PAPI_TLB_DM, PAPI_TOT_INS, PAPI_TOT_CYC).
MemoryCounts memory_counts_from_papi(const CounterValues& values);

// The paper's L2 data hit rate: 1 − L2 data misses / L1 data misses (the L2 sees only L1 misses).
std::optional<double> l2_data_hit_rate(std::optional<std::uint64_t> l1_misses, std::optional<std::uint64_t> l2_misses);
// Its complement, L2 misses / L1 misses: Fig. 3(b)'s axis.
std::optional<double> l2_data_miss_rate(std::optional<std::uint64_t> l1_misses, std::optional<std::uint64_t> l2_misses);

// Misses per 1,000 instructions.
std::optional<double> misses_per_kilo_instruction(std::optional<std::uint64_t> misses,
                                                  std::optional<std::uint64_t> instructions);

std::optional<double> tlb_misses_per_tile(std::optional<std::uint64_t> tlb_misses, std::uint64_t tiles);

}  // namespace zs
