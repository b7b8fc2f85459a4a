// Reading the totals out of a callgrind output file (callgrind format, version 1): the event
// names of the `events:` line and the matching `totals:` (else `summary:`) counts.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "counters/derived_metrics.hpp"

namespace zs {

struct CallgrindTotals {
  std::vector<std::pair<std::string, std::uint64_t>> events;  // in the file's order
  std::optional<std::uint64_t> get(std::string_view name) const;
};

// Sums the totals of every part in the file. Columns the file leaves off a totals line are
// zero (the format drops trailing zeros). Throws std::runtime_error saying what is missing or malformed.
CallgrindTotals parse_callgrind_totals(std::string_view text);

// Cache-simulator events as the paper's quantities: L1 data misses D1mr + D1mw, L2 (last-level)
// data misses DLmr + DLmw, instructions Ir. Absent when the file lacks those events.
MemoryCounts memory_counts_from_callgrind(const CallgrindTotals& totals);

}  // namespace zs
