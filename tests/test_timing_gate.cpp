// The timing gate's disturbance evidence: a block whose threads share one core is preempted every
// time slice and is labelled disturbed (so loaded); a block that only sleeps is not.
#include <pthread.h>
#include <sched.h>

#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

#include <catch2/catch.hpp>

#include "reports/lib/timing_gate.hpp"

using namespace zs::reports;

namespace {

// Load and waiting switched off: only the switch count can label the block.
GateOptions switches_only() {
  GateOptions o;
  o.limit_cores = 1e9;
  o.sample_s = 0;
  o.max_wait_s = 0;
  o.max_retries = 0;
  o.min_judged_block_s = 1e9;
  o.max_involuntary_per_s = 20;  // the mechanism under test, not the default's calibration
  return o;
}

bool pin_to_first_cpu(std::thread& t) {
  cpu_set_t allowed;
  CPU_ZERO(&allowed);
  if (sched_getaffinity(0, sizeof allowed, &allowed) != 0) return false;
  int first = -1;
  for (int c = 0; c < CPU_SETSIZE && first < 0; ++c)
    if (CPU_ISSET(c, &allowed)) first = c;
  cpu_set_t one;
  CPU_ZERO(&one);
  CPU_SET(first, &one);
  return pthread_setaffinity_np(t.native_handle(), sizeof one, &one) == 0;
}

}  // namespace

TEST_CASE("timing gate: threads sharing a core are disturbed, a sleeping block is not", "[reports][gate]") {
  SECTION("three spinning threads on one core") {
    TimingGate gate(switches_only(), 2);
    gate.run([] {
      std::atomic<bool> stop{false};
      std::vector<std::thread> spinners;
      for (int i = 0; i < 3; ++i) {
        spinners.emplace_back([&] {
          volatile unsigned long x = 0;
          while (!stop.load(std::memory_order_relaxed)) x = x + 1;
        });
        REQUIRE(pin_to_first_cpu(spinners.back()));
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(400));
      stop = true;
      for (auto& t : spinners) t.join();
      return 0;
    });
    const auto during = gate.load_json()["during"];
    INFO(during.dump());
    CHECK(during["involuntary_switches"].get<std::uint64_t>() > 20);
    CHECK(during["disturbed"] == true);
    CHECK(gate.loaded());
  }
  SECTION("a block that sleeps") {
    TimingGate gate(switches_only(), 2);
    gate.run([] {
      for (int i = 0; i < 10; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
      return 0;
    });
    const auto during = gate.load_json()["during"];
    INFO(during.dump());
    CHECK(during["involuntary_per_s"].get<double>() <= 20);
    CHECK(during["disturbed"] == false);
    CHECK_FALSE(gate.loaded());
  }
}

TEST_CASE("timing gate: a block its own measurements call disturbed is rerun within the retries", "[reports][gate]") {
  GateOptions o = switches_only();
  o.max_involuntary_per_s = 1e9;
  o.max_retries = 2;
  SECTION("disturbed once, then not") {
    TimingGate gate(o, 2);
    int calls = 0;
    const int kept = gate.run([&] { return ++calls; }, [](int call) { return call == 1; });
    CHECK(calls == 2);
    CHECK(kept == 2);
    const auto during = gate.load_json()["during"];
    CHECK(during["self_disturbed_reruns"] == 1);
    CHECK(during["self_disturbed_kept_blocks"] == 0);
    CHECK(during["rerun_blocks"] == 1);
    CHECK(during["timed_blocks"] == 1);
  }
  SECTION("disturbed every time: the last run is kept and counted, not labelled loaded") {
    TimingGate gate(o, 2);
    int calls = 0;
    const int kept = gate.run([&] { return ++calls; }, [](int) { return true; });
    CHECK(calls == 3);
    CHECK(kept == 3);
    const auto during = gate.load_json()["during"];
    CHECK(during["self_disturbed_reruns"] == 2);
    CHECK(during["self_disturbed_kept_blocks"] == 1);
    CHECK_FALSE(gate.loaded());
  }
  SECTION("no retries allowed") {
    o.max_retries = 0;
    TimingGate gate(o, 2);
    int calls = 0;
    gate.run([&] { return ++calls; }, [](int) { return true; });
    CHECK(calls == 1);
    CHECK(gate.load_json()["during"]["self_disturbed_kept_blocks"] == 1);
  }
}
