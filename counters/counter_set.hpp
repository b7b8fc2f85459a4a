// Counter requests and results shared by every backend: which events were asked for, which the
// machine could count (and PAPI's words for the rest), and named per-region values.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace zs {

// Papi: hardware events by PAPI name. Null: counts nothing (counters off). Clock: THREAD_CPU_NS
// and WALL_NS only, available everywhere; it exercises the region plumbing where no PMU exists.
enum class CounterBackend { Papi, Null, Clock };

// The paper's perfex measurements in PAPI preset names: L1/L2 data misses, data TLB misses,
// cycles and instructions.
const std::vector<std::string>& default_counter_events();

struct CounterSpec {
  std::vector<std::string> events = default_counter_events();
  CounterBackend backend = CounterBackend::Papi;

  // "--events LIST": comma-separated event names, PAPI presets or native names. Throws
  // std::invalid_argument on an empty list or an empty name.
  static CounterSpec parse_events(const std::string& list, CounterBackend backend = CounterBackend::Papi);
};

struct CounterAvailability {
  bool available = false;  // at least one requested event can be counted
  std::string reason;      // why not (empty when available); PAPI's own words where PAPI said it
  std::string source;      // "papi" | "null" | "cachegrind-sim"
  bool multiplexed = false;
  std::optional<int> hardware_counters;    // what PAPI reports for its CPU component (0 without a PMU)
  std::vector<std::string> active_events;  // in request order
  std::vector<std::pair<std::string, std::string>> missing_events;  // name, why (PAPI's words)
};

// Named 64-bit values of the active events only: an event that could not be counted is absent,
// never a sentinel.
using CounterValues = std::vector<std::pair<std::string, std::uint64_t>>;

std::optional<std::uint64_t> find_counter(const CounterValues& values, std::string_view name);

// Sums per event. An event missing from any part is left out: a partial sum would read as a
// smaller count. The order is the first part's.
CounterValues merge_counter_values(const std::vector<CounterValues>& parts);

// Adds `more` into `into` event by event (the same rule as merge_counter_values for two parts).
void accumulate_counter_values(CounterValues& into, const CounterValues& more);

// A running sum of regions under the merge rule; before the first region it is empty.
class CounterTotal {
 public:
  void add(const CounterValues& region);
  const CounterValues& values() const { return total_; }
  bool any() const { return any_; }
  void clear() { total_.clear(); any_ = false; }

 private:
  CounterValues total_;
  bool any_ = false;
};

}  // namespace zs
