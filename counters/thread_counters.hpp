// ThreadCounters: the counters of one thread, started and stopped around regions (a tile, a
// frame) and read as named values. Create it on the thread it counts; never share it.
#pragma once

#include <memory>

#include "counters/counter_set.hpp"

namespace zs {

namespace detail {
class EventBackend;
}

class ThreadCounters {
 public:
  explicit ThreadCounters(const CounterSpec& spec);  // builds the event set on this thread
  ~ThreadCounters();
  ThreadCounters(const ThreadCounters&) = delete;
  ThreadCounters& operator=(const ThreadCounters&) = delete;

  const CounterAvailability& availability() const;
  void start();
  // Ends the region; returns its values and adds them to the running total.
  CounterValues stop();
  // Every region since construction or reset(), summed; empty when nothing can be counted.
  const CounterValues& read() const { return total_.values(); }
  void reset();

 private:
  std::unique_ptr<detail::EventBackend> backend_;
  CounterTotal total_;
};

// Which requested events this machine can count, in the backend's words, found by building
// (and test-starting) an event set on the calling thread. Never throws for a missing PMU.
CounterAvailability probe_counters(const CounterSpec& spec);

}  // namespace zs
